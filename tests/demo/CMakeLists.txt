# The demo pipeline in a short form (tools/demo.sh with few frames,
# a high time scale and a tiny training): every task gets grants, outcomes come
# back, the report's PNGs exist, no process is left behind. About 40 s.
if(VERGE_WITH_DDS)
  math(EXPR _demo_budget "110 * ${VERGE_TEST_TIME_FACTOR}")  # tools/demo.sh's own bound (s)
  math(EXPR _demo_timeout "120 * ${VERGE_TEST_TIME_FACTOR}")
  add_test(NAME test_demo_short
           COMMAND /bin/bash ${CMAKE_CURRENT_SOURCE_DIR}/test_demo.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
                   ${_demo_budget})
  set_tests_properties(test_demo_short PROPERTIES TIMEOUT ${_demo_timeout} LABELS "demo;deploy;dds"
                       ENVIRONMENT SKIP_DEFAULT_XML_FILE=1)
endif()
