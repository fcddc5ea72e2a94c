# libFuzzer targets ("bad input"): built only with -DVERGE_FUZZ=ON and
# clang (see docs/RELIABILITY.md and tools/fuzz.sh). Nothing here is a ctest
# test; tools/fuzz.sh runs each target for a bounded time on tests/fuzz/corpus/<target>.
if(NOT VERGE_FUZZ)
  return()
endif()

# verge_add_fuzzer(NAME SOURCE LIBS...)
function(verge_add_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests
                                             ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE VERGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_property(GLOBAL APPEND PROPERTY VERGE_FUZZERS ${name})
endfunction()

verge_add_fuzzer(fuzz_can_frame fuzz_can_frame.cpp verge_can)
verge_add_fuzzer(fuzz_cannelloni fuzz_cannelloni.cpp verge_can)
verge_add_fuzzer(fuzz_canopen fuzz_canopen.cpp verge_can verge_emulator)
verge_add_fuzzer(fuzz_checksummed_file fuzz_checksummed_file.cpp verge_learning verge_profiles verge_common)
verge_add_fuzzer(fuzz_yaml_config fuzz_yaml_config.cpp verge_rig verge_sim verge_can verge_scheduler
                 verge_launch_core)
if(VERGE_WITH_DDS)
  verge_add_fuzzer(fuzz_dds_validate fuzz_dds_validate.cpp verge_dds)
endif()
get_property(_fuzzers GLOBAL PROPERTY VERGE_FUZZERS)
add_custom_target(fuzzers DEPENDS ${_fuzzers})
