# Persistence under SIGKILL and bad files: runs the real `verge`
# executable. docs/RELIABILITY.md lists what is tried.
if(TARGET verge)
  verge_add_test(test_persistence SOURCES test_persistence.cpp LIBS verge_learning verge_profiles verge_common
                 LABELS reliability TIMEOUT 900)
  add_dependencies(test_persistence verge)
endif()

# The soak (bin/verge_soak and its ctest version soak_short) is a command:
# tools/soak (tools/CMakeLists.txt).

# Faults inside a perception-action cycle: the real BudgetExecutor,
# Cia402Axis, CanOpenMaster and DriveEmulator on the in-memory (and
# fault-injecting) bus, virtual clock, scripted camera.
verge_add_test(test_faults_cycle SOURCES test_faults_cycle.cpp LIBS verge_vergence verge_can verge_emulator verge_vision
               LABELS reliability TIMEOUT 120)

# Faults across processes: the real sim_head, vergence_component,
# scheduler and anytime_task as children, killed (SIGKILL) mid-grant, and fed
# garbage by raw DDS participants. Serves the Q-table of the ctest fixture
# components_learn (tests/components); run alone it trains one if missing.
if(VERGE_WITH_DDS AND TARGET vergence_component AND TARGET scheduler AND TARGET sim_head AND TARGET anytime_task)
  verge_add_test(test_faults_processes
    SOURCES test_faults_processes.cpp
    LIBS verge_scheduler verge_dds verge_can verge_common
    DEFINITIONS COMPONENTS_LEARNED_DIR="${PROJECT_BINARY_DIR}/components_learned"
    DEPENDS scheduler anytime_task sim_head vergence_component
    LABELS reliability multiprocess
    TIMEOUT 180
    FIXTURES components_learned)
endif()
