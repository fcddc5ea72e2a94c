# scheduler: the scheduler process, SchedulerCore over Fast DDS.
if(VERGE_WITH_DDS)
  add_executable(scheduler main.cpp scheduler_process.cpp)
  target_include_directories(scheduler PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
  target_link_libraries(scheduler PRIVATE verge_scheduler verge_dds CLI11::CLI11)
endif()
