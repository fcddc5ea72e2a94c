# DDS tests: two participants in one process on the loopback profile, each
# test in its own domain (derived from the pid, see dds_test_util.h).
add_executable(dds_test_peer dds_test_peer.cpp)
target_link_libraries(dds_test_peer PRIVATE verge_dds)
verge_add_test(test_dds
  SOURCES test_validate.cpp test_grant_tracker.cpp test_convert.cpp test_endpoints.cpp test_garbage.cpp
          test_liveliness.cpp
  LIBS verge_dds
  LABELS dds
  TIMEOUT 120)
add_dependencies(test_dds dds_test_peer)
target_compile_definitions(test_dds PRIVATE DDS_TEST_PEER="$<TARGET_FILE:dds_test_peer>")
# ClockSkewMonitor on synthetic timestamps (no DDS traffic).
verge_add_test(test_clock_skew
  SOURCES test_clock_skew.cpp
  LIBS verge_dds
  LABELS dds
  TIMEOUT 60)
# The domain / QoS-profile rule of every process (no DDS traffic).
verge_add_test(test_dds_choice
  SOURCES test_dds_choice.cpp
  LIBS verge_dds
  LABELS dds
  TIMEOUT 60)
