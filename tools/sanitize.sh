#!/usr/bin/env bash
# Sanitizer builds of the project (issue 9; results in docs/RELIABILITY.md).
#
#   tools/sanitize.sh            AddressSanitizer + UBSan: build-asan/, whole ctest suite
#   tools/sanitize.sh thread     ThreadSanitizer: build-tsan/, the project's own
#                                multi-threaded tests (EventLoop, evaluator threads,
#                                DDS listener -> loop hand-off), suppressions tools/tsan.supp
#   JOBS=2 CTEST_ARGS="-R Foo" tools/sanitize.sh   pass-through
#
# Exit status: ctest's (non-zero when any test fails or a sanitizer reports).
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-address}
JOBS=${JOBS:-2}
root=$PWD
if [ "$mode" = thread ]; then
  BUILD_DIR=${BUILD_DIR:-build-tsan}
  SAN=thread
  # The multi-threaded parts of the project; Fast DDS itself is not instrumented.
  TSAN_REGEX=${TSAN_REGEX:-EventLoop|Evaluat|Parallel|Thread|Listener|Endpoint|GrantTracker|Dds|Scheduler}
else
  BUILD_DIR=${BUILD_DIR:-build-asan}
  SAN=address,undefined
fi
start=$(date +%s)
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DVERGE_SANITIZE="$SAN" -DVERGE_BUILD_BENCH=OFF ${VERGE_CMAKE_ARGS:-} >/dev/null
cmake --build "$BUILD_DIR" -j "$JOBS"
tools/fetch_textures.sh "$BUILD_DIR/data/textures"
built=$(date +%s)
echo "[sanitize] $SAN build: $((built - start)) s"

export SKIP_DEFAULT_XML_FILE=1
# halt_on_error: any report fails the test that produced it.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:halt_on_error=1:detect_stack_use_after_return=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

export TSAN_OPTIONS=${TSAN_OPTIONS:-suppressions=$root/tools/tsan.supp:halt_on_error=1:second_deadlock_stack=1}
rc=0
if [ "$mode" = thread ]; then
  ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$JOBS" -R "$TSAN_REGEX" ${CTEST_ARGS:-} || rc=$?
else
  ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$JOBS" ${CTEST_ARGS:-} || rc=$?
fi
echo "[sanitize] $SAN tests: $(( $(date +%s) - built )) s, status $rc"
exit $rc
