# verge_drive: drive dynamics only (standard library), linkable statically by
# the CAN stack. verge_sim: scenes, textures, rendering, noise, cycle timing.
add_library(verge_drive drive_model.cpp)
target_include_directories(verge_drive PUBLIC ${PROJECT_SOURCE_DIR}/src)
verge_register_library(verge_drive)

file(GLOB _sim_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM _sim_srcs ${CMAKE_CURRENT_SOURCE_DIR}/drive_model.cpp)
if(_sim_srcs)
  add_library(verge_sim ${_sim_srcs})
  target_link_libraries(verge_sim PUBLIC verge_drive verge_head verge_common ${OpenCV_LIBS})
  verge_register_library(verge_sim)
endif()
if(TARGET verge_sim)
  # DefaultTextureDir(): $VERGE_TEXTURE_DIR, else DataPath("textures") when it
  # exists (an installed tree), else the build tree's copy (tools/fetch_textures.sh).
  set_property(SOURCE scene.cpp APPEND PROPERTY COMPILE_DEFINITIONS
               VERGE_BUILD_TEXTURE_DIR="${PROJECT_BINARY_DIR}/data/textures")
endif()
