# vergence_component: the learned vergence task as a DDS process.
# verge_component: the process' parts (DDS camera, grant service, config),
# shared with the component tests and the benchmark.
if(NOT VERGE_WITH_DDS)
  return()
endif()
add_library(verge_component dds_camera.cpp vergence_app.cpp vergence_config.cpp train.cpp)
target_include_directories(verge_component PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/components)
target_link_libraries(verge_component PUBLIC verge_rig verge_vergence verge_cameras verge_learning verge_profiles verge_can
                                             verge_dds verge_common)
verge_register_library(verge_component)
add_executable(vergence_component main.cpp)
target_link_libraries(vergence_component PRIVATE verge_component CLI11::CLI11)
