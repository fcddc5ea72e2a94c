# verge_vision: the foveal multi-resolution representation and the symmetric
# column-wise stereo match (paper section 2), image loading and drawing.
file(GLOB _vision_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(verge_vision ${_vision_srcs})
target_include_directories(verge_vision PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(verge_vision PUBLIC verge_common ${OpenCV_LIBS})
verge_register_library(verge_vision)
