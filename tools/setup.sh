#!/usr/bin/env bash
# Set-up for a fresh Debian bookworm machine: installs every dependency with
# apt (when something is missing), extracts the example photographs used as
# textures, and configures and builds Release into build/ (executables in
# build/bin/). Safe to run again: it only does what is not done yet.
#
#   tools/setup.sh            install if needed, then build
#   BUILD_DIR=b tools/setup.sh  another build folder
#   VERGE_CMAKE_ARGS="-DVERGE_SANITIZE=address,undefined" tools/setup.sh
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
JOBS=${JOBS:-2}

PACKAGES=(
  build-essential cmake ninja-build pkg-config
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools default-jre-headless
  libopencv-dev opencv-doc libeigen3-dev
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  libyaml-cpp-dev libcli11-dev libspdlog-dev libfmt-dev
  python3 python3-matplotlib python3-numpy python3-yaml
  qemu-system-x86 busybox-static cpio kmod openssl iproute2 can-utils
  dpkg-dev file
  cyclonedds-dev cyclonedds-tools libcycloneddsidl0
)

source tools/lib/apt_install.sh
verge_apt_install_missing setup "${PACKAGES[@]}"

# Real photographs for textures (OpenCV's example data; never committed).
tools/fetch_textures.sh "$BUILD_DIR/data/textures"

# Debian's stock kernel for the real-kernel CAN tests (tests/kernel): apt-get
# download into a cache folder, dpkg -x into the build folder. Without it the
# qemu tests are skipped (and fail under CI=true).
tools/kernel/fetch_kernel.sh "$BUILD_DIR/kernel" || echo "[setup] Debian's kernel package could not be fetched; the qemu CAN tests will be skipped"

echo "[setup] configuring and building Release in $BUILD_DIR/"
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release ${VERGE_CMAKE_ARGS:-} >/dev/null
cmake --build "$BUILD_DIR" -j "$JOBS"
