#!/usr/bin/env bash
# Names the tests of a ctest log that failed an attempt and passed a later one
# (ctest --repeat until-pass:N), one a line; prints nothing when there are none.
#
#   tools/ctest_retries.sh build/ctest.log
#
# tools/test.sh and tools/sanitize.sh call it after their suite, and .ci/run
# prints the whole list at its end: a test that needs a second attempt in two
# CI runs in a row is a defect to fix (docs/BENCHMARKS.md, "CI").
set -euo pipefail
[ $# -eq 1 ] || { echo "usage: $0 CTEST_LOG" >&2; exit 2; }
[ -r "$1" ] || { echo "$0: $1: cannot be read" >&2; exit 2; }
awk '
  match($0, /Test +#[0-9]+: [^ ]+ /) {
    split(substr($0, RSTART, RLENGTH), f, ": ");
    name = f[2]; sub(/ +$/, "", name);
    if ($0 ~ /\*\*\*|Failed|Exception|Timeout/ && $0 !~ / Passed /) failed[name] = 1;
    else if ($0 ~ / Passed /) passed[name] = 1;
  }
  END { for (n in failed) if (n in passed) print n }
' "$1" | sort
