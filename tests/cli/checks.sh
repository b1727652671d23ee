# Shared by the command-line test scripts (sourced): counts into $pass and $failures.
# check NAME CONDITION...: CONDITION must succeed.
# expect_error NAME PATTERN -- COMMAND...: COMMAND must exit 2 with one line on stderr matching
# PATTERN; with expect_error_timeout_s set, a COMMAND running longer fails the check (timeout's
# exit code) instead of hanging the test.
failures=0
pass=0
check() {
  local name="$1"; shift
  if "$@"; then pass=$((pass + 1)); else echo "FAILED: $name"; failures=$((failures + 1)); fi
}
expect_error() {
  local name="$1" pattern="$2"; shift 3
  local out rc
  if [ -n "${expect_error_timeout_s:-}" ]; then
    out=$(timeout "$expect_error_timeout_s" "$@" 2>&1 >/dev/null)
  else
    out=$("$@" 2>&1 >/dev/null)
  fi
  rc=$?
  if [ "$rc" -ne 2 ]; then echo "FAILED: $name: exit code $rc, expected 2 ($out)"; failures=$((failures + 1)); return; fi
  if [ "$(printf '%s\n' "$out" | wc -l)" -ne 1 ]; then echo "FAILED: $name: more than one line: $out"; failures=$((failures + 1)); return; fi
  if ! printf '%s' "$out" | grep -q -- "$pattern"; then echo "FAILED: $name: '$out' lacks '$pattern'"; failures=$((failures + 1)); return; fi
  pass=$((pass + 1))
}
