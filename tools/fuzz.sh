#!/usr/bin/env bash
# libFuzzer targets of tests/fuzz: builds them with clang into
# build-fuzz/ (-DVERGE_FUZZ=ON: coverage, AddressSanitizer, UBSan) and runs
# each for a bounded time on a copy of its seed corpus tests/fuzz/corpus/<target>.
# Fails (status 1) when any target finds a crash, leak, sanitizer report or
# timeout; the reproducer is left in build-fuzz/fuzz-out/<target>/.
#
#   tools/fuzz.sh                       every target, 30 s each
#   FUZZ_SECONDS=300 tools/fuzz.sh      longer
#   tools/fuzz.sh fuzz_canopen          some targets
#   tools/fuzz.sh fuzz_canopen -- crash-1234   reproduce one input
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build-fuzz}
JOBS=${JOBS:-2}
FUZZ_SECONDS=${FUZZ_SECONDS:-30}
ALL=(fuzz_dds_validate fuzz_can_frame fuzz_cannelloni fuzz_canopen fuzz_checksummed_file fuzz_yaml_config)
targets=()
reproduce=()
while [ $# -gt 0 ]; do
  if [ "$1" = "--" ]; then shift; reproduce=("$@"); break; fi
  targets+=("$1"); shift
done
[ ${#targets[@]} -gt 0 ] || targets=("${ALL[@]}")

start=$(date +%s)
# clang 14 + runtime (installed when missing) and the configured tree; with
# tools/sanitize.sh run first the targets are already built.
source tools/clang_tree.sh
cmake --build "$BUILD_DIR" -j "$JOBS" --target "${targets[@]}"
echo "[fuzz] build: $(( $(date +%s) - start )) s"

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export VERGE_LOG=off
if [ ${#reproduce[@]} -gt 0 ]; then
  exec "$BUILD_DIR/bin/${targets[0]}" "${reproduce[@]}"
fi
failed=()
for t in "${targets[@]}"; do
  out="$BUILD_DIR/fuzz-out/$t"
  work="$BUILD_DIR/fuzz-corpus/$t"
  mkdir -p "$out" "$work"
  [ -d "tests/fuzz/corpus/$t" ] && cp -n tests/fuzz/corpus/"$t"/* "$work"/ 2>/dev/null || true
  echo "[fuzz] $t: ${FUZZ_SECONDS} s"
  if "$BUILD_DIR/bin/$t" -max_total_time="$FUZZ_SECONDS" -timeout=10 -rss_limit_mb=2048 \
       -max_len=4096 -print_final_stats=1 -artifact_prefix="$out/" "$work" >"$out/log.txt" 2>&1; then
    grep -E "stat::number_of_executed_units|cov: " "$out/log.txt" | tail -2 | sed "s/^/[fuzz] $t: /"
  else
    echo "[fuzz] $t: FAILED, see $out/log.txt"; tail -40 "$out/log.txt"; failed+=("$t")
  fi
done
echo "[fuzz] total: $(( $(date +%s) - start )) s"
[ ${#failed[@]} -eq 0 ] || { echo "[fuzz] failing targets: ${failed[*]}"; exit 1; }
