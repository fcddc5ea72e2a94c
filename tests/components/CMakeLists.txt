# Multi-process tests of sim_head and vergence_component. Each test
# case is its own process (gtest_discover_tests): its own DDS domain and UDP
# ports, children always killed. The Q-table and profiles they serve are
# trained once by the fixture test components_learn (vergence_component
# --train-only); a test run outside ctest trains them itself when missing.
if(NOT VERGE_WITH_DDS)
  return()
endif()
set(_learned ${PROJECT_BINARY_DIR}/components_learned)
add_executable(test_components test_components.cpp)
target_link_libraries(test_components PRIVATE verge_dds verge_learning verge_profiles verge_common verge_test_support
                                              GTest::gtest_main Threads::Threads)
target_include_directories(test_components PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(test_components PRIVATE VERGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                   VERGE_BINARY_DIR="${PROJECT_BINARY_DIR}"
                                                   COMPONENTS_LEARNED_DIR="${_learned}"
                                                   EARLY_THREAD_PRELOAD="$<TARGET_FILE:early_thread_preload>")
# early_thread_preload: tests/support (a thread before main() for the shutdown tests).
add_dependencies(test_components sim_head vergence_component scheduler anytime_task early_thread_preload)
add_test(NAME components_learn
         COMMAND vergence_component --train-only --train-trials 400 --eval-trials 40 --train-out ${_learned}
                 --task vergence)
set_tests_properties(components_learn PROPERTIES FIXTURES_SETUP components_learned TIMEOUT 600
                     ENVIRONMENT SKIP_DEFAULT_XML_FILE=1 LABELS components)
gtest_discover_tests(test_components DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 300 ENVIRONMENT SKIP_DEFAULT_XML_FILE=1 LABELS components
                                FIXTURES_REQUIRED components_learned)

# Forged samples from a second participant (tests/components/test_rogue_writers.cpp).
verge_add_test(test_rogue_writers
  SOURCES test_rogue_writers.cpp
  LIBS verge_dds verge_common
  DEFINITIONS COMPONENTS_LEARNED_DIR="${_learned}" VERGE_TEST_TIME_FACTOR=${VERGE_TEST_TIME_FACTOR}
  DEPENDS sim_head vergence_component
  LABELS components
  TIMEOUT 300
  FIXTURES components_learned)

# The real-camera path with files (no DDS, no child processes).
verge_add_test(test_video_camera
  SOURCES test_video_camera.cpp
  LIBS verge_cameras verge_common
  LABELS components
  TIMEOUT 120)
