#!/usr/bin/env bash
# The main job on the embedded default, by one command:
#
#   tools/demo.sh
#
# 1. tools/setup.sh: installs what is missing (apt) and builds Release into build/;
# 2. trains a default Q-table when out/train/qtable.yaml is missing (verge train
#    --actions gain, the paper's 9667 trials, about 2 min, with progress);
# 3. makes the performance profiles when out/evaluate/profiles.yaml is missing
#    (verge evaluate --policies specialised, a quick evaluation);
# 4. runs the deployment through verge_launch (deploy/launch/demo.yaml): sim_head,
#    the vergence component, the scheduler, two anytime tasks and a recorder
#    (verge record, and verge can dump for the CAN log) as separate processes over DDS (loopback QoS, a private
#    domain, private CAN-over-UDP ports) for DEMO_FRAMES scheduling frames, with a
#    live status (verge top on a terminal, a status line otherwise);
# 5. prints a summary and writes the report (tools/plots/run_report.py): PNG
#    figures in out/demo/ from the scheduler's frame log and the recording.
#
# It stops by itself and leaves no process behind. Knobs (environment):
#   BUILD_DIR=build  DEMO_OUT=out  DEMO_FRAMES=20  DEMO_TIME_SCALE=5
#   DEMO_TRAIN_TRIALS=9667  DEMO_TRAIN_ACTIONS=gain  DEMO_EVAL_TRIALS=500  DEMO_SKIP_SETUP=1 (no apt, no build)
#   DEMO_DOMAIN, DEMO_CAN_PORT (and +1, +2 the CAN monitor): private by default, from the pid
#   DEMO_LIVE=top|line|none (default: top on a terminal, else line)
# docs/DEMO.md has the details.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
BUILD_DIR=${BUILD_DIR:-build}
[ "${DEMO_SKIP_SETUP:-0}" = 1 ] || BUILD_DIR=$BUILD_DIR tools/setup.sh
BIN=$(cd "$BUILD_DIR/bin" && pwd)
OUT=$(mkdir -p "${DEMO_OUT:-out}" && cd "${DEMO_OUT:-out}" && pwd)
RUN=$OUT/demo
FRAMES=${DEMO_FRAMES:-20}
SCALE=${DEMO_TIME_SCALE:-5}
TRAIN_TRIALS=${DEMO_TRAIN_TRIALS:-9667}
# The shipped default: the dense matcher with the gain action set (docs/REPRODUCTION.md
# "Beyond the paper" says why); DEMO_TRAIN_ACTIONS=paper trains the paper's steps.
TRAIN_ACTIONS=${DEMO_TRAIN_ACTIONS:-gain}
EVAL_TRIALS=${DEMO_EVAL_TRIALS:-500}
PY=/usr/bin/python3   # Debian's, with matplotlib (a pyenv python3 on PATH may lack it)
if [ -z "${DEMO_LIVE:-}" ]; then [ -t 1 ] && DEMO_LIVE=top || DEMO_LIVE=line; fi
start_s=$(date +%s.%N)
elapsed() { awk -v a="$start_s" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }'; }

# -- learned files ---------------------------------------------------------------
if [ ! -f "$OUT/train/qtable.yaml" ]; then
  echo "[demo] no $OUT/train/qtable.yaml: training a default Q-table ($TRAIN_TRIALS trials)"
  "$BIN/verge" train --out "$OUT/train" --trials "$TRAIN_TRIALS" --actions "$TRAIN_ACTIONS"
fi
if [ ! -f "$OUT/evaluate/profiles.yaml" ]; then
  echo "[demo] no $OUT/evaluate/profiles.yaml: evaluating the specialised policies ($EVAL_TRIALS trials)"
  (cd "$OUT/.." && "$BIN/verge" evaluate --policies specialised --trials "$EVAL_TRIALS" \
      --qtable "$OUT/train/qtable.yaml" --out "$OUT/evaluate")
fi

