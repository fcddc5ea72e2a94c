# Sourced by tools/sanitize.sh and tools/fuzz.sh: the one clang sanitizer tree.
# Installs Debian bookworm's clang-14 and libclang-rt-14-dev when
# missing, then configures $BUILD_DIR (default build-fuzz/) with clang 14 and
# -DVERGE_FUZZ=ON: every library and test compiled with
# -fsanitize=fuzzer-no-link,address,undefined, linked with ASan + UBSan; the
# fuzz targets add libFuzzer's main. The same tree runs the whole ctest suite
# under ASan + UBSan (tools/sanitize.sh) and the fuzz targets (tools/fuzz.sh).
verge_clang_packages=(clang-14 libclang-rt-14-dev)
verge_clang_missing=()
for p in "${verge_clang_packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || verge_clang_missing+=("$p")
done
if [ ${#verge_clang_missing[@]} -gt 0 ]; then
  echo "[clang] installing: ${verge_clang_missing[*]}"
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${verge_clang_missing[@]}" >/dev/null
fi
CC_=${CC:-$(command -v clang-14 || command -v clang || true)}
CXX_=${CXX:-$(command -v clang++-14 || command -v clang++ || true)}
[ -n "$CXX_" ] && [ -x "$CXX_" ] || { echo "[clang] clang++ not found (Debian: clang-14 libclang-rt-14-dev)" >&2; exit 2; }
BUILD_DIR=${BUILD_DIR:-build-fuzz}
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER="$CC_" -DCMAKE_CXX_COMPILER="$CXX_" -DVERGE_FUZZ=ON \
  -DVERGE_BUILD_BENCH=OFF ${VERGE_CMAKE_ARGS:-} >/dev/null
