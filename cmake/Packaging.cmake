# The Debian package: `cpack -G DEB` in the build folder (after the build)
# writes verge_<version>_<arch>.deb of the install rules (cmake/Install.cmake)
# with prefix /usr. The shared-library dependencies are Debian's own
# packages, found by dpkg-shlibdeps (packages dpkg-dev and file); the tools
# the installed scripts and units call are Recommends/Suggests.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME verge)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "verge")
set(CPACK_PACKAGE_CONTACT "verge maintainers <verge@localhost>")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "verge maintainers <verge@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "learned, time-constrained binocular vergence served to a real-time scheduler over Fast DDS")
# The extended description; CPack puts the summary above it and indents it.
string(CONCAT CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "A stereo head's vergence learned by reinforcement (Q-learning on a\n"
    "simulated rig), served as an anytime task to a scheduler that allocates\n"
    "processing cycles by performance profiles; CANopen (CiA 402) drives over\n"
    "SocketCAN or CAN over UDP, a simulated stereo head, a launcher and\n"
    "systemd units. Data (QoS, configuration, axes, scenarios, launch files)\n"
    "in /usr/share/verge.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
# Install with DESTDIR and prefix /usr (not into a staging prefix), so that
# the systemd units made at install time name /usr/bin (cmake/InstallUnits.cmake).
set(CPACK_SET_DESTDIR ON)
set(CPACK_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_STRIP_FILES ON)  # as Debian ships executables
# openssl: security/make_certs.sh; fastdds-tools: the discovery server unit
# (fastdds discovery); python3-matplotlib/numpy: `verge` report figures (plots/).
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "openssl, fastdds-tools, python3, python3-matplotlib, python3-numpy")
# can-utils: candump/cansend on a real bus; chrony: check_time_sync.sh.
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "can-utils, chrony")
include(CPack)
