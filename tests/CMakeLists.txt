# Tests live in one folder per library (tests/<part>/test_*.cpp); each folder's
# CMakeLists.txt calls verge_add_test. Benchmarks: tests/bench -> bin/verge_bench.
# What the tests share (waits, child processes, domain, ports) is in
# tests/support (the library verge_test_support), added first.
include(GoogleTest)
find_package(GTest REQUIRED)
add_subdirectory(support)

# The end-to-end tests whose whole run has a wall-clock budget (tools/demo.sh
# in test_demo_short) multiply it by this: a sanitizer tree (VERGE_SANITIZE,
# VERGE_FUZZ) runs the same work about 3 times slower (docs/RELIABILITY.md,
# "Sanitizers"). Bounds inside the tests stay what they are.
if(VERGE_SANITIZE OR VERGE_FUZZ)
  set(VERGE_TEST_TIME_FACTOR 3)
else()
  set(VERGE_TEST_TIME_FACTOR 1)
endif()

# verge_add_test(NAME SOURCES... LIBS ... [LABELS ...] [TIMEOUT s] [DEFINITIONS ...]
#                [DEPENDS ...] [FIXTURES ...]): DEFINITIONS besides VERGE_SOURCE_DIR and
# VERGE_BINARY_DIR, DEPENDS the programs a multi-process test starts, FIXTURES
# the ctest fixtures its cases require (components_learned).
function(verge_add_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS;LABELS;DEFINITIONS;DEPENDS;FIXTURES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} verge_test_support GTest::gtest_main GTest::gmock Threads::Threads)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE VERGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             VERGE_BINARY_DIR="${PROJECT_BINARY_DIR}" ${T_DEFINITIONS})
  if(T_DEPENDS)
    add_dependencies(${name} ${T_DEPENDS})
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  set(_props TIMEOUT ${T_TIMEOUT}
             ENVIRONMENT SKIP_DEFAULT_XML_FILE=1)
  # Before LABELS: gtest_discover_tests splits a list of labels into
  # properties of their own, which would shift the ones after them.
  if(T_FIXTURES)
    list(APPEND _props FIXTURES_REQUIRED "${T_FIXTURES}")
  endif()
  if(T_LABELS)
    list(APPEND _props LABELS "${T_LABELS}")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${_props})
endfunction()

file(GLOB _test_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${_test_dirs})
  get_filename_component(_name ${dir} NAME)
  if((_name STREQUAL "dds" OR _name STREQUAL "interop") AND NOT VERGE_WITH_DDS)
    continue()
  endif()
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt AND NOT _name STREQUAL "bench" AND NOT _name STREQUAL "support")
    add_subdirectory(${dir})
  endif()
endforeach()

if(VERGE_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# docs/architecture.dot (and so docs/ARCHITECTURE.md's picture) is the build's
# current dependency graph (tools/architecture.py --check).
add_test(NAME architecture_graph COMMAND ${VERGE_PYTHON} ${PROJECT_SOURCE_DIR}/tools/architecture.py --check)
set_tests_properties(architecture_graph PROPERTIES LABELS docs TIMEOUT 180)
# What each folder may #include (tools/check_layering.py): the vergence
# runtime and the real head's libraries nothing of src/sim or src/rig, no
# process folder another's files.
add_test(NAME layering_includes COMMAND ${VERGE_PYTHON} ${PROJECT_SOURCE_DIR}/tools/check_layering.py)
set_tests_properties(layering_includes PROPERTIES LABELS docs TIMEOUT 60)
# No function over 80 lines without a reason beside it (tools/long_functions.py).
add_test(NAME long_functions COMMAND ${VERGE_PYTHON} ${PROJECT_SOURCE_DIR}/tools/long_functions.py --max 80)
set_tests_properties(long_functions PROPERTIES LABELS docs TIMEOUT 60)
# tools/plots/accuracy_table.py, whose tables and figures the reports quote,
# on a small generated trials.csv (tests/plots/test_accuracy_table.py).
add_test(NAME plots_accuracy_table COMMAND ${VERGE_PYTHON} ${PROJECT_SOURCE_DIR}/tests/plots/test_accuracy_table.py)
set_tests_properties(plots_accuracy_table PROPERTIES LABELS docs TIMEOUT 120)
