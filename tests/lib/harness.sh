# Shared harness of the bash test scripts under tests/ (sourced, not run).
#
# A script sources it first thing, before any `cd`, so the path holds from any directory:
#
#   set -uo pipefail
#   . "$(dirname "$0")/../lib/harness.sh"
#
# and then calls harness_setup, its checks, and, as its last command, harness_summary.
#
#   harness_setup        creates the scratch directory $tmp (removed on exit by an EXIT
#                        trap) and sets the counters $passed and $failed to 0.
#   ok                   counts one passed check; prints nothing.
#   fail MESSAGE...      counts one failed check and prints "FAIL: MESSAGE...".
#   check_status NAME EXPECTED_EXIT STATUS
#                        reads $tmp/out and $tmp/err into $out and $err, then ok if STATUS
#                        equals EXPECTED_EXIT, else fail with NAME, both statuses and $err.
#   harness_run NAME EXPECTED_EXIT ARGS...
#                        runs `timeout 60 "${harness_cmd[@]}" ARGS...` (60 s unless
#                        YAGI_TEST_TIMEOUT says otherwise: the ThreadSanitizer build is
#                        5-15 times slower) (in the directory
#                        $harness_cwd, in a subshell, when that is set and not empty) with
#                        stdout in $tmp/out and stderr in $tmp/err, then check_status.
#                        stdin is the caller's: redirect the call to give it one.
#   run NAME EXPECTED_EXIT ARGS...
#                        harness_run; a script may redefine it (e.g. with </dev/null).
#   contains NAME HAYSTACK NEEDLE
#                        ok if the text HAYSTACK contains the fixed string NEEDLE, else fail
#                        with NAME, NEEDLE and HAYSTACK.
#   absolute PATH        prints PATH made absolute (its directory must exist).
#   harness_summary      prints "N passed, M failed" and returns 0 only if nothing failed
#                        (so that as the last command it is the script's exit status).
#
# harness_cmd (an array: the program under test and any fixed leading arguments) and
# harness_cwd are the script's to set before the first run.

harness_setup() {
  tmp="$(mktemp -d)"
  trap 'rm -rf "$tmp"' EXIT
  passed=0
  failed=0
}

ok() { passed=$((passed + 1)); }
fail() { failed=$((failed + 1)); echo "FAIL: $*"; }

check_status() {
  out="$(cat "$tmp/out")"
  err="$(cat "$tmp/err")"
  if [ "$3" -eq "$2" ]; then ok; else fail "$1: exit $3, expected $2; stderr: $err"; fi
}

harness_run() {
  local name="$1" expected="$2"
  shift 2
  if [ -n "${harness_cwd:-}" ]; then
    (cd "$harness_cwd" && timeout "${YAGI_TEST_TIMEOUT:-60}" "${harness_cmd[@]}" "$@" >"$tmp/out" 2>"$tmp/err")
  else
    timeout "${YAGI_TEST_TIMEOUT:-60}" "${harness_cmd[@]}" "$@" >"$tmp/out" 2>"$tmp/err"
  fi
  check_status "$name" "$expected" $?
}
run() { harness_run "$@"; }

contains() { # NAME HAYSTACK NEEDLE
  if grep -qF -- "$3" <<<"$2"; then ok; else fail "$1: output lacks '$3'; got: $2"; fi
}

absolute() { echo "$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"; }

harness_summary() {
  echo "$passed passed, $failed failed"
  [ "$failed" -eq 0 ]
}
