#!/usr/bin/env bash
# Sanitizer builds of the project (results in docs/RELIABILITY.md).
#
#   tools/sanitize.sh            AddressSanitizer + UBSan: the clang-14 tree of
#                                tools/clang_tree.sh (build-fuzz/, shared with
#                                tools/fuzz.sh), the whole ctest suite (labels in
#                                SAN_EXCLUDE_LABELS left out; none by default)
#   tools/sanitize.sh thread     ThreadSanitizer (GCC): build-tsan/, the project's own
#                                multi-threaded tests (EventLoop, evaluator threads,
#                                DDS listener -> loop hand-off), suppressions tools/tsan.supp
#   JOBS=2 CTEST_ARGS="-R Foo" tools/sanitize.sh   pass-through
#   TSAN_TARGETS="test_common" tools/sanitize.sh thread   build only these targets
#
# Exit status: ctest's (non-zero when any test fails or a sanitizer reports).
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-address}
JOBS=${JOBS:-2}
root=$PWD
start=$(date +%s)
if [ "$mode" = thread ]; then
  BUILD_DIR=${BUILD_DIR:-build-tsan}
  SAN=thread
  # The multi-threaded parts of the project; Fast DDS itself is not instrumented.
  TSAN_REGEX=${TSAN_REGEX:-EventLoop|Evaluat|Parallel|Thread|Listener|Endpoint|GrantTracker|Dds|Scheduler|Components\.}
  # Left out: wall-clock bounds that TSan's slowdown breaks, not races
  # (docs/RELIABILITY.md, "ThreadSanitizer").
  TSAN_EXCLUDE=${TSAN_EXCLUDE-StereoFrameRoundTripAt30Hz|Components.GrantOfKCycles|Components.ThousandGrants}
  TSAN_TARGETS=${TSAN_TARGETS:-test_common test_rig test_dds test_clock_skew test_scheduler test_scheduler_process test_components sim_head vergence_component scheduler anytime_task}
  cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DVERGE_SANITIZE="$SAN" -DVERGE_BUILD_BENCH=OFF ${VERGE_CMAKE_ARGS:-} >/dev/null
  # shellcheck disable=SC2086
  cmake --build "$BUILD_DIR" -j "$JOBS" --target $TSAN_TARGETS
else
  SAN=address,undefined
  source tools/clang_tree.sh   # sets BUILD_DIR (build-fuzz), installs clang-14 when missing
  cmake --build "$BUILD_DIR" -j "$JOBS"
fi
tools/fetch_textures.sh "$BUILD_DIR/data/textures"
built=$(date +%s)
echo "[sanitize] $SAN build: $((built - start)) s"

export SKIP_DEFAULT_XML_FILE=1
# halt_on_error: any report fails the test that produced it (child processes
# of the multi-process tests inherit these options: a report in sim_head or the
# component makes it exit non-zero, and the test fails).
# new_delete_type_mismatch=0: Debian's libfastrtps 2.9 (GCC, sized delete)
# frees its StatisticsReaderImpl (64 bytes) through RTPSReader's sized delete
# (56 bytes) whenever a DataReader is deleted; clang 14 does not emit sized
# deletes, so the check can only fire inside Fast DDS (docs/RELIABILITY.md).
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:halt_on_error=1:detect_stack_use_after_return=0:new_delete_type_mismatch=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# Leaks inside third-party libraries only (tools/lsan.supp); OpenCV's gPhoto2
# backend, which probes USB cameras and leaks in libgphoto2, is switched off.
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$root/tools/lsan.supp}
export OPENCV_VIDEOIO_PRIORITY_GPHOTO2=0
# TSan: every process writes its reports to $BUILD_DIR/tsan-reports/ (the
# children of the multi-process tests too, whose stderr goes to log files no
# test reads; most tests do not check a child's exit status, 66 after a
# report): any report there fails the run (below). No halt_on_error: a run
# shows every race, a process that reported still exits 66.
tsan_reports=$root/$BUILD_DIR/tsan-reports
export TSAN_OPTIONS=${TSAN_OPTIONS:-suppressions=$root/tools/tsan.supp:second_deadlock_stack=1:log_path=$tsan_reports/tsan}
# Labels to leave out of the ASan run: none by default, every test runs (the
# demo's whole-run budget is scaled in sanitizer trees: VERGE_TEST_TIME_FACTOR,
# tests/CMakeLists.txt). E.g. SAN_EXCLUDE_LABELS="demo|components".
SAN_EXCLUDE_LABELS=${SAN_EXCLUDE_LABELS-}
exclude=()
[ -z "$SAN_EXCLUDE_LABELS" ] || exclude=(-LE "$SAN_EXCLUDE_LABELS")
# Under CI=true a failed test gets one more attempt, as in tools/test.sh (host
# stalls on a shared 2-core VM; a sanitizer report reproduces and fails both).
repeat=()
[[ "${CI:-}" == "true" ]] && repeat=(--repeat "until-pass:${TEST_ATTEMPTS:-2}")
rc=0
set +e  # the suite's status is kept in rc
if [ "$mode" = thread ]; then
  rm -rf "$tsan_reports" && mkdir -p "$tsan_reports"
  # pthread_mutex_clocklock, which this libtsan does not intercept, done
  # through pthread_mutex_timedlock (tools/tsan_clocklock.c): preloaded into
  # every test process and the processes they start.
  cc -O2 -shared -fPIC tools/tsan_clocklock.c -o "$BUILD_DIR/libtsan_clocklock.so"
  # shellcheck disable=SC2086
  LD_PRELOAD=$root/$BUILD_DIR/libtsan_clocklock.so \
    ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$JOBS" -R "$TSAN_REGEX" ${TSAN_EXCLUDE:+-E "$TSAN_EXCLUDE"} "${repeat[@]}" ${CTEST_ARGS:-} 2>&1 |
    tee "$BUILD_DIR/ctest.log"
  rc=${PIPESTATUS[0]}
  reported=$(grep -lE "(WARNING|ERROR|FATAL): ThreadSanitizer" "$tsan_reports"/* 2>/dev/null || true)
  if [ -n "$reported" ]; then
    # shellcheck disable=SC2086
    cat $reported
    echo "[sanitize] ThreadSanitizer reports in: $reported"
    rc=1
  fi
else
  # shellcheck disable=SC2086
  ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$JOBS" "${exclude[@]}" "${repeat[@]}" ${CTEST_ARGS:-} 2>&1 |
    tee "$BUILD_DIR/ctest.log"
  rc=${PIPESTATUS[0]}
fi
set -e
tools/ctest_retries.sh "$BUILD_DIR/ctest.log" > "$BUILD_DIR/ctest_retries.txt"
[ -s "$BUILD_DIR/ctest_retries.txt" ] && sed 's/^/[sanitize] needed a second attempt: /' "$BUILD_DIR/ctest_retries.txt"
echo "[sanitize] $SAN tests: $(( $(date +%s) - built )) s, status $rc"
exit $rc
