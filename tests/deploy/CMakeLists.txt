# Deployment tests: the launcher with small shell processes.
verge_add_test(test_launch
  SOURCES test_launch.cpp
  LIBS verge_launch_core
  LABELS deploy
  TIMEOUT 120)
add_dependencies(test_launch verge_launch)
target_compile_definitions(test_launch PRIVATE VERGE_LAUNCH_BIN="$<TARGET_FILE:verge_launch>")

if(VERGE_WITH_DDS)
  # Stand-ins for the scheduler and the vergence component (and intruders and
  # listeners) in the field and security tests; bin/deploy_peer.
  add_executable(deploy_peer deploy_peer.cpp)
  target_link_libraries(deploy_peer PRIVATE verge_dds CLI11::CLI11)
endif()

if(VERGE_WITH_DDS)
  verge_add_test(test_deploy_security
    SOURCES test_security.cpp
    LABELS deploy dds security
    TIMEOUT 90)
  add_dependencies(test_deploy_security deploy_peer)
  target_compile_definitions(test_deploy_security PRIVATE DEPLOY_PEER="$<TARGET_FILE:deploy_peer>")
endif()

if(VERGE_WITH_DDS)
  # The real processes on the field profile across network namespaces (one
  # case per variant: discovery server, initial peers), serving the Q-table of
  # the fixture components_learn (tests/components).
  math(EXPR _multihost_timeout "150 * ${VERGE_TEST_TIME_FACTOR}")
  verge_add_test(test_deploy_multihost
    SOURCES test_multihost.cpp
    LIBS verge_scheduler verge_common
    DEFINITIONS VERGE_LAUNCH_BIN="$<TARGET_FILE:verge_launch>" VERGE_TEST_TIME_FACTOR=${VERGE_TEST_TIME_FACTOR}
    DEPENDS verge_launch sim_head vergence_component scheduler anytime_task
    LABELS deploy dds netns
    TIMEOUT ${_multihost_timeout}
    FIXTURES components_learned)
endif()

if(VERGE_WITH_DDS)
  # `verge top` against the stand-ins.
  verge_add_test(test_deploy_top
    SOURCES test_top.cpp
    LABELS deploy dds
    TIMEOUT 60)
  add_dependencies(test_deploy_top deploy_peer verge)
  target_compile_definitions(test_deploy_top PRIVATE DEPLOY_PEER="$<TARGET_FILE:deploy_peer>"
                                                     VERGE_BIN="$<TARGET_FILE:verge>")
endif()

if(VERGE_WITH_DDS)
  # The components' clock-offset warning (dds/clock_skew.h) at process level:
  # anytime_task beside a stand-in scheduler whose clock is 1 s ahead.
  add_test(NAME test_clock_skew_warning
           COMMAND /bin/bash ${CMAKE_CURRENT_SOURCE_DIR}/test_clock_skew_warning.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(test_clock_skew_warning PROPERTIES TIMEOUT 60 LABELS "deploy;dds"
                       ENVIRONMENT SKIP_DEFAULT_XML_FILE=1)
endif()

if(VERGE_WITH_DDS)
  # The installed tree without the source tree (cmake --install, relocated,
  # the source hidden by a tmpfs in a private mount namespace: a short train
  # and the demo launch) and the .deb's dependencies (cpack -G DEB). About 70 s.
  math(EXPR _install_launch_budget "100 * ${VERGE_TEST_TIME_FACTOR}")  # the demo launch's bound (s)
  math(EXPR _install_timeout "240 * ${VERGE_TEST_TIME_FACTOR}")
  add_test(NAME test_install
           COMMAND /bin/bash ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
                   ${_install_launch_budget})
  set_tests_properties(test_install PROPERTIES TIMEOUT ${_install_timeout} LABELS "deploy;install;dds" SKIP_RETURN_CODE 77
                       ENVIRONMENT SKIP_DEFAULT_XML_FILE=1)
  # The real processes on their secure profiles (sim_head, vergence_component,
  # scheduler, two anytime tasks, verge record/top) against intruders; serves
  # the Q-table and profiles of the fixture components_learn (tests/components).
  add_executable(test_deploy_secure_deployment test_secure_deployment.cpp)
  target_link_libraries(test_deploy_secure_deployment PRIVATE verge_test_support GTest::gtest_main Threads::Threads)
  target_include_directories(test_deploy_secure_deployment PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(test_deploy_secure_deployment PRIVATE
      VERGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" VERGE_BINARY_DIR="${PROJECT_BINARY_DIR}"
      COMPONENTS_LEARNED_DIR="${PROJECT_BINARY_DIR}/components_learned" DEPLOY_PEER="$<TARGET_FILE:deploy_peer>")
  add_dependencies(test_deploy_secure_deployment deploy_peer verge sim_head vergence_component scheduler anytime_task)
  # One test case: add_test (gtest_discover_tests's PROPERTIES keep only the first of several labels).
  add_test(NAME test_deploy_secure_deployment COMMAND test_deploy_secure_deployment)
  math(EXPR _secure_timeout "90 * ${VERGE_TEST_TIME_FACTOR}")
  set_tests_properties(test_deploy_secure_deployment PROPERTIES TIMEOUT ${_secure_timeout} LABELS "deploy;security;dds"
                       ENVIRONMENT SKIP_DEFAULT_XML_FILE=1 FIXTURES_REQUIRED components_learned)
endif()
