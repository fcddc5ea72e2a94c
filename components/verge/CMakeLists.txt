# The command-line tool for people. Each cmd_*.cpp registers its subcommands
# through verge::cli::Registrar, so adding a command touches one file.
file(GLOB _verge_cmds CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(verge main.cpp cli.cpp ${_verge_cmds})
get_property(_libs GLOBAL PROPERTY VERGE_LIBS)
target_link_libraries(verge PRIVATE ${_libs} CLI11::CLI11)
target_include_directories(verge PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(verge PRIVATE VERGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
