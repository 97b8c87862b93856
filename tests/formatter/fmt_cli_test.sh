#!/usr/bin/env bash
# End-to-end tests of `yagi-fmt`: every option and every exit status.
# Usage: fmt_cli_test.sh YAGI_FMT_BINARY SOURCE_DIR
set -uo pipefail
. "$(dirname "$0")/../lib/harness.sh"
fmt="$1"
src="$2"
harness_setup

# run NAME EXPECTED_EXIT ARGS... : runs yagi-fmt with no input, keeps stdout/stderr in $out/$err
harness_cmd=("$fmt")
run() { harness_run "$@" </dev/null; }
# run_in NAME EXPECTED_EXIT INPUT ARGS... : the same with INPUT on standard input
run_in() {
  local name="$1" expected="$2" input="$3"
  shift 3
  printf '%s' "$input" | timeout 60 "$fmt" "$@" >"$tmp/out" 2>"$tmp/err"
  check_status "$name" "$expected" $?
}
same_file() { # NAME FILE EXPECTED_CONTENT (trailing line breaks aside)
  if [ "$(cat "$2")" = "$(printf '%s' "$3")" ]; then ok; else fail "$1: $2 is: $(cat "$2")"; fi
}

messy='fluent   f[String];
proc p() f; end proc
'
clean='fluent f[String];
proc p()
  f;
end proc'

# --- in place ----------------------------------------------------------------------------
printf '%s' "$messy" >"$tmp/a.y"
chmod 640 "$tmp/a.y"
run "in place" 0 "$tmp/a.y"
same_file "in place" "$tmp/a.y" "$clean"
cmp -s <(printf '%s\n' "$clean") "$tmp/a.y" && ok || fail "in place: not exactly one final line break"
[ -z "$out$err" ] && ok || fail "in place printed: $out $err"
[ "$(stat -c %a "$tmp/a.y")" = 640 ] && ok || fail "in place: permissions not kept"
run "in place, already formatted" 0 "$tmp/a.y"
same_file "in place, already formatted" "$tmp/a.y" "$clean"

# --- directories: .y and .yagi below them, hidden directories skipped ----------------------
mkdir -p "$tmp/dir/sub" "$tmp/dir/.hidden"
printf '%s' "$messy" >"$tmp/dir/one.y"
printf '%s' "$messy" >"$tmp/dir/sub/two.yagi"
printf '%s' "$messy" >"$tmp/dir/.hidden/three.y"
printf '%s' "$messy" >"$tmp/dir/notes.txt"
run "check dir" 1 --check "$tmp/dir"
contains "check dir" "$out" "$tmp/dir/one.y"
contains "check dir" "$out" "$tmp/dir/sub/two.yagi"
[ "$(wc -l <<<"$out")" -eq 2 ] && ok || fail "check dir: listed $out"
contains "check dir" "$err" "2 of 2 file(s) would be reformatted"
same_file "check does not write" "$tmp/dir/one.y" "$messy"
run "format dir" 0 "$tmp/dir"
same_file "format dir" "$tmp/dir/one.y" "$clean"
same_file "format dir" "$tmp/dir/sub/two.yagi" "$clean"
same_file "hidden dir untouched" "$tmp/dir/.hidden/three.y" "$messy"
same_file "other files untouched" "$tmp/dir/notes.txt" "$messy"
run "check dir, formatted" 0 --check "$tmp/dir"
[ -z "$out" ] && ok || fail "check formatted dir printed: $out"

# --- --check and --diff --------------------------------------------------------------------
printf '%s' "$messy" >"$tmp/b.y"
run "check" 1 --check "$tmp/b.y"
[ "$out" = "$tmp/b.y" ] && ok || fail "check: printed $out"
run "diff" 1 --diff "$tmp/b.y"
contains "diff" "$out" "--- $tmp/b.y"
contains "diff" "$out" "+++ $tmp/b.y"
contains "diff" "$out" "-proc p() f; end proc"
contains "diff" "$out" "+  f;"
same_file "diff does not write" "$tmp/b.y" "$messy"
# The diff applies with patch(1), when it is installed.
if command -v patch >/dev/null; then
  cp "$tmp/b.y" "$tmp/b-patched.y"
  printf '%s\n' "$out" | patch -s "$tmp/b-patched.y" && same_file "diff applies" "$tmp/b-patched.y" "$clean" || fail "diff does not apply"
fi
run "diff, formatted" 0 --diff "$tmp/a.y"
[ -z "$out" ] && ok || fail "diff of a formatted file: $out"
run "check and diff" 1 --check --diff "$tmp/b.y"
contains "check and diff" "$out" "+++ $tmp/b.y"

# --- standard input ------------------------------------------------------------------------
run_in "stdin" 0 "$messy"
[ "$out" = "$clean" ] && ok || fail "stdin: got $out"
run_in "stdin dash" 0 "$messy" -
[ "$out" = "$clean" ] && ok || fail "stdin dash: got $out"
run_in "stdin check" 1 "$messy" --check
[ "$out" = "<stdin>" ] && ok || fail "stdin check: printed $out"
run_in "stdin check formatted" 0 "$clean
" --check
run_in "stdin diff" 1 "$messy" --diff --stdin-filepath src/thing.y
contains "stdin diff" "$out" "--- src/thing.y"
run_in "stdin-filepath in messages" 2 "proc p( f; end proc" --stdin-filepath src/broken.y
contains "stdin-filepath in messages" "$err" "src/broken.y:1:"
run_in "dash with files" 2 "$messy" - "$tmp/a.y"
contains "dash with files" "$err" "cannot be mixed"

