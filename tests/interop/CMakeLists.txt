# Interoperability with Eclipse Cyclone DDS (docs/INTEROP.md): a C peer whose
# types idlc generates from the same idl/ files as fastddsgen, run against
# our Fast DDS endpoints (src/dds). Needs cyclonedds-dev and cyclonedds-tools
# (idlc), which tools/setup.sh installs; without them the test is skipped.
find_package(CycloneDDS CONFIG QUIET)
find_program(CYCLONEDDS_IDLC idlc)
if(NOT CycloneDDS_FOUND OR NOT CYCLONEDDS_IDLC)
  message(STATUS "Cyclone DDS or its idlc not found (Debian: cyclonedds-dev cyclonedds-tools): "
                 "test_cyclone_interop is not built")
  return()
endif()

set(_idl_dir ${PROJECT_SOURCE_DIR}/idl)
set(_gen_dir ${CMAKE_CURRENT_BINARY_DIR}/idlc_gen)
file(MAKE_DIRECTORY ${_gen_dir})
file(GLOB _idl_files CONFIGURE_DEPENDS ${_idl_dir}/*.idl)
set(_gen_srcs)
foreach(idl ${_idl_files})
  get_filename_component(_n ${idl} NAME_WE)
  add_custom_command(
    OUTPUT ${_gen_dir}/${_n}.c ${_gen_dir}/${_n}.h
    COMMAND ${CYCLONEDDS_IDLC} -I ${_idl_dir} -o ${_gen_dir} ${idl}
    DEPENDS ${idl} ${_idl_files}
    COMMENT "idlc ${_n}.idl"
    VERBATIM)
  list(APPEND _gen_srcs ${_gen_dir}/${_n}.c)
endforeach()

add_executable(cyclone_peer cyclone_peer.c ${_gen_srcs})
set_target_properties(cyclone_peer PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)
target_include_directories(cyclone_peer PRIVATE ${_gen_dir})
target_link_libraries(cyclone_peer PRIVATE CycloneDDS::ddsc m)
# The peer stands for a foreign program: never sanitizer-instrumented (the
# sanitizer and fuzz trees would otherwise report on Cyclone's own memory).
target_compile_options(cyclone_peer PRIVATE -fno-sanitize=all)
target_link_options(cyclone_peer PRIVATE -fno-sanitize=all)

# Not verge_add_test: its gtest_discover_tests passes one label only (a list
# is split into properties), and this test has two. One ctest case per gtest
# case, as discovery would make them.
add_executable(test_cyclone_interop test_cyclone_interop.cpp)
target_link_libraries(test_cyclone_interop PRIVATE verge_dds verge_test_support GTest::gtest_main Threads::Threads)
target_include_directories(test_cyclone_interop PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(test_cyclone_interop PRIVATE VERGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                        CYCLONE_PEER="$<TARGET_FILE:cyclone_peer>")
add_dependencies(test_cyclone_interop cyclone_peer)
math(EXPR _interop_timeout "30 * ${VERGE_TEST_TIME_FACTOR}")
foreach(_case SamplesCrossBothWaysIntactAndACleanExitIsNoticed AKilledCyclonePeerIsNoticedFromItsLeaseAlone
              StereoFramesReachACyclonePeerIntact)
  add_test(NAME CycloneInterop.${_case} COMMAND test_cyclone_interop --gtest_filter=CycloneInterop.${_case})
  set_tests_properties(CycloneInterop.${_case} PROPERTIES
    LABELS "dds;interop" TIMEOUT ${_interop_timeout} ENVIRONMENT SKIP_DEFAULT_XML_FILE=1
    # A renamed case would otherwise pass by running nothing.
    FAIL_REGULAR_EXPRESSION "0 tests from 0 test suites ran")
endforeach()
