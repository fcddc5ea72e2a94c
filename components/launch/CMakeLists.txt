# verge_launch: the launcher of multi-process deployments. The
# configuration and supervision code is a small library so that tests can
# check the launch file parser directly; it is not a project library (the
# `verge` tool does not link it).
add_library(verge_launch_core STATIC launch_config.cpp supervisor.cpp)
target_include_directories(verge_launch_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(verge_launch_core PUBLIC verge_common)
add_executable(verge_launch main.cpp)
target_link_libraries(verge_launch PRIVATE verge_launch_core CLI11::CLI11)
target_compile_definitions(verge_launch PRIVATE VERGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
