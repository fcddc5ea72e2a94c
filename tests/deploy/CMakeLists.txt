# Deployment tests (issue 8): the launcher with small shell processes.
verge_add_test(test_launch
  SOURCES test_launch.cpp
  LIBS verge_launch_core
  LABELS deploy
  TIMEOUT 120)
add_dependencies(test_launch verge_launch)
target_compile_definitions(test_launch PRIVATE VERGE_LAUNCH_BIN="$<TARGET_FILE:verge_launch>")
