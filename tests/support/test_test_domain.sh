#!/usr/bin/env bash
# Two shells that start from the same candidate domain (subshells share $$,
# as two pids 230 apart would) get different domains, each held until it
# exits; after both exit, the first domain is free again. Args: SOURCE_DIR.
set -euo pipefail
helper=$1/tests/support/test_domain.sh
work=$(mktemp -d /tmp/verge_test_domain.XXXXXX)
trap 'rm -rf "$work"' EXIT
( . "$helper"; echo "$VERGE_TEST_DOMAIN" >"$work/a"; sleep 3 ) &
for _ in $(seq 50); do [ -s "$work/a" ] && break; sleep 0.1; done
( . "$helper"; echo "$VERGE_TEST_DOMAIN" >"$work/b" )
wait
a=$(cat "$work/a") b=$(cat "$work/b")
[ "$a" != "$b" ] || { echo "FAIL: both shells got domain $a"; exit 1; }
[ "$a" -ge 1 ] && [ "$a" -le 230 ] && [ "$b" -ge 1 ] && [ "$b" -le 230 ] || { echo "FAIL: $a, $b not in 1..230"; exit 1; }
( . "$helper"; echo "$VERGE_TEST_DOMAIN" >"$work/c" )
c=$(cat "$work/c")
[ "$c" = "$a" ] || { echo "FAIL: domain $a was not released (got $c)"; exit 1; }
echo "ok: concurrent shells got domains $a and $b; $a free again after exit"
