# DDS types: fastddsgen runs on every idl/*.idl at build time. Nothing generated
# is committed. Output: ${CMAKE_BINARY_DIR}/idl_gen/<Name>{.h,.cxx,PubSubTypes.h,PubSubTypes.cxx}
find_program(FASTDDSGEN fastddsgen REQUIRED)
file(GLOB _idl_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.idl)
set(_gen_dir ${CMAKE_BINARY_DIR}/idl_gen)
file(MAKE_DIRECTORY ${_gen_dir})
set(_gen_srcs)
foreach(idl ${_idl_files})
  get_filename_component(_n ${idl} NAME_WE)
  set(_outs ${_gen_dir}/${_n}.h ${_gen_dir}/${_n}.cxx
            ${_gen_dir}/${_n}PubSubTypes.h ${_gen_dir}/${_n}PubSubTypes.cxx)
  add_custom_command(
    OUTPUT ${_outs}
    COMMAND ${FASTDDSGEN} -replace -cs -I ${CMAKE_CURRENT_SOURCE_DIR} -d ${_gen_dir} ${idl}
    DEPENDS ${idl} ${_idl_files}
    COMMENT "fastddsgen ${_n}.idl"
    VERBATIM)
  list(APPEND _gen_srcs ${_gen_dir}/${_n}.cxx ${_gen_dir}/${_n}PubSubTypes.cxx)
endforeach()
add_library(verge_idl ${_gen_srcs})
# Generated code is not ours to warn about.
target_compile_options(verge_idl PRIVATE -w)
target_include_directories(verge_idl SYSTEM PUBLIC ${_gen_dir})
target_link_libraries(verge_idl PUBLIC fastrtps fastcdr)
verge_register_library(verge_idl)
