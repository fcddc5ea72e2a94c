# The demo pipeline of issue 8 in a short form (tools/demo.sh with few frames,
# a high time scale and a tiny training): every task gets grants, outcomes come
# back, the report's PNGs exist, no process is left behind. About 40 s.
if(VERGE_WITH_DDS)
  add_test(NAME test_demo_short
           COMMAND /bin/bash ${CMAKE_CURRENT_SOURCE_DIR}/test_demo.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  set_tests_properties(test_demo_short PROPERTIES TIMEOUT 120 LABELS "demo;deploy;dds"
                       ENVIRONMENT SKIP_DEFAULT_XML_FILE=1)
endif()
