# Sourced by tools/sanitize.sh and tools/fuzz.sh: the one clang sanitizer tree.
# Installs Debian bookworm's clang-14 and libclang-rt-14-dev when
# missing, then configures $BUILD_DIR (default build-fuzz/) with clang 14 and
# -DVERGE_FUZZ=ON: every library and test compiled with
# -fsanitize=fuzzer-no-link,address,undefined, linked with ASan + UBSan; the
# fuzz targets add libFuzzer's main. The same tree runs the whole ctest suite
# under ASan + UBSan (tools/sanitize.sh) and the fuzz targets (tools/fuzz.sh).
source tools/lib/apt_install.sh
verge_apt_install_missing clang clang-14 libclang-rt-14-dev
CC_=${CC:-$(command -v clang-14 || command -v clang || true)}
CXX_=${CXX:-$(command -v clang++-14 || command -v clang++ || true)}
[ -n "$CXX_" ] && [ -x "$CXX_" ] || { echo "[clang] clang++ not found (Debian: clang-14 libclang-rt-14-dev)" >&2; exit 2; }
BUILD_DIR=${BUILD_DIR:-build-fuzz}
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER="$CC_" -DCMAKE_CXX_COMPILER="$CXX_" -DVERGE_FUZZ=ON \
  -DVERGE_BUILD_BENCH=OFF ${VERGE_CMAKE_ARGS:-} >/dev/null
