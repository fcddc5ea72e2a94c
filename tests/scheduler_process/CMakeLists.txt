# Multi-process tests of the scheduler: the scheduler and anytime
# task executables as child processes, each test on its own DDS domain.
if(VERGE_WITH_DDS)
  verge_add_test(test_scheduler_process
    SOURCES test_scheduler_process.cpp test_grant_start_race.cpp
    LIBS verge_scheduler verge_dds
    LABELS dds multiprocess
    TIMEOUT 120)
  add_dependencies(test_scheduler_process scheduler anytime_task)
  # The full deployment (scheduler, sim_head, vergence_component, two anytime
  # tasks) serves the Q-table trained by the fixture components_learn of
  # tests/components.
  add_executable(test_full_deployment test_full_deployment.cpp)
  target_link_libraries(test_full_deployment PRIVATE verge_scheduler verge_dds verge_common verge_test_support
                                                     GTest::gtest_main Threads::Threads)
  target_include_directories(test_full_deployment PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(test_full_deployment PRIVATE VERGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                          VERGE_BINARY_DIR="${PROJECT_BINARY_DIR}"
                                                          COMPONENTS_LEARNED_DIR="${PROJECT_BINARY_DIR}/components_learned")
  add_dependencies(test_full_deployment scheduler anytime_task sim_head vergence_component)
  gtest_discover_tests(test_full_deployment DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 180 ENVIRONMENT SKIP_DEFAULT_XML_FILE=1 LABELS multiprocess
                                  FIXTURES_REQUIRED components_learned)
endif()
