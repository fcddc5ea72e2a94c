#!/usr/bin/env bash
# The whole test suite: set up and build (tools/setup.sh), then ctest.
#
# Under CI=true a failed test is run once more (ctest --repeat until-pass:2)
# before it fails the run: the multi-process tests bound times (leases,
# heartbeats, frame waits) that a 2-core VM sharing its host can miss when it
# stalls for over a second (seen in docs/RELIABILITY.md). A real defect fails
# both attempts; ctest's log shows every retried test. Set TEST_ATTEMPTS=1 to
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
ctest --test-dir "$BUILD_DIR" --output-on-failure -j "${JOBS:-2}" "${repeat[@]}" "$@"
