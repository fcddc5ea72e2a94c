# One Google Benchmark executable for the whole project: bin/verge_bench.
# Each area adds a bench_<area>.cpp here. Figures go to docs/BENCHMARKS.md.
find_package(benchmark REQUIRED)
file(GLOB _bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
if(NOT VERGE_WITH_DDS)
  list(FILTER _bench_srcs EXCLUDE REGEX "bench_(dds|components)")
endif()
if(_bench_srcs)
  add_executable(verge_bench ${_bench_srcs})
  get_property(_libs GLOBAL PROPERTY VERGE_LIBS)
  target_link_libraries(verge_bench PRIVATE ${_libs} verge_test_support benchmark::benchmark_main)
  target_include_directories(verge_bench PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(verge_bench PRIVATE VERGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
