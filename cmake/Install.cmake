# Install rules (`cmake --install build --prefix P`, and the .deb of
# cmake/Packaging.cmake): the executables in P/bin, the deploy/ layout in
# P/share/verge (so that relative paths inside configuration files, e.g.
# `axes: [../axes/pan.yaml]`, still resolve), the systemd units in
# P/lib/systemd/system, the documentation in P/share/doc/verge. At run time
# the executables find P/share/verge from their own location
# (src/common/data_dir.h): the tree is relocatable as a whole.
include(GNUInstallDirs)
set(VERGE_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/verge)

# Product executables only (no tests, benchmarks or test stand-ins).
foreach(_exe verge verge_launch sim_head vergence_component scheduler anytime_task)
  if(TARGET ${_exe})
    install(TARGETS ${_exe} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endforeach()

# deploy/<folder> -> share/verge/<folder>; shell scripts stay executable.
set(_exec_perms OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
foreach(_dir qos config axes scenarios scenes profiles launch experiments)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/deploy/${_dir} DESTINATION ${VERGE_INSTALL_DATADIR}
          PATTERN "*.sh" PERMISSIONS ${_exec_perms})
endforeach()
install(PROGRAMS ${PROJECT_SOURCE_DIR}/deploy/security/make_certs.sh DESTINATION ${VERGE_INSTALL_DATADIR}/security)
install(PROGRAMS ${PROJECT_SOURCE_DIR}/deploy/systemd/check_time_sync.sh DESTINATION ${VERGE_INSTALL_DATADIR}/systemd)
# The plotting scripts `verge` runs (components/verge/cli.cpp: share/verge/plots).
file(GLOB _plot_scripts CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tools/plots/*.py)
install(FILES ${_plot_scripts} DESTINATION ${VERGE_INSTALL_DATADIR}/plots)
# The photographs of the photo scenes, as tools/fetch_textures.sh extracted
# them into the build (OpenCV's example data, from Debian's opencv-doc):
# share/verge/textures, found by DefaultTextureDir(). Absent: not installed,
# and photo scenes need VERGE_TEXTURE_DIR.
install(DIRECTORY ${PROJECT_BINARY_DIR}/data/textures DESTINATION ${VERGE_INSTALL_DATADIR} OPTIONAL)

install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})

# systemd units: deploy/systemd/*.in name the installed executables, so they
# are made at install time for the prefix in use then (`--prefix`, or /usr
# in the .deb): cmake/InstallUnits.cmake.
file(GLOB _unit_templates CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/deploy/systemd/*.in)
file(GLOB _unit_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/deploy/systemd/*.service
                                        ${PROJECT_SOURCE_DIR}/deploy/systemd/*.target)
install(CODE "
  set(VERGE_UNIT_TEMPLATES \"${_unit_templates}\")
  set(VERGE_UNIT_FILES \"${_unit_files}\")
  set(VERGE_UNIT_WORK_DIR \"${PROJECT_BINARY_DIR}/install_units\")
  set(VERGE_REL_BINDIR \"${CMAKE_INSTALL_BINDIR}\")
  set(VERGE_REL_DATADIR \"${VERGE_INSTALL_DATADIR}\")")
install(SCRIPT ${PROJECT_SOURCE_DIR}/cmake/InstallUnits.cmake)
