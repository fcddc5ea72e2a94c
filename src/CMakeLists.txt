# One folder per stage of the pipeline: vision -> head/cameras/sim -> can ->
# vergence -> learning -> profiles -> dds. Each folder builds one library verge_<folder>.
include_directories(${CMAKE_CURRENT_SOURCE_DIR})
foreach(part common head cameras vision sim can emulator vergence learning profiles rig dds)
  if(part STREQUAL "dds" AND NOT VERGE_WITH_DDS)
    continue()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
