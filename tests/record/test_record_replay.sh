#!/usr/bin/env bash
# See CMakeLists.txt. Args: SOURCE_DIR BINARY_DIR. Private domain and CAN ports.
set -euo pipefail
. "$(dirname "$0")/../support/test_domain.sh"  # VERGE_TEST_DOMAIN, locked until exit
src=$1 bin=$2/bin
work=$(mktemp -d /tmp/verge_record_test.XXXXXX)
export VERGE_DDS_DOMAIN=$VERGE_TEST_DOMAIN SKIP_DEFAULT_XML_FILE=1
read -r head_port comp_port < <(python3 "$src/tests/support/free_ports.py" 2)  # from the kernel
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; }
trap cleanup EXIT
fail() { echo "FAIL: $*"; exit 1; }

# 1. Record a short run of sim_head's frames.
"$bin/sim_head" --config "$src/deploy/config/sim_head.yaml" --bus "udp:127.0.0.1:$head_port:$comp_port" \
  --frame-rate 10 >"$work/sim_head.log" 2>&1 &
pids+=($!)
timeout 30 "$bin/verge" record --out "$work/rec" --frames --max-frames 20 --duration 4 || fail "verge record"
kill "${pids[0]}"; wait "${pids[0]}" 2>/dev/null || true
n=$(($(wc -l <"$work/rec/frames.csv") - 1))
[ "$n" -ge 10 ] || fail "only $n frames recorded"
[ "$(stat -c %s "$work/rec/frames.bin")" -eq $((n * (32 + 2 * 245760))) ] || fail "frames.bin size"
[ ! -e "$work/rec/frames.bin.tmp" ] || fail "temporary file left"

# 2. Replay them into a second recorder (a stand-in for the vergence component's camera).
timeout 30 "$bin/verge" record --out "$work/rep" --frames --duration 6 &
rec_pid=$!
pids+=($rec_pid)
timeout 30 "$bin/verge" replay --in "$work/rec" --wait-for-subscriber 5 || fail "verge replay"
wait "$rec_pid" || fail "second recorder"
m=$(($(wc -l <"$work/rep/frames.csv") - 1))
[ "$m" -ge $((n * 3 / 4)) ] || fail "replayed $n frames, received $m"  # the first may go before the match settles
echo "recorded $n frames, replayed and received $m"
# Same sequence numbers, same pixels, and the recorded spacing (10 Hz: ~0.1 s) kept.
cut -d, -f2 "$work/rec/frames.csv" | tail -n +2 >"$work/a"; cut -d, -f2 "$work/rep/frames.csv" | tail -n +2 >"$work/b"
grep -qxFf "$work/b" "$work/a" || fail "sequence numbers differ"
/usr/bin/python3 - "$work" <<'PY' || fail "pixels or timing differ"
import sys, csv
w = sys.argv[1]
rec = open(w + "/rec/frames.bin", "rb").read(); rep = open(w + "/rep/frames.bin", "rb").read()
R = 32 + 2 * 245760
a = {int.from_bytes(rec[i:i+8], "little"): rec[i+32:i+R] for i in range(0, len(rec), R)}
b = {int.from_bytes(rep[i:i+8], "little"): rep[i+32:i+R] for i in range(0, len(rep), R)}
assert b and all(a[k] == v for k, v in b.items()), "pixels"
t1 = [float(r["received_unix_s"]) for r in csv.DictReader(open(w + "/rec/frames.csv"))]
t2 = [float(r["received_unix_s"]) for r in csv.DictReader(open(w + "/rep/frames.csv"))]
d1 = (t1[-1] - t1[0]) / (len(t1) - 1); d2 = (t2[-1] - t2[0]) / (len(t2) - 1)
print(f"spacing recorded {d1:.3f} s, replayed {d2:.3f} s")
assert abs(d1 - d2) < 0.3 * d1, "timing"
PY
rm -rf "$work"
echo PASS
