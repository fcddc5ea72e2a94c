# The C++ commands of tools/ (the scripts beside them need no build): they
# drive or measure the project the way its tests do, and are neither tests nor
# installed. Added after tests/ (CMakeLists.txt): they use tests/support
# (verge_test_support) and the tests' fixture components_learned.
#   soak/      bin/verge_soak: the soak of the deployment (docs/RELIABILITY.md
#              "Soak"); its 300-grant version is the ctest test soak_short
#   latency/   bin/components_latency: the latency figures of docs/BENCHMARKS.md
#   studies/   bin/verge_reliability_study: the reliability bit against the true
#              offset for matcher variants (docs/REPRODUCTION.md, docs/VISION.md)
set(_learned ${PROJECT_BINARY_DIR}/components_learned)

if(VERGE_WITH_DDS AND TARGET sim_head AND TARGET vergence_component AND TARGET anytime_task)
  add_executable(verge_soak soak/soak.cpp)
  target_link_libraries(verge_soak PRIVATE verge_dds verge_common verge_test_support Threads::Threads)
  target_include_directories(verge_soak PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_definitions(verge_soak PRIVATE VERGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                VERGE_BINARY_DIR="${PROJECT_BINARY_DIR}"
                                                COMPONENTS_LEARNED_DIR="${_learned}")
  add_dependencies(verge_soak sim_head vergence_component anytime_task)
  # 300 grants, checking only that no outcome is lost or duplicated (no RSS check).
  add_test(NAME soak_short COMMAND verge_soak --grants 300 --vergence-period 0.2)
  set_tests_properties(soak_short PROPERTIES TIMEOUT 300 ENVIRONMENT SKIP_DEFAULT_XML_FILE=1
                       LABELS "reliability;multiprocess;dds" FIXTURES_REQUIRED components_learned)

  add_executable(components_latency latency/components_latency.cpp)
  target_link_libraries(components_latency PRIVATE verge_dds verge_common verge_test_support Threads::Threads)
  target_include_directories(components_latency PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_definitions(components_latency PRIVATE VERGE_BINARY_DIR="${PROJECT_BINARY_DIR}"
                                                        COMPONENTS_LEARNED_DIR="${_learned}")
  add_dependencies(components_latency sim_head vergence_component)
endif()

if(TARGET verge_vision)
  add_executable(verge_reliability_study studies/reliability_study.cpp)
  target_link_libraries(verge_reliability_study PRIVATE verge_sim verge_vision verge_test_support CLI11::CLI11)
endif()
