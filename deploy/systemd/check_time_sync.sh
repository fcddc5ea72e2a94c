#!/bin/sh
# ExecStartPre of the verge units: refuse to start a component whose host
# clock is not synchronised (grants carry absolute start times; see
# docs/DEPLOY.md, "Time"). chrony: `chronyc tracking`; otherwise systemd's
# timedatectl. VERGE_MAX_CLOCK_OFFSET_S (default 0.005) is the tolerance.
# Set VERGE_SKIP_TIME_CHECK=1 to start anyway (a warning is logged).
set -u
max="${VERGE_MAX_CLOCK_OFFSET_S:-0.005}"
if [ "${VERGE_SKIP_TIME_CHECK:-0}" = "1" ]; then
  echo "level=warn msg=\"time synchronisation check skipped (VERGE_SKIP_TIME_CHECK=1)\"" >&2
  exit 0
fi
if command -v chronyc >/dev/null 2>&1; then
  offset=$(chronyc -c tracking 2>/dev/null | cut -d, -f5)   # "System time" offset, seconds
  if [ -z "$offset" ]; then
    echo "level=error msg=\"chronyc tracking gave no answer: is chronyd running?\"" >&2
    exit 1
  fi
  if awk -v o="$offset" -v m="$max" 'BEGIN { if (o < 0) o = -o; exit !(o <= m) }'; then
    exit 0
  fi
  echo "level=error msg=\"clock offset ${offset} s exceeds ${max} s\"" >&2
  exit 1
fi
if [ "$(timedatectl show -p NTPSynchronized --value 2>/dev/null)" = "yes" ]; then
  exit 0
fi
echo "level=error msg=\"the clock is not synchronised (neither chrony nor timedatectl says so)\"" >&2
exit 1
