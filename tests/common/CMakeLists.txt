verge_add_test(test_common SOURCES test_event_loop.cpp test_atomic_file.cpp test_yaml_util.cpp test_signals.cpp test_data_dir.cpp test_log.cpp test_test_domain.cpp
  LIBS verge_common)
