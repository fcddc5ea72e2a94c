# The CAN stack on a real Linux kernel under qemu (this machine's kernel has
# no CAN). verge_kernel_test is statically linked from the same sources as
# verge_can, verge_emulator, verge_drive and the parts of verge_common it needs: Debian ships
# no libspdlog.a or libfmt.a, so their compiled parts come from log_impl.cpp;
# yaml-cpp links from libyaml-cpp.a. tools/kernel/run_qemu.sh builds the
# initramfs, boots Debian's stock kernel and maps the result back.
# Sanitizer trees (VERGE_SANITIZE, VERGE_FUZZ): the sanitizer runtimes cannot be
# linked into a -static executable, so the qemu tests are not built there.
if(VERGE_SANITIZE OR VERGE_FUZZ)
  message(STATUS "verge_kernel_test: not built in a sanitizer tree (static executable)")
  return()
endif()
find_library(VERGE_YAML_CPP_STATIC NAMES libyaml-cpp.a)
find_file(VERGE_LIBC_STATIC NAMES libc.a PATHS /usr/lib/x86_64-linux-gnu)
if(NOT VERGE_YAML_CPP_STATIC OR NOT VERGE_LIBC_STATIC OR NOT CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  message(STATUS "verge_kernel_test: no static yaml-cpp/libc or not x86-64; the qemu CAN tests are not built")
  return()
endif()

set(_common ${PROJECT_SOURCE_DIR}/src/common)
add_executable(verge_kernel_test
  kernel_test_main.cpp
  log_impl.cpp
  ${VERGE_CAN_SOURCES}
  ${PROJECT_SOURCE_DIR}/src/emulator/drive_emulator.cpp ${PROJECT_SOURCE_DIR}/src/emulator/emulated_drive.cpp
  ${PROJECT_SOURCE_DIR}/src/sim/drive_model.cpp
  ${_common}/error.cpp ${_common}/log.cpp ${_common}/clock.cpp ${_common}/event_loop.cpp
  ${_common}/yaml_util.cpp ${_common}/atomic_file.cpp ${_common}/data_dir.cpp)
target_include_directories(verge_kernel_test PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(verge_kernel_test PRIVATE SPDLOG_COMPILED_LIB SPDLOG_FMT_EXTERNAL)
target_link_libraries(verge_kernel_test PRIVATE ${VERGE_YAML_CPP_STATIC} Threads::Threads)
target_link_options(verge_kernel_test PRIVATE -static)

set(_runner ${PROJECT_SOURCE_DIR}/tools/kernel/run_qemu.sh)
foreach(mode vcan kvaser)
  add_test(NAME kernel.socketcan_${mode}
           COMMAND ${_runner} --mode ${mode} --binary $<TARGET_FILE:verge_kernel_test>
                   --build-dir ${PROJECT_BINARY_DIR} --axes ${PROJECT_SOURCE_DIR}/deploy/axes)
  set_tests_properties(kernel.socketcan_${mode} PROPERTIES TIMEOUT 240 SKIP_RETURN_CODE 77 LABELS "can;kernel;qemu")
endforeach()
