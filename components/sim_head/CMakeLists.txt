# sim_head: the simulated stereo head as a process.
if(NOT VERGE_WITH_DDS)
  return()
endif()
add_library(verge_sim_head_app sim_head_app.cpp)
target_include_directories(verge_sim_head_app PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/components)
target_link_libraries(verge_sim_head_app PUBLIC verge_rig verge_sim verge_can verge_emulator verge_dds verge_common)
add_executable(sim_head main.cpp)
target_link_libraries(sim_head PRIVATE verge_sim_head_app CLI11::CLI11)
