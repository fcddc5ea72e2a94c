#!/usr/bin/env bash
# The installed tree works without the source tree, and the .deb depends on
# Debian packages only (docs/DEPLOY.md, "Install"). Args: SOURCE_DIR BINARY_DIR
# [BUDGET_S: the demo launch's bound, default 100].
#   1. cmake --install into a staging prefix; the layout and the systemd
#      units' paths (made for that prefix);
#   2. the staged prefix is moved elsewhere (relocation), then, in a private
#      mount namespace with a tmpfs over the source tree (and so over the
#      build tree in it): a short `verge train`, the demo launch
#      (share/verge/launch/demo.yaml through the installed verge_launch, few
#      frames, a private DDS domain and CAN-over-UDP ports) exits 0 and the
#      scheduler served the vergence task (frames.csv); a missing data folder
#      is an error naming the path and VERGE_DATA_DIR;
#   3. cpack -G DEB: Depends lists only packages dpkg knows, the units in the
#      package name /usr/bin.
# Without the right to make a mount namespace the test is skipped (status 77),
# saying why; under CI=true, as full root, it fails instead.
set -euo pipefail

if [ "${1:-}" = --inside ]; then
  # Runs with the source tree hidden. Args: --inside SOURCE_DIR BINARY_DIR PREFIX WORK BUDGET_S
  # (WORK holds this script and tests/support/free_ports.py, copied before the source was hidden)
  src=$2 bin=$3 prefix=$4 work=$5 budget=$6
  fail() { echo "FAIL (installed tree, source hidden): $*"; tail -40 "$work/out/launch.log" 2>/dev/null || true; exit 1; }
  [ ! -e "$src/deploy" ] && [ ! -e "$bin/bin" ] || fail "$src or $bin is still visible"
  unset VERGE_DATA_DIR VERGE_QOS_DIR VERGE_QOS_PROFILE VERGE_SOURCE_DIR VERGE_TEXTURE_DIR
  export SKIP_DEFAULT_XML_FILE=1
  # A missing data folder: exit 2, the path tried and how to set VERGE_DATA_DIR.
  set +e
  VERGE_DATA_DIR=$work/no-such-data "$prefix/bin/sim_head" >"$work/missing.txt" 2>&1
  status=$?
  set -e
  [ "$status" -eq 2 ] || fail "sim_head without its data: status $status, not 2: $(cat "$work/missing.txt")"
  grep -q "$work/no-such-data/config/sim_head.yaml" "$work/missing.txt" || fail "no path in: $(cat "$work/missing.txt")"
  grep -q "set VERGE_DATA_DIR" "$work/missing.txt" || fail "no VERGE_DATA_DIR hint in: $(cat "$work/missing.txt")"
  echo "missing data: $(cat "$work/missing.txt")"

  # The learned files: a tiny Q-table (the installed scenarios/default.yaml)
  # and the shipped profiles (share/verge/profiles, K = 5 as the Q-table).
  "$prefix/bin/verge" train --out "$work/train" --trials 150 --actions gain >"$work/train.log" 2>&1 \
    || fail "verge train: $(tail -5 "$work/train.log")"
  [ -s "$work/train/qtable.yaml" ] || fail "no Q-table"

  mkdir -p "$work/out/record"
  export VERGE_DDS_DOMAIN=${VERGE_TEST_DOMAIN:?the outer run exports it} VERGE_DEMO_OUT=$work/out VERGE_TIME_SCALE=10 VERGE_FRAMES=6
  export VERGE_DEMO_QTABLE=$work/train/qtable.yaml VERGE_DEMO_PROFILES=$prefix/share/verge/profiles/vergence_default.yaml
  read -r head_port comp_port monitor_port < <(python3 "$work/free_ports.py" 3)  # from the kernel
  export VERGE_CAN_PORT_HEAD=$head_port VERGE_CAN_PORT_COMPONENT=$comp_port VERGE_CAN_PORT_MONITOR=$monitor_port
  launch=$prefix/share/verge/launch/demo.yaml
  "$prefix/bin/verge_launch" "$launch" --check >"$work/check.txt" || fail "verge_launch --check: $(cat "$work/check.txt")"
  grep -q "sim_head: $prefix/bin/sim_head --config $prefix/share/verge/config/sim_head.yaml" "$work/check.txt" \
    || fail "the launch does not resolve to the installed tree: $(cat "$work/check.txt")"
  set +e
  timeout "$budget" "$prefix/bin/verge_launch" "$launch" --duration $((budget - 20)) >"$work/out/launch.log" 2>&1
  status=$?
  set -e
  [ "$status" -eq 0 ] || fail "verge_launch exited with $status"
  rows=$(($(wc -l <"$work/out/frames.csv") - 1))
  [ "$rows" -ge 6 ] || fail "frames.csv has $rows frames, not 6"
  awk -F, 'NR > 1 { n = split($14, a, ";"); for (i = 1; i <= n; ++i) { split(a[i], f, ":");
       if (f[1] == "vergence" && f[2] > 0 && f[3] != "-") ok = 1 } } END { exit ok ? 0 : 1 }' "$work/out/frames.csv" \
    || fail "the scheduler never served the vergence task with a realised outcome (frames.csv)"
  echo "installed demo: $rows frames, vergence served"
  exit 0
