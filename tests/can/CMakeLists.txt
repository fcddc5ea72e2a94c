verge_add_test(test_can
  SOURCES test_can_frame.cpp test_sdo.cpp test_cia402.cpp test_transports.cpp
  LIBS verge_can verge_emulator
  LABELS can
  TIMEOUT 120)
