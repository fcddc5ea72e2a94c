# Persistence under SIGKILL and bad files (issue 9): runs the real `verge`
# executable. docs/RELIABILITY.md lists what is tried.
if(TARGET verge)
  verge_add_test(test_persistence SOURCES test_persistence.cpp LIBS verge_learning verge_profiles verge_common
                 LABELS reliability TIMEOUT 900)
  add_dependencies(test_persistence verge)
endif()

# Faults inside a perception-action cycle (issue 9): the real BudgetExecutor,
# Cia402Axis, CanOpenMaster and DriveEmulator on the in-memory (and
# fault-injecting) bus, virtual clock, scripted camera.
verge_add_test(test_faults_cycle SOURCES test_faults_cycle.cpp LIBS verge_vergence verge_can verge_vision
               LABELS reliability TIMEOUT 120)