fi
# The domain of the run inside, locked by this (outer) shell until it exits.
. "$(dirname "$0")/../support/test_domain.sh"
export VERGE_TEST_DOMAIN

src=$1 bin=$2 budget=${3:-100}
work=$(mktemp -d /tmp/verge_install_test.XXXXXX)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
# CAP_SYS_ADMIN (bit 21) in this process's effective set: a full root has
# it; a container's root (Docker's default capabilities) has not.
has_sys_admin() {
  local eff
  eff=$(awk '/^CapEff:/ {print $2}' /proc/self/status)
  [ -n "$eff" ] && (( (16#$eff >> 21) & 1 ))
}
skip() {
  # Under CI=true (full root) a skip is a failure; a root without
  # CAP_SYS_ADMIN cannot make a mount namespace at all and says so.
  if [ "${CI:-}" = true ] && has_sys_admin; then fail "$* (CI=true: not skipped)"; fi
  echo "SKIP: $*"; exit 77
}
case "$work" in "$src"/*) fail "the work folder $work is inside the source tree";; esac
cd "$work"  # nothing of this test keeps the source tree as its folder

# -- 1. install into a staging prefix --------------------------------------------------
stage=$work/stage
cmake --install "$bin" --prefix "$stage" >"$work/install.log" 2>&1 || fail "cmake --install: $(tail -5 "$work/install.log")"
for exe in verge verge_launch sim_head vergence_component scheduler anytime_task; do
  [ -x "$stage/bin/$exe" ] || fail "bin/$exe not installed"
done
for f in qos/loopback.xml qos/topics.xml config/vergence_component.yaml config/sim_head.yaml axes/vergence.yaml \
         scenarios/default.yaml scenes/natural.yaml profiles/vergence_default.yaml launch/demo.yaml \
         experiments/vergence.yaml systemd/check_time_sync.sh systemd/verge.env plots/run_report.py; do
  [ -f "$stage/share/verge/$f" ] || fail "share/verge/$f not installed"
done
for f in security/make_certs.sh launch/make_qos_dir.sh systemd/check_time_sync.sh; do
  [ -x "$stage/share/verge/$f" ] || fail "share/verge/$f is not executable"
done
[ -f "$stage/share/doc/verge/DEPLOY.md" ] || fail "docs not installed"
ls "$stage/bin" | grep -Eq 'test|bench|deploy_peer' && fail "test executables installed: $(ls "$stage/bin")"
units=$stage/lib/systemd/system
for u in verge.target verge-discovery.service verge-scheduler.service verge-vergence.service verge-sim-head.service \
         verge-task@.service; do
  [ -f "$units/$u" ] || fail "lib/systemd/system/$u not installed"
done
grep -q "^ExecStart=$stage/bin/scheduler " "$units/verge-scheduler.service" || fail "scheduler unit: $(grep Exec "$units/verge-scheduler.service")"
grep -q "^ExecStartPre=$stage/share/verge/systemd/check_time_sync.sh$" "$units/verge-vergence.service" \
  || fail "vergence unit: $(grep Exec "$units/verge-vergence.service")"
grep -l "@[A-Z_]*@" "$units"/* "$stage/share/verge/systemd/verge.env" && fail "unexpanded @VAR@ in the units"
echo "installed into $stage: $(find "$stage" -type f | wc -l) files"

# -- 2. relocated, with the source tree hidden ------------------------------------------
prefix=$work/moved/opt/verge
mkdir -p "$(dirname "$prefix")"
mv "$stage" "$prefix"
cp "$0" "$work/inside.sh"
cp "$src/tests/support/free_ports.py" "$work/free_ports.py"
# A sanitizer run (tools/sanitize.sh) names its leak suppressions by a path in
# the source tree, which is hidden below: the run inside takes a copy.
if [[ "${LSAN_OPTIONS:-}" =~ suppressions=([^:]+) ]] && [ -f "${BASH_REMATCH[1]}" ]; then
  cp "${BASH_REMATCH[1]}" "$work/lsan.supp"
  export LSAN_OPTIONS=${LSAN_OPTIONS/suppressions=${BASH_REMATCH[1]}/suppressions=$work/lsan.supp}
fi
if ! has_sys_admin; then skip "this root lacks CAP_SYS_ADMIN (a container's default capabilities): no mount namespace to hide $src"; fi
if ! unshare -m true 2>/dev/null; then skip "unshare -m is refused here (no mount namespace): cannot hide $src"; fi
if ! unshare -m sh -c "mount -t tmpfs tmpfs '$src'" 2>/dev/null; then skip "mount in a private namespace is refused: cannot hide $src"; fi
# Private propagation (unshare's default): the tmpfs is never seen outside.
# The build tree too, when it is not inside the source tree.
hide=$src
case "$(cd "$bin" && pwd -P)/" in "$(cd "$src" && pwd -P)"/*) ;; *) hide=$bin ;; esac
unshare -m --propagation private bash -c \
  'mount -t tmpfs -o size=1m tmpfs "$1" && { [ "$2" = "$1" ] || mount -t tmpfs -o size=1m tmpfs "$2"; } && shift 2 && exec bash "$@"' \
  _ "$src" "$hide" "$work/inside.sh" --inside "$src" "$bin" "$prefix" "$work" "$budget" \
  || fail "the installed tree without the source tree"

# -- 3. the Debian package ----------------------------------------------------------------
command -v dpkg-shlibdeps >/dev/null || skip "dpkg-shlibdeps missing (package dpkg-dev)"
command -v file >/dev/null || skip "file missing (package file)"
(cd "$work" && cpack -G DEB --config "$bin/CPackConfig.cmake" -B "$work/pkg" >"$work/cpack.log" 2>&1) \
  || fail "cpack: $(tail -20 "$work/cpack.log")"
deb=$(ls "$work"/pkg/verge_*.deb 2>/dev/null | head -1)
[ -n "$deb" ] || fail "no .deb in $work/pkg: $(ls "$work/pkg")"
dpkg-deb -I "$deb" >"$work/info.txt"
grep -E "^ (Package|Version|Depends|Recommends|Suggests|Maintainer|Installed-Size):" "$work/info.txt"
grep -q "^ Package: verge$" "$work/info.txt" || fail "package name"
depends=$(sed -n 's/^ Depends: //p' "$work/info.txt")
[ -n "$depends" ] || fail "no Depends (dpkg-shlibdeps did not run)"
names=$(echo "$depends" | tr ',|' '\n\n' | sed -E 's/\(.*\)//; s/[[:space:]]//g' | grep -v '^$' | sort -u)
# A dependency dpkg-shlibdeps found is a package that owns one of the linked
# libraries, or a name such a package provides (libspdlog1.10 provides libspdlog1.10-fmt9).
provided=$(dpkg-query -W -f='${db:Status-Abbrev} ${Provides}\n' | awk '$1 == "ii" { $1 = ""; print }' \
           | tr ',' '\n' | sed -E 's/\(.*\)//; s/[[:space:]]//g' | sort -u)
for n in $names; do
  if dpkg-query -W -f='${Status}' "$n" 2>/dev/null | grep -q "install ok installed"; then continue; fi
  echo "$provided" | grep -qx -- "$n" || fail "Depends names '$n', which no installed Debian package is or provides"
done
echo "$names" | grep -q '^libfastrtps' || fail "Depends lacks Fast DDS: $depends"
echo "$names" | grep -q '^libc6$' || fail "Depends lacks libc6: $depends"
for r in openssl fastdds-tools; do
  grep -E "^ Recommends:.*\b$r\b" "$work/info.txt" >/dev/null || fail "Recommends lacks $r"
done
dpkg-deb --fsys-tarfile "$deb" | tar -xO ./usr/lib/systemd/system/verge-scheduler.service >"$work/unit.txt"
grep -q "^ExecStart=/usr/bin/scheduler " "$work/unit.txt" || fail "packaged unit: $(grep Exec "$work/unit.txt")"
dpkg-deb -c "$deb" >"$work/contents.txt"
for f in ./usr/bin/verge_launch ./usr/share/verge/config/vergence_component.yaml ./usr/share/verge/qos/loopback.xml \
         ./usr/lib/systemd/system/verge.target; do
  grep -q " $f$" "$work/contents.txt" || fail "the package lacks $f"
done
grep "^ExecStart" "$work/unit.txt"
echo "package $(basename "$deb"): $(echo "$names" | wc -l) dependencies, all Debian packages"
echo "PASS"
