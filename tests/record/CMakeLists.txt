# Record and replay: verge record --frames records sim_head's
# StereoFrames, verge replay publishes them again with their timing, and a
# second recorder receives the same frames. About 15 s.
if(VERGE_WITH_DDS)
  add_test(NAME test_record_replay
           COMMAND /bin/bash ${CMAKE_CURRENT_SOURCE_DIR}/test_record_replay.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  set_tests_properties(test_record_replay PROPERTIES TIMEOUT 90 LABELS "record;deploy;dds"
                       ENVIRONMENT SKIP_DEFAULT_XML_FILE=1)
endif()

# Replay into the vergence component: recorded frames through verge replay are
# the component's only camera (sim_head --no-frames drives the axes); the
# scheduler's grants are executed on them. Uses the components_learn fixture's
# Q-table and profiles (tests/components). About 26 s.
if(VERGE_WITH_DDS)
  add_test(NAME test_replay_component
           COMMAND /bin/bash ${CMAKE_CURRENT_SOURCE_DIR}/test_replay_component.sh ${PROJECT_SOURCE_DIR}
                   ${PROJECT_BINARY_DIR} ${PROJECT_BINARY_DIR}/components_learned)
  set_tests_properties(test_replay_component PROPERTIES TIMEOUT 150 LABELS "record;deploy;dds;components"
                       ENVIRONMENT SKIP_DEFAULT_XML_FILE=1 FIXTURES_REQUIRED components_learned)
endif()
