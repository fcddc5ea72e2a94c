#!/usr/bin/env bash
# The run-time clock check at process level: a stand-in scheduler
# (deploy_peer) whose clock runs 1 s ahead writes grants; the anytime task's
# log shows the warning naming the peer, topic, offset and tolerance. With
# the clocks in agreement, no warning. Args: BINARY_DIR. About 8 s.
set -euo pipefail
. "$(dirname "$0")/../support/test_domain.sh"  # VERGE_TEST_DOMAIN, locked until exit
bin=$1/bin
work=$(mktemp -d /tmp/verge_skew_test.XXXXXX)
export VERGE_DDS_DOMAIN=$VERGE_TEST_DOMAIN SKIP_DEFAULT_XML_FILE=1
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; wait "$p" 2>/dev/null || true; done; }
trap cleanup EXIT
fail() { echo "FAIL: $*"; for f in "$work"/*.log; do echo "---- $f"; tail -8 "$f"; done; exit 1; }

run() {  # run OFFSET NAME: a task for 3.5 s beside a stand-in scheduler whose clock is OFFSET s off
  "$bin/anytime_task" --task "skew_$2" --duration 3.5 --log-level info 2>"$work/$2.log" &
  pids+=($!)
  local task_pid=$!
  "$bin/deploy_peer" --role scheduler --task "skew_$2" --period 0.1 --duration 3 --clock-offset "$1" \
    >"$work/$2_peer.log" 2>&1 || fail "deploy_peer"
  wait "$task_pid" || fail "anytime_task exited with $?"
}

run 1.0 ahead
line=$(grep -m1 "peer clock offset beyond tolerance" "$work/ahead.log") || fail "no clock warning with a peer 1 s ahead"
echo "$line"
for want in "peer=scheduler" "topic=verge/cycle_grant" "field=issued_at_unix_s" "direction=ahead" "tolerance_ms=20.000"; do
  grep -q -- "$want" <<<"$line" || fail "the warning lacks $want"
done
# The first warning comes with the first sample: -1000 ms plus that sample's
# delivery time (tens of ms on a loaded host). The summary at the stop is the
# minimum over the window, where delivery times no longer count.
offset=$(sed -E 's/.*offset_ms=(-?[0-9.]+).*/\1/' <<<"$line")
awk -v o="$offset" 'BEGIN { exit (o < -700 && o > -1010) ? 0 : 1 }' || fail "offset_ms=$offset, expected -1000 plus a delivery time"
[ "$(grep -c "peer clock offset beyond tolerance" "$work/ahead.log")" -le 1 ] || fail "warnings not rate-limited"
summary=$(grep -m1 "clock stream=scheduler:verge/cycle_grant.issued_at_unix_s" "$work/ahead.log") || fail "no clock summary at stop"
offset=$(sed -E 's/.*offset_ms=(-?[0-9.]+).*/\1/' <<<"$summary")
awk -v o="$offset" 'BEGIN { exit (o < -990 && o > -1010) ? 0 : 1 }' || fail "summary offset_ms=$offset, expected about -1000"

run 0 synced
! grep -q "peer clock offset beyond tolerance" "$work/synced.log" || fail "warning with synchronised clocks"
grep "clock stream=" "$work/synced.log" | sed 's/.* msg=//'
rm -rf "$work"
echo PASS
