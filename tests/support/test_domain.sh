# The DDS domain of a shell test (source it; the C++ tests' TestDomain() in
# tests/support/test_domain.h does the same): the first domain from
# 1 + $$ % 230 whose lock file in /tmp/verge-test-domains this shell gets an
# exclusive flock on, held on fd 8 until the script (and every child that
# inherited fd 8) exits. Sets VERGE_TEST_DOMAIN; falls back to 1 + $$ % 230.
verge_test_domain() {
  local dir=/tmp/verge-test-domains i d
  mkdir -p "$dir" 2>/dev/null && chmod 1777 "$dir" 2>/dev/null || true
  for ((i = 0; i < 230; i++)); do
    d=$((1 + ($$ + i) % 230))
    exec 8>>"$dir/$d.lock" 2>/dev/null || continue
    if flock -n 8; then
      VERGE_TEST_DOMAIN=$d
      return 0
    fi
    exec 8>&-
  done
  VERGE_TEST_DOMAIN=$((1 + $$ % 230))
}
verge_test_domain
