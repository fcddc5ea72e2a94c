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
  verge_add_test(test_full_deployment
    SOURCES test_full_deployment.cpp
    LIBS verge_scheduler verge_dds verge_common
    DEFINITIONS COMPONENTS_LEARNED_DIR="${PROJECT_BINARY_DIR}/components_learned"
    DEPENDS scheduler anytime_task sim_head vergence_component
    LABELS multiprocess
    TIMEOUT 180
    FIXTURES components_learned)
endif()
