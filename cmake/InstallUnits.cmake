# Install-time part of cmake/Install.cmake: makes the systemd units and
# verge.env from deploy/systemd/*.in for the prefix of this installation
# (CMAKE_INSTALL_PREFIX as `cmake --install --prefix` or CPack set it) and
# installs them: units to <prefix>/lib/systemd/system, verge.env (the
# template of /etc/verge/verge.env) to <prefix>/share/verge/systemd.
# In: VERGE_UNIT_TEMPLATES, VERGE_UNIT_FILES, VERGE_UNIT_WORK_DIR,
# VERGE_REL_BINDIR, VERGE_REL_DATADIR (set by install(CODE) just before).
function(_verge_full out rel)
  if(IS_ABSOLUTE "${rel}")
    set(${out} "${rel}" PARENT_SCOPE)
  else()
    set(${out} "${CMAKE_INSTALL_PREFIX}/${rel}" PARENT_SCOPE)
  endif()
endfunction()
_verge_full(CMAKE_INSTALL_FULL_BINDIR "${VERGE_REL_BINDIR}")
_verge_full(VERGE_INSTALL_FULL_DATADIR "${VERGE_REL_DATADIR}")

# One work folder per destination: a `cmake --install` and a cpack run side by side do not meet.
string(MD5 _key "$ENV{DESTDIR}|${CMAKE_INSTALL_PREFIX}")
set(VERGE_UNIT_WORK_DIR "${VERGE_UNIT_WORK_DIR}/${_key}")
file(REMOVE_RECURSE "${VERGE_UNIT_WORK_DIR}")
set(_units ${VERGE_UNIT_FILES})
set(_env "")
foreach(_in ${VERGE_UNIT_TEMPLATES})
  get_filename_component(_name "${_in}" NAME)
  string(REGEX REPLACE "\\.in$" "" _name "${_name}")
  configure_file("${_in}" "${VERGE_UNIT_WORK_DIR}/${_name}" @ONLY)
  if(_name MATCHES "\\.env$")
    list(APPEND _env "${VERGE_UNIT_WORK_DIR}/${_name}")
  else()
    list(APPEND _units "${VERGE_UNIT_WORK_DIR}/${_name}")
  endif()
endforeach()
file(INSTALL DESTINATION "${CMAKE_INSTALL_PREFIX}/lib/systemd/system" TYPE FILE FILES ${_units})
file(INSTALL DESTINATION "${VERGE_INSTALL_FULL_DATADIR}/systemd" TYPE FILE FILES ${_env})
