# Persistence under SIGKILL and bad files (issue 9): runs the real `verge`
# executable. docs/RELIABILITY.md lists what is tried.
if(TARGET verge)
  verge_add_test(test_persistence SOURCES test_persistence.cpp LIBS verge_learning verge_profiles verge_common
                 LABELS reliability TIMEOUT 900)
  add_dependencies(test_persistence verge)
endif()