# -- the deployment -------------------------------------------------------------
rm -rf "$RUN"
mkdir -p "$RUN/record"
export SKIP_DEFAULT_XML_FILE=1
export VERGE_DDS_DOMAIN=${DEMO_DOMAIN:-$((1 + $$ % 230))}
export VERGE_DEMO_OUT=$RUN VERGE_TIME_SCALE=$SCALE VERGE_FRAMES=$FRAMES
export VERGE_DEMO_QTABLE=$OUT/train/qtable.yaml VERGE_DEMO_PROFILES=$OUT/evaluate/profiles.yaml
port=${DEMO_CAN_PORT:-$((32000 + 3 * ($$ % 10000)))}
export VERGE_CAN_PORT_HEAD=$port VERGE_CAN_PORT_COMPONENT=$((port + 1)) VERGE_CAN_PORT_MONITOR=$((port + 2))
echo "[demo] deployment: domain $VERGE_DDS_DOMAIN, $FRAMES frames at time scale $SCALE, logs in $RUN/launch.log"

launch_pid="" live_pid=""
cleanup() {
  # Only our own children, by pid (the launcher takes its process groups with it).
  [ -n "$live_pid" ] && kill "$live_pid" 2>/dev/null || true
  [ -n "$launch_pid" ] && kill -TERM "$launch_pid" 2>/dev/null || true
  [ -n "$launch_pid" ] && wait "$launch_pid" 2>/dev/null || true
}
trap 'cleanup; exit 130' INT TERM

"$BIN/verge_launch" deploy/launch/demo.yaml --duration "$(awk -v f="$FRAMES" -v s="$SCALE" 'BEGIN { printf "%d", 60 + 2 * f * 14 / s }')" \
  >"$RUN/launch.log" 2>&1 &
launch_pid=$!

status_line() {
  local n=0
  [ -f "$RUN/frames.csv" ] && n=$(($(wc -l <"$RUN/frames.csv") - 1))
  local g=0 o=0 s=0
  if [ -f "$RUN/record/outcomes.csv" ]; then
    g=$(($(wc -l <"$RUN/record/grants.csv") - 1))
    o=$(($(wc -l <"$RUN/record/outcomes.csv") - 1))
    s=$(awk -F, 'NR > 1 && $9 == 1' "$RUN/record/outcomes.csv" | wc -l)
  fi
  printf '[demo] %5s s  frames %d/%d  grants %d  outcomes %d  successes %d\n' \
    "$(elapsed)" "$n" "$FRAMES" "$g" "$o" "$s"
}
case "$DEMO_LIVE" in
  top) "$BIN/verge" top --interval 1 --domain "$VERGE_DDS_DOMAIN" & live_pid=$! ;;
  line) (while kill -0 "$launch_pid" 2>/dev/null; do sleep 5; status_line; done) & live_pid=$! ;;
esac
set +e
wait "$launch_pid"
launch_status=$?
set -e
launch_pid=""
if [ -n "$live_pid" ]; then kill "$live_pid" 2>/dev/null || true; wait "$live_pid" 2>/dev/null || true; fi
live_pid=""
[ "$DEMO_LIVE" = top ] && clear 2>/dev/null || true
status_line
echo "[demo] verge_launch exit status $launch_status"
grep -E "scheduler \| .*(stopped|summary)|vergence \| .*stopped" "$RUN/launch.log" | tail -3 || true

# -- summary and report --------------------------------------------------------------
"$PY" tools/plots/run_report.py --frames "$RUN/frames.csv" --record "$RUN/record" --out "$RUN" \
  --summary "$RUN/summary.txt"
if [ -f "$RUN/record/can.log" ]; then  # the CAN log: checked and summarised (verge can replay --check)
  "$BIN/verge" can replay --log "$RUN/record/can.log" --check >>"$RUN/summary.txt" 2>&1 \
    || echo "CAN log $RUN/record/can.log does not parse" >>"$RUN/summary.txt"
fi
cat "$RUN/summary.txt"
printf '[demo] wall time %s s; report: %s/*.png\n' "$(elapsed)" "$RUN"
exit "$launch_status"
