# Process entry points: the person-facing `verge` tool and the DDS components.
file(GLOB _component_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
# verge is added last so that it links every registered library.
foreach(dir ${_component_dirs})
  get_filename_component(_name ${dir} NAME)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt AND NOT _name STREQUAL "verge")
    add_subdirectory(${dir})
  endif()
endforeach()
add_subdirectory(verge)
