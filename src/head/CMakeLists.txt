# verge_head: stereo-head geometry and the hardware interfaces (head_axis.h,
# stereo_camera.h). head_axis.h has no dependencies; geometry uses Eigen.
file(GLOB _head_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(_head_srcs)
  add_library(verge_head ${_head_srcs})
  target_link_libraries(verge_head PUBLIC verge_common Eigen3::Eigen opencv_core)
else()
  add_library(verge_head INTERFACE)
  target_link_libraries(verge_head INTERFACE verge_common Eigen3::Eigen opencv_core)
endif()
target_include_directories(verge_head INTERFACE ${PROJECT_SOURCE_DIR}/src)
verge_register_library(verge_head)
