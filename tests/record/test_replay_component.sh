#!/usr/bin/env bash
# Replay into the vergence component: a short run of sim_head's
# frames is recorded (verge record --frames, with the CAN monitor log), then
# the vergence component runs against sim_head's drives with sim_head's
# frames off (--no-frames): its DDS camera sees only what `verge replay`
# publishes. The scheduler sends grants; the component must execute cycles on
# the replayed frames (telemetry frame_sequence values are recorded sequence
# numbers) and report outcomes. Args: SOURCE_DIR BINARY_DIR [LEARNED_DIR].
# Private domain and ports; every process started here is killed at the end.
set -euo pipefail
. "$(dirname "$0")/../support/test_domain.sh"  # VERGE_TEST_DOMAIN, locked until exit
src=$1 bin=$2/bin learned=${3:-$2/components_learned}
work=$(mktemp -d /tmp/verge_replay_component.XXXXXX)
export VERGE_DDS_DOMAIN=$VERGE_TEST_DOMAIN SKIP_DEFAULT_XML_FILE=1
# head, component, CAN monitor: free ports from the kernel
read -r head_port comp_port monitor_port < <(python3 "$src/tests/support/free_ports.py" 3)
scale=2
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null || true; done
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*"
  for f in "$work"/*.log; do echo "---- $f (tail)"; tail -15 "$f"; done
  exit 1
}
start() { "$@" & pids+=($!); }  # a child of this shell, killed by cleanup

# The learned files (the components_learn fixture; trained here when run alone).
if [ ! -f "$learned/qtable.yaml" ] || [ ! -f "$learned/profiles.yaml" ]; then
  learned=$work/learned
  "$bin/vergence_component" --train-only --train-trials 400 --eval-trials 40 --train-out "$learned" --task vergence \
    >"$work/train.log" 2>&1 || fail "training"
fi

# 1. Record 60 of sim_head's frames (2 s: 15 per clock second at scale 2, 30 Hz;
#    up to 30 s: verge record starts ~3.5 s late and sim_head renders ~8 of
#    its 30 frames a second under ASan on a busy host)
#    and the CAN traffic of its drives with nobody driving them (heartbeats).
#    The recording starts once sim_head is up (its start-up, seconds under
#    ASan on a busy host, must not eat into the recording).
start "$bin/sim_head" --config "$src/deploy/config/sim_head.yaml" --time-scale $scale --frame-rate 15 \
  --log-level info --bus "udp:127.0.0.1:$head_port:$comp_port,monitor=$monitor_port" >"$work/sim_head_rec.log" 2>&1
head_pid=${pids[-1]}
for _ in $(seq 300); do grep -q "msg=up " "$work/sim_head_rec.log" && break; sleep 0.1; done
grep -q "msg=up " "$work/sim_head_rec.log" || fail "sim_head did not come up within 30 s"
start "$bin/verge" can dump --bus "udp-monitor:127.0.0.1:$monitor_port" --log "$work/rec/can.log" --ifname can0 --quiet \
  --duration 4
"$bin/verge" record --out "$work/rec" --frames --max-frames 60 --duration 30 --flush-every 0.2 \
  2>"$work/record1.log" &
rec1_pid=$!
pids+=("$rec1_pid")
for _ in $(seq 300); do
  [ -f "$work/rec/frames.csv" ] && [ "$(wc -l <"$work/rec/frames.csv")" -gt 60 ] && break
  kill -0 "$rec1_pid" 2>/dev/null || break
  sleep 0.1
done
kill -INT "$rec1_pid" 2>/dev/null || true
wait "$rec1_pid" || fail "verge record"
kill "$head_pid"; wait "$head_pid" 2>/dev/null || true
n=$(($(wc -l <"$work/rec/frames.csv") - 1))
[ "$n" -ge 30 ] || fail "only $n frames recorded"
tail -n +2 "$work/rec/frames.csv" | cut -d, -f2 | sort -u >"$work/recorded_seqs"

# 2. The component against sim_head's drives only; frames from verge replay.
start "$bin/sim_head" --config "$src/deploy/config/sim_head.yaml" --time-scale $scale --no-frames --log-level info \
  --bus "udp:127.0.0.1:$head_port:$comp_port" 2>"$work/sim_head.log"
start timeout 60 "$bin/verge" record --out "$work/run" --duration 40 2>"$work/record2.log"
rec_pid=${pids[-1]}
start "$bin/vergence_component" --config "$src/deploy/config/vergence_component.yaml" --task vergence \
  --time-scale $scale --qtable "$learned/qtable.yaml" --profiles "$learned/profiles.yaml" --log-level info \
  --bus "udp:127.0.0.1:$comp_port:$head_port" 2>"$work/vergence.log"
comp_pid=${pids[-1]}
# The recording looped (2 s each pass) for as long as the grants come.
start "$bin/verge" replay --in "$work/rec" --repeat 12 --wait-for-subscriber 20 2>"$work/replay.log"
replay_pid=${pids[-1]}
cat >"$work/scheduler.yaml" <<YAML
scheduler: {horizon_slots: 5, period_s: 0.7, policy: exact}
first_frame_s: 3.0
YAML
timeout 60 "$bin/scheduler" --config "$work/scheduler.yaml" --time-scale $scale --frames 8 --log-level info \
  2>"$work/scheduler.log" || fail "scheduler exited with $?"
sleep 1  # the last outcome and telemetry reach the recorder (fixed: their number is not known here)
# No clock warning so far (replayed frames carry exposure times moved to the present).
! grep -q "peer clock offset beyond tolerance" "$work/vergence.log" || fail "clock warning in a synchronised run"
# A stand-in scheduler whose clock runs 1 s ahead: the component warns.
"$bin/deploy_peer" --role scheduler --task vergence --period 0.2 --duration 1.2 --clock-offset 1.0 \
  >"$work/skewed_peer.log" 2>&1 || fail "deploy_peer"
for _ in $(seq 50); do grep -q "peer clock offset beyond tolerance" "$work/vergence.log" && break; sleep 0.1; done
kill "$comp_pid" "$replay_pid" "$rec_pid" 2>/dev/null || true
wait "$comp_pid" 2>/dev/null || true
wait "$rec_pid" 2>/dev/null || true

# 3. Checks.
grep -q "frames=off" "$work/sim_head.log" || fail "sim_head did not run with its frames off"
outcomes=$(($(wc -l <"$work/run/outcomes.csv") - 1))
[ "$outcomes" -ge 2 ] || fail "only $outcomes outcomes recorded"
# telemetry.csv: frame_sequence is column 6, match_valid column 8, dropped column 7.
awk -F, 'NR > 1 && $6 != 0 { print $6 }' "$work/run/telemetry.csv" | sort -u >"$work/used_seqs"
executed=$(awk -F, 'NR > 1 && $6 != 0 && $7 == 0 && $8 == 1' "$work/run/telemetry.csv" | wc -l)
[ "$executed" -ge 3 ] || fail "only $executed cycles executed on a valid frame"
foreign=$(comm -23 "$work/used_seqs" "$work/recorded_seqs" | wc -l)
[ "$foreign" -eq 0 ] || fail "$foreign frame sequence numbers in the telemetry were never recorded: $(comm -23 "$work/used_seqs" "$work/recorded_seqs" | head -5 | tr '\n' ' ')"
succeeded=$(awk -F, 'NR > 1 && $9 == 1' "$work/run/outcomes.csv" | wc -l)
echo "recorded $n frames; component: $outcomes outcomes ($succeeded successes), $executed cycles on $(wc -l <"$work/used_seqs") distinct replayed frames"
grep -E "clock stream=camera" "$work/vergence.log" | sed 's/.* msg=//' || true
warning=$(grep -m1 "peer clock offset beyond tolerance" "$work/vergence.log") || fail "no warning with grants stamped 1 s ahead"
# About 1 s ahead: the offset is the window's estimate (arrival - stamp, so the
# delivery time of a loaded host, ~80 ms seen, is in it).
offset=$(grep -oE "peer=scheduler topic=verge/cycle_grant field=issued_at_unix_s offset_ms=-?[0-9.]+" <<<"$warning" \
  | sed 's/.*offset_ms=//') || fail "unexpected warning: $warning"
awk -v o="$offset" 'BEGIN { exit (o <= -700 && o >= -1100) ? 0 : 1 }' || fail "unexpected offset in: $warning"
echo "$warning" | sed 's/.* msg=//'
# The CAN log of the recording pass parses.
"$bin/verge" can replay --log "$work/rec/can.log" --check | head -3 || fail "can.log does not parse"
rm -rf "$work"
echo PASS
