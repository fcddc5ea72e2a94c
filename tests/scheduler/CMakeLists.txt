file(GLOB _sched_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
verge_add_test(test_scheduler SOURCES ${_sched_tests} LIBS verge_scheduler)
