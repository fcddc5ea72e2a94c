# Record and replay (issue 8): verge record --frames records sim_head's
# StereoFrames, verge replay publishes them again with their timing, and a
# second recorder receives the same frames. About 15 s.
if(VERGE_WITH_DDS)
  add_test(NAME test_record_replay
           COMMAND /bin/bash ${CMAKE_CURRENT_SOURCE_DIR}/test_record_replay.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  set_tests_properties(test_record_replay PROPERTIES TIMEOUT 90 LABELS "record;deploy;dds"
                       ENVIRONMENT SKIP_DEFAULT_XML_FILE=1)
endif()
