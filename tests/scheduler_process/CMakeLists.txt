# Multi-process tests of the scheduler (issue 7): the scheduler and anytime
# task executables as child processes, each test on its own DDS domain.
if(VERGE_WITH_DDS)
  verge_add_test(test_scheduler_process
    SOURCES test_scheduler_process.cpp
    LIBS verge_scheduler verge_dds
    LABELS dds multiprocess
    TIMEOUT 120)
  target_include_directories(test_scheduler_process PRIVATE ${PROJECT_SOURCE_DIR}/tests/dds)
  add_dependencies(test_scheduler_process scheduler anytime_task)
endif()
