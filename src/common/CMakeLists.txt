# verge_common: errors, logging, atomic files, clocks and the event loop.
# No OpenCV and no DDS here, so that the CAN stack can link it statically.
add_library(verge_common error.cpp log.cpp atomic_file.cpp checksummed_file.cpp clock.cpp event_loop.cpp yaml_util.cpp
            realtime.cpp signals.cpp data_dir.cpp child_process.cpp)
target_include_directories(verge_common PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(verge_common PUBLIC spdlog::spdlog fmt::fmt yaml-cpp Threads::Threads)
verge_register_library(verge_common)
# DataDir()'s last resort, a build tree: the source tree's deploy/ (only
# data_dir.cpp sees it, so that moving the source tree rebuilds one file).
set_property(SOURCE data_dir.cpp APPEND PROPERTY COMPILE_DEFINITIONS VERGE_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/deploy")
