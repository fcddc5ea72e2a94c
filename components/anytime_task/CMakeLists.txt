# anytime_task: a synthetic anytime task process .
if(VERGE_WITH_DDS)
  add_executable(anytime_task main.cpp anytime_task_process.cpp)
  target_include_directories(anytime_task PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
  target_link_libraries(anytime_task PRIVATE verge_scheduler verge_dds CLI11::CLI11)
endif()
