#!/usr/bin/env bash
# Copies a few of OpenCV's example photographs (Debian package opencv-doc) into
# the given folder, as grey PNGs are made from them at run time, and the
# ground-truth disparity of the Middlebury Aloe pair (aloeGT.png, the only
# stereo pair with ground truth in opencv-doc's data; left.jpg/right.jpg and
# the calibration pairs have none). Tests of the procedural classes never
# depend on them; the real_depth tests skip without them.
set -euo pipefail
dest=${1:?usage: fetch_textures.sh DEST}
src=/usr/share/doc/opencv-doc/examples/data
mkdir -p "$dest"
[ -d "$src" ] || { echo "[setup] note: $src not found (package opencv-doc); photographs unavailable" >&2; exit 0; }
for f in aloeL.jpg aloeR.jpg aloeGT.png baboon.jpg building.jpg fruits.jpg lena.jpg graf1.png home.jpg \
         messi5.jpg board.jpg pic1.png starry_night.jpg; do
  for cand in "$src/$f" "$src/$f.gz"; do
    [ -e "$cand" ] || continue
    if [[ $cand == *.gz ]]; then gunzip -c "$cand" > "$dest/$f"; else cp -f "$cand" "$dest/$f"; fi
  done
done
