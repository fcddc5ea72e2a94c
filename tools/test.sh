#!/usr/bin/env bash
# The whole test suite: set up and build (tools/setup.sh), then ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
BUILD_DIR=${BUILD_DIR:-build}
export SKIP_DEFAULT_XML_FILE=1
ctest --test-dir "$BUILD_DIR" --output-on-failure -j "${JOBS:-2}" "$@"
