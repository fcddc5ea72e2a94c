#!/usr/bin/env bash
# Runs the CAN stack on Debian's stock kernel under qemu (TCG, one vCPU):
# builds a small initramfs (busybox-static as /init's shell, the CAN modules
# as plain .ko loaded with insmod in dependency order, deploy/axes/*.yaml and
# the statically linked verge_kernel_test), boots it and maps the result back.
#
#   tools/kernel/run_qemu.sh --mode vcan|kvaser --binary build/bin/verge_kernel_test \
#       --build-dir build --axes deploy/axes
#
# Exit status: 0 pass, 1 fail, 77 skipped (no qemu / kernel package; under
# CI=true a skip is a failure). Pass needs qemu's isa-debug-exit status
# (code << 1) | 1 with code 0 AND a "VERGE-RESULT: PASS" line; a timeout, a
# kernel panic or a missing result line fails.
set -uo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
MODE="" BINARY="" BUILD="" AXES="$HERE/../../deploy/axes"
TIMEOUT_S=${VERGE_QEMU_TIMEOUT:-150}
while [ $# -gt 0 ]; do
  case "$1" in
    --mode) MODE=$2; shift 2 ;;
    --binary) BINARY=$2; shift 2 ;;
    --build-dir) BUILD=$2; shift 2 ;;
    --axes) AXES=$2; shift 2 ;;
    *) echo "run_qemu.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
case "$MODE" in vcan|kvaser) ;; *) echo "run_qemu.sh: --mode must be vcan or kvaser" >&2; exit 2 ;; esac
[ -x "$BINARY" ] || { echo "run_qemu.sh: --binary '$BINARY' is not an executable" >&2; exit 2; }
[ -n "$BUILD" ] || { echo "run_qemu.sh: --build-dir is required" >&2; exit 2; }

skip() {
  if [ "${CI:-}" = "true" ]; then
    echo "FAIL: $* (CI=true: a skipped real-kernel test is a failure)"
    exit 1
  fi
  echo "SKIP: $*"
  exit 77
}

QEMU=${VERGE_QEMU:-$(command -v qemu-system-x86_64 || true)}  # VERGE_QEMU: another qemu binary
[ -n "$QEMU" ] && [ -x "$QEMU" ] || skip "qemu-system-x86_64 is not installed (tools/setup.sh installs qemu-system-x86)"
BUSYBOX=""
for b in /bin/busybox /usr/bin/busybox; do
  if [ -x "$b" ] && ! ldd "$b" >/dev/null 2>&1; then BUSYBOX=$b; break; fi  # static: ldd fails
done
[ -n "$BUSYBOX" ] || skip "no statically linked busybox (package busybox-static)"
command -v cpio >/dev/null || skip "cpio is not installed"
if ldd "$BINARY" >/dev/null 2>&1; then echo "FAIL: $BINARY is not statically linked"; exit 1; fi

KDIR="$BUILD/kernel"
if ! ls "$KDIR"/root/boot/vmlinuz-* >/dev/null 2>&1; then
  "$HERE/fetch_kernel.sh" "$KDIR" || skip "Debian's kernel package (linux-image-amd64) cannot be had; run tools/setup.sh"
fi
VMLINUZ=$(ls "$KDIR"/root/boot/vmlinuz-* | head -1)
MODDIR=$(ls -d "$KDIR"/root/lib/modules/*/kernel | head -1)

WORK=$(mktemp -d "$BUILD/kernel/run-$MODE.XXXXXX")
trap 'rm -rf "$WORK"' EXIT
STAGE="$WORK/initramfs"
mkdir -p "$STAGE"/{bin,proc,sys,dev,tmp,axes,lib/modules}
cp "$BUSYBOX" "$STAGE/bin/busybox"
cp "$BINARY" "$STAGE/verge_kernel_test"
cp "$AXES"/*.yaml "$STAGE/axes/"
MODULES="can can-raw can-dev vcan sja1000 kvaser_pci"  # dependency order (modinfo -F depends)
for m in $MODULES; do
  f=$(find "$MODDIR" -name "$m.ko" -o -name "$m.ko.xz" -o -name "$m.ko.zst" | head -1)
  [ -n "$f" ] || { echo "FAIL: module $m not found under $MODDIR"; exit 1; }
  case "$f" in
    *.xz) xz -dc "$f" > "$STAGE/lib/modules/$m.ko" ;;
    *.zst) zstd -qdc "$f" > "$STAGE/lib/modules/$m.ko" ;;
    *) cp "$f" "$STAGE/lib/modules/$m.ko" ;;
  esac
done
cat > "$STAGE/init" <<INIT
#!/bin/busybox sh
/bin/busybox --install -s /bin
export PATH=/bin
mount -t proc proc /proc
mount -t sysfs sysfs /sys
mount -t devtmpfs devtmpfs /dev 2>/dev/null
for m in $MODULES; do
  insmod /lib/modules/\$m.ko || { echo "VERGE-RESULT: FAIL insmod \$m"; poweroff -f; }
done
ip link set lo up
/verge_kernel_test --axes /axes --exit-qemu
echo "VERGE-RESULT: FAIL verge_kernel_test returned without ending the VM"
poweroff -f
INIT
chmod +x "$STAGE/init"
(cd "$STAGE" && find . | cpio -o -H newc --quiet) | gzip -1 > "$WORK/initramfs.cpio.gz"

DEVICES=()
if [ "$MODE" = kvaser ]; then
  DEVICES=(-object can-bus,id=cb0 -device kvaser_pci,canbus=cb0 -device kvaser_pci,canbus=cb0)
fi
LOG="$BUILD/kernel/qemu-$MODE.log"
echo "[qemu] $(basename "$VMLINUZ"), mode $MODE, log $LOG"
start=$(date +%s)
timeout --kill-after=5 "$TIMEOUT_S" "$QEMU" -accel tcg -smp 1 -m 256 -nodefaults -display none \
  -serial stdio -monitor none -no-reboot \
  -kernel "$VMLINUZ" -initrd "$WORK/initramfs.cpio.gz" \
  -append "console=ttyS0 panic=-1 loglevel=3 verge.mode=$MODE" \
  -device isa-debug-exit,iobase=0xf4,iosize=0x04 "${DEVICES[@]}" < /dev/null > "$LOG" 2>&1
rc=$?
elapsed=$(( $(date +%s) - start ))
tr -d '\r' < "$LOG" | grep -E '^VERGE-(STEP|RESULT)' || true

fail() { echo "FAIL ($MODE, ${elapsed} s): $*"; tail -n 30 "$LOG" | tr -d '\r'; exit 1; }
[ $rc -eq 124 ] || [ $rc -eq 137 ] && fail "qemu did not finish within $TIMEOUT_S s"
grep -q "Kernel panic" "$LOG" && fail "kernel panic"
[ $((rc & 1)) -eq 1 ] || fail "qemu exited with status $rc without isa-debug-exit"
code=$((rc >> 1))
grep -q "^VERGE-RESULT: PASS" <(tr -d '\r' < "$LOG") || fail "no 'VERGE-RESULT: PASS' line (test exit code $code)"
grep -q "^VERGE-RESULT: FAIL" <(tr -d '\r' < "$LOG") && fail "a step failed"
[ $code -eq 0 ] || fail "test exit code $code"
echo "PASS ($MODE, ${elapsed} s)"
