#!/usr/bin/env bash
# tools/demo.sh in a short form; see CMakeLists.txt. Args: SOURCE_DIR BINARY_DIR
# [BUDGET_S: the whole demo's bound, default 110; 330 in sanitizer trees].
set -euo pipefail
. "$(dirname "$0")/../support/test_domain.sh"  # VERGE_TEST_DOMAIN, locked until exit
src=$1 bin=$2 budget=${3:-110}
# head, component, CAN monitor: tools/demo.sh takes DEMO_CAN_PORT and the next two
port=$(python3 "$src/tests/support/free_ports.py" 3 --consecutive)
work=$(mktemp -d /tmp/verge_demo_test.XXXXXX)
fail() { echo "FAIL: $*"; echo "---- launch.log (tail) ----"; tail -40 "$work/out/demo/launch.log" 2>/dev/null || true; exit 1; }
start=$(date +%s)
DEMO_SKIP_SETUP=1 BUILD_DIR=$bin DEMO_OUT=$work/out DEMO_FRAMES=6 DEMO_TIME_SCALE=10 \
  DEMO_TRAIN_TRIALS=200 DEMO_EVAL_TRIALS=60 DEMO_LIVE=line DEMO_DOMAIN=$VERGE_TEST_DOMAIN DEMO_CAN_PORT=$port \
  timeout "$budget" "$src/tools/demo.sh" || fail "tools/demo.sh exited with $?"
run=$work/out/demo
echo "demo took $(( $(date +%s) - start )) s"

# Every task (vergence, concave, table) had cycles in some frame with its outcome realised.
for task in vergence concave table; do
  awk -F, -v t="$task" 'NR > 1 { n = split($14, a, ";"); for (i = 1; i <= n; ++i) { split(a[i], f, ":");
       if (f[1] == t && f[2] > 0 && f[3] != "-") ok = 1 } } END { exit ok ? 0 : 1 }' "$run/frames.csv" \
    || fail "task $task was never served with a realised outcome (frames.csv)"
  grep -q ",$task," "$run/record/grants.csv" || fail "no grant for $task recorded"
  grep -q ",$task," "$run/record/outcomes.csv" || fail "no outcome of $task recorded"
done
[ "$(($(wc -l <"$run/frames.csv") - 1))" -ge 6 ] || fail "fewer than 6 frames logged"
[ "$(($(wc -l <"$run/record/telemetry.csv") - 1))" -ge 1 ] || fail "no telemetry recorded"
for png in allocation outcomes vergence; do
  [ -s "$run/$png.png" ] || fail "$png.png missing"
done
grep -q "^vergence " "$run/summary.txt" || fail "summary has no vergence row"
# The CAN log of the run: candump -l lines the project's parser accepts, with
# the CANopen traffic between the vergence component and sim_head's drives.
[ -s "$run/record/can.log" ] || fail "no CAN log (record/can.log)"
head -1 "$run/record/can.log" | grep -Eq '^\([0-9]+\.[0-9]{6}\) can0 [0-9A-F]{3}#[0-9A-F]*$' \
  || fail "can.log is not in candump -l format: $(head -1 "$run/record/can.log")"
"$bin/bin/verge" can replay --log "$run/record/can.log" --check >"$work/can_summary.txt" || fail "can.log does not parse"
cat "$work/can_summary.txt"
for kind in sdo tpdo rpdo sync heartbeat nmt; do
  awk -v k="$kind" '$1 == k && $2 > 0 { ok = 1 } END { exit ok ? 0 : 1 }' "$work/can_summary.txt" \
    || fail "no $kind frames in the CAN log"
done
# verge can replay sends the log onto a bus again (as canplayer): a listener
# on that bus's monitor port receives every frame.
"$bin/bin/verge" can dump --bus "udp-monitor:127.0.0.1:$((port + 2))" --log "$work/replayed.log" --quiet --duration 20 &
dump_pid=$!
sleep 0.5
"$bin/bin/verge" can replay --log "$run/record/can.log" --speed 5 \
  --bus "udp:127.0.0.1:$port:$((port + 1)),monitor=$((port + 2))" || { kill $dump_pid; fail "verge can replay --bus"; }
sleep 0.3
kill $dump_pid; wait $dump_pid 2>/dev/null || true
logged=$(wc -l <"$run/record/can.log") replayed=$(wc -l <"$work/replayed.log")
echo "CAN log: $logged frames, $replayed received again after verge can replay --speed 5"
[ "$((replayed * 100))" -ge "$((logged * 99))" ] && [ "$replayed" -le "$logged" ] || fail "verge can replay: $logged frames in the log, $replayed received"
# No process of this run is left (their command lines name $work).
sleep 0.5
for pattern in "$work" "udp:127.0.0.1:$port:" "udp:127.0.0.1:$((port + 1)):" "udp-monitor:127.0.0.1:$((port + 2))"; do
  if pgrep -f "$pattern" >/dev/null; then pgrep -af "$pattern"; fail "processes left behind ($pattern)"; fi
done
rm -rf "$work"
echo "PASS"
