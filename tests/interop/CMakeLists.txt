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

verge_add_test(test_cyclone_interop
  SOURCES test_cyclone_interop.cpp
  LIBS verge_dds
  LABELS dds interop
  TIMEOUT 30)
add_dependencies(test_cyclone_interop cyclone_peer)
target_compile_definitions(test_cyclone_interop PRIVATE CYCLONE_PEER="$<TARGET_FILE:cyclone_peer>")
