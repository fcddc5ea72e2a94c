#!/usr/bin/env bash
# Fetches Debian's stock kernel for the real-kernel CAN tests (tests/kernel):
# `apt-get download` of linux-image-amd64 and the linux-image-6.x-amd64
# package it depends on, into a cache folder (nothing is installed), then
# `dpkg -x` into <dest>/root (boot/vmlinuz-*, lib/modules/*). Packages come
# only from the machine's Debian repositories.
#
#   tools/kernel/fetch_kernel.sh build/kernel
#   VERGE_KERNEL_CACHE=/var/cache/verge-kernel tools/kernel/fetch_kernel.sh build/kernel
set -euo pipefail
DEST=${1:?usage: fetch_kernel.sh <dest folder>}
CACHE=${VERGE_KERNEL_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/verge/kernel}
mkdir -p "$CACHE" "$DEST"
DEST=$(cd "$DEST" && pwd)

if ls "$DEST"/root/boot/vmlinuz-* >/dev/null 2>&1; then exit 0; fi
command -v apt-get >/dev/null && command -v dpkg-deb >/dev/null || { echo "[kernel] apt-get/dpkg not available" >&2; exit 1; }

download() {  # as root apt-get download needs no sandbox user
  (cd "$CACHE" && apt-get download -q -o APT::Sandbox::User=root "$1" >/dev/null 2>&1) && return 0
  if [ "$(id -u)" -eq 0 ] && [ -z "${VERGE_KERNEL_UPDATED:-}" ]; then
    export VERGE_KERNEL_UPDATED=1
    apt-get update -qq >/dev/null 2>&1 || true
    (cd "$CACHE" && apt-get download -q -o APT::Sandbox::User=root "$1" >/dev/null 2>&1) && return 0
  fi
  return 1
}

meta=$(ls "$CACHE"/linux-image-amd64_*.deb 2>/dev/null | head -1 || true)
if [ -z "$meta" ]; then
  echo "[kernel] downloading linux-image-amd64 into $CACHE"
  download linux-image-amd64 || { echo "[kernel] apt-get download linux-image-amd64 failed" >&2; exit 1; }
  meta=$(ls "$CACHE"/linux-image-amd64_*.deb | head -1)
fi
dep=$(dpkg-deb -f "$meta" Depends | grep -o 'linux-image-[0-9][^ ,(]*' | head -1)
[ -n "$dep" ] || { echo "[kernel] $meta names no linux-image-6.x dependency" >&2; exit 1; }
image=$(ls "$CACHE"/"${dep}"_*.deb 2>/dev/null | head -1 || true)
if [ -z "$image" ]; then
  echo "[kernel] downloading $dep into $CACHE"
  download "$dep" || { echo "[kernel] apt-get download $dep failed" >&2; exit 1; }
  image=$(ls "$CACHE"/"${dep}"_*.deb | head -1)
fi
rm -rf "$DEST/root.tmp"
dpkg -x "$image" "$DEST/root.tmp"
rm -rf "$DEST/root"
mv "$DEST/root.tmp" "$DEST/root"
echo "[kernel] $(basename "$image") unpacked into $DEST/root"