# --- syntax errors and --tolerate-errors ---------------------------------------------------
broken='fluent   f[String];
while f == {} f; end while
proc   q()   f; end proc
'
printf '%s' "$broken" >"$tmp/broken.y"
run "syntax errors" 2 "$tmp/broken.y"
contains "syntax errors" "$err" "$tmp/broken.y:2:14: error: expected \`do\`"
contains "syntax errors" "$err" "[E00"
contains "syntax errors" "$err" "not formatted"
same_file "syntax errors: untouched" "$tmp/broken.y" "$broken"
run "check with syntax errors" 2 --check "$tmp/broken.y" "$tmp/a.y"
run "tolerate errors" 0 --tolerate-errors "$tmp/broken.y"
same_file "tolerate errors" "$tmp/broken.y" 'fluent f[String];
while f == {} f; end while
proc q()
  f;
end proc'
contains "tolerate errors" "$err" "only the error-free top-level items were formatted"
run "tolerate errors, check" 0 --tolerate-errors --check "$tmp/broken.y"

# --- --range -------------------------------------------------------------------------------
printf 'fluent   f[String];\nproc p()\n    f  ;\n    f  ;\nend proc\n' >"$tmp/r.y"
run "range" 0 --range 3:3 "$tmp/r.y"
same_file "range" "$tmp/r.y" 'fluent   f[String];
proc p()
  f;
    f  ;
end proc'
run_in "range on stdin" 0 "$(cat "$tmp/r.y")" --range 1:1
contains "range on stdin" "$out" "fluent f[String];"
contains "range on stdin" "$out" "    f  ;"
run "range check" 1 --check --range 4:4 "$tmp/r.y"
run "range check, formatted part" 0 --check --range 3:3 "$tmp/r.y"
run "range needs one file" 2 --range 1:2 "$tmp/a.y" "$tmp/b.y"
contains "range needs one file" "$err" "exactly one file"
for bad in 0:1 3:2 x:1 1 1:2:3 -1:2; do
  run "bad range $bad" 2 --range "$bad" "$tmp/r.y"
  contains "bad range $bad" "$err" "START:END"
done

# --- --indent and --line-width -------------------------------------------------------------
run_in "indent" 0 "$messy" --indent 4
contains "indent" "$out" "    f;"
run_in "line width" 0 'f = {<"aaaa">, <"bbbb">};' --line-width 20
[ "$out" = 'f = {
  <"aaaa">,
  <"bbbb">
};' ] && ok || fail "line width: $out"
run_in "indent 0" 2 "$messy" --indent 0
run_in "indent 17" 2 "$messy" --indent 17
run_in "line width 9" 2 "$messy" --line-width 9
run_in "indent not a number" 2 "$messy" --indent two

# --- .yagi-fmt.toml ------------------------------------------------------------------------
mkdir -p "$tmp/proj/src/deep"
printf 'indent = 3\n' >"$tmp/proj/.yagi-fmt.toml"
printf '%s' "$messy" >"$tmp/proj/src/deep/c.y"
run "config" 0 "$tmp/proj/src/deep/c.y"
contains "config" "$(cat "$tmp/proj/src/deep/c.y")" "   f;"
printf '%s' "$messy" >"$tmp/proj/src/deep/c.y"
run "option overrides config" 0 --indent 2 "$tmp/proj/src/deep/c.y"
same_file "option overrides config" "$tmp/proj/src/deep/c.y" "$clean"
run_in "config for stdin-filepath" 0 "$messy" --stdin-filepath "$tmp/proj/src/x.y"
contains "config for stdin-filepath" "$out" "   f;"
printf 'indent = 3\nline_width = 80\n' >"$tmp/proj/src/.yagi-fmt.toml"
run "bad config" 2 "$tmp/proj/src/deep/c.y"
contains "bad config" "$err" "$tmp/proj/src/.yagi-fmt.toml:2:1: unknown key \`line_width\`"

# --- usage and I/O errors ------------------------------------------------------------------
run "help" 0 --help
contains "help" "$out" "--tolerate-errors"
contains "help" "$out" "exit status"
run "version" 0 --version
contains "version" "$out" "yagi-fmt"
run "unknown option" 2 --frobnicate "$tmp/a.y"
run "missing file" 2 "$tmp/nope.y"
contains "missing file" "$err" "cannot read $tmp/nope.y: no such file or directory"
run "missing and present" 2 --check "$tmp/nope.y" "$tmp/a.y"
if [ "$(id -u)" -ne 0 ]; then
  printf '%s' "$messy" >"$tmp/locked.y"
  chmod 000 "$tmp/locked.y"
  run "unreadable" 2 "$tmp/locked.y"
  chmod 644 "$tmp/locked.y"
fi

# --- garbage: never a crash ----------------------------------------------------------------
head -c 65536 /dev/urandom >"$tmp/binary.y"
run "binary" 2 "$tmp/binary.y"
timeout 60 "$fmt" --tolerate-errors --check "$tmp/binary.y" >/dev/null 2>&1
status=$?
[ "$status" -le 2 ] && ok || fail "binary, tolerated: exit $status"
: >"$tmp/empty.y"
run "empty file" 0 --check "$tmp/empty.y"

# --- the shipped samples are formatted -----------------------------------------------------
run "samples" 0 --check "$src/samples"

harness_summary
