# verge: learned, time-constrained binocular vergence served to a real-time
# scheduler over Fast DDS. See README.md and docs/ARCHITECTURE.md.
cmake_minimum_required(VERSION 3.25)
project(verge VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(VERGE_WITH_DDS "Build the DDS types, library and components" ON)
option(VERGE_BUILD_TESTS "Build the test suite" ON)
option(VERGE_BUILD_BENCH "Build the Google Benchmark executable verge_bench" ON)
set(VERGE_SANITIZE "" CACHE STRING "Sanitizers: empty, 'address,undefined' or 'thread'")

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(VERGE_SANITIZE)
  add_compile_options(-fsanitize=${VERGE_SANITIZE} -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=${VERGE_SANITIZE})
endif()
# libFuzzer targets (tests/fuzz, tools/fuzz.sh): clang only; every library is
# built with coverage instrumentation, ASan and UBSan.
option(VERGE_FUZZ "Build the libFuzzer targets of tests/fuzz (clang)" OFF)
if(VERGE_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Threads REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d videoio)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
if(VERGE_WITH_DDS)
  find_package(fastcdr REQUIRED)
  find_package(fastrtps 2.9 REQUIRED)
endif()

# Every library under src/ registers itself here so that the command-line tool,
# the benchmark and the tests can link the whole project without a central list.
define_property(GLOBAL PROPERTY VERGE_LIBS BRIEF_DOCS "project libraries" FULL_DOCS "project libraries")
function(verge_register_library name)
  set_property(GLOBAL APPEND PROPERTY VERGE_LIBS ${name})
endfunction()

# Python with matplotlib (Debian's python3-matplotlib) draws every figure.
set(VERGE_PYTHON /usr/bin/python3 CACHE FILEPATH "Python interpreter with matplotlib")

if(VERGE_WITH_DDS)
  add_subdirectory(idl)
endif()
add_subdirectory(src)
add_subdirectory(scheduler)
add_subdirectory(components)

# `cmake --install` and `cpack -G DEB` (docs/DEPLOY.md, "Install").
include(cmake/Install.cmake)
include(cmake/Packaging.cmake)

if(VERGE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  # The C++ commands of tools/ (soak, latency, studies) use tests/support.
  add_subdirectory(tools)
endif()
