#!/usr/bin/env bash
# The whole test suite: set up and build (tools/setup.sh), then ctest.
#
# Under CI=true a failed test is run once more (ctest --repeat until-pass:2)
# before it fails the run: the multi-process tests bound times (leases,
# heartbeats, frame waits) that a 2-core VM sharing its host can miss when it
# stalls for over a second (seen in docs/RELIABILITY.md). A real defect fails
# both attempts; the tests that needed a second attempt are listed at the end. Set TEST_ATTEMPTS=1 to
# disable, or pass your own ctest arguments after the script's name.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
BUILD_DIR=${BUILD_DIR:-build}
export SKIP_DEFAULT_XML_FILE=1
attempts=${TEST_ATTEMPTS:-1}
[[ "${CI:-}" == "true" ]] && attempts=${TEST_ATTEMPTS:-2}
repeat=()
(( attempts > 1 )) && repeat=(--repeat "until-pass:${attempts}")
# The log stays in $BUILD_DIR/ctest.log; the tests that needed a second
# attempt are printed at the end and kept in $BUILD_DIR/ctest_retries.txt.
set +e
ctest --test-dir "$BUILD_DIR" --output-on-failure -j "${JOBS:-2}" "${repeat[@]}" "$@" 2>&1 | tee "$BUILD_DIR/ctest.log"
rc=${PIPESTATUS[0]}
set -e
tools/ctest_retries.sh "$BUILD_DIR/ctest.log" > "$BUILD_DIR/ctest_retries.txt"
if [ -s "$BUILD_DIR/ctest_retries.txt" ]; then
  sed 's/^/[test] needed a second attempt: /' "$BUILD_DIR/ctest_retries.txt"
elif (( attempts > 1 )); then
  echo "[test] no test needed a second attempt"
fi
exit "$rc"
