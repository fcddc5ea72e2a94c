#!/usr/bin/env bash
# The main job on the embedded default. Sets up and builds (tools/setup.sh),
# then runs it. Until the deployment lands it is `verge match` on a real
# stereo pair (OpenCV's aloe pair), which prints the match and draws it.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
BUILD_DIR=${BUILD_DIR:-build}
mkdir -p out
pair=$BUILD_DIR/data/textures
"$BUILD_DIR/bin/verge" match "$pair/aloeL.jpg" "$pair/aloeR.jpg" --json --draw out/match.png
echo "[demo] picture: out/match.png"
