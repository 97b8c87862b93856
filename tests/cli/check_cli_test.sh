#!/usr/bin/env bash
# End-to-end tests of `yagi check`: output formats, exit codes, and garbage input.
# Usage: check_cli_test.sh YAGI_BINARY SOURCE_DIR
set -uo pipefail
. "$(dirname "$0")/../lib/harness.sh"
yagi="$1"
src="$2"
harness_setup
# run NAME EXPECTED_EXIT ARGS... (tests/lib/harness.sh): runs yagi, stdout/stderr in $out/$err
harness_cmd=("$yagi")

# Every sample checks clean and prints nothing.
mapfile -t samples < <(find "$src/samples" -name '*.y' | sort)
run "samples" 0 check "${samples[@]}"
[ -z "$out$err" ] && ok || fail "samples printed: $out $err"

# Text format: file:line:col: severity: message [code]
printf 'fluent f[String];\ng += {"a"};\n' >"$tmp/undeclared.y"
run "text format" 1 check "$tmp/undeclared.y"
contains "text format" "$out" "$tmp/undeclared.y:2:1: error: \`g\` is not a declared fluent or fact [E020]"

# JSON format
run "json format" 1 check --format json "$tmp/undeclared.y"
if python3 - "$tmp/out" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
assert isinstance(d, list) and len(d) == 1, d
e = d[0]
assert set(e) == {"file", "line", "column", "endLine", "endColumn", "severity", "code", "message"}, e
assert (e["line"], e["column"], e["endLine"], e["endColumn"]) == (2, 1, 2, 2), e
assert e["severity"] == "error" and e["code"] == "E020", e
PY
then ok; else fail "json format: $out"; fi

# A clean file in JSON is an empty array.
printf 'fluent f[String];\nf += {"a"};\n' >"$tmp/clean.y"
run "json clean" 0 check --format json "$tmp/clean.y"
[ "$(tr -d ' \n' <<<"$out")" = "[]" ] && ok || fail "json clean: $out"

# Warnings alone exit 0.
printf 'fluent f[{"a"}];\ntest <"b"> in f;\n' >"$tmp/warning.y"
run "warning only" 0 check "$tmp/warning.y"
contains "warning only" "$out" "warning:"

# Usage and I/O problems exit 2 with a clear message.
run "no files" 2 check
contains "no files" "$err" "no input files"
run "missing file" 2 check "$tmp/nope.y"
contains "missing file" "$err" "cannot read $tmp/nope.y: no such file"
run "directory" 2 check "$tmp"
contains "directory" "$err" "is a directory"
run "bad format" 2 check --format xml "$tmp/clean.y"
run "unknown option" 2 check --frobnicate "$tmp/clean.y"
run "unknown command" 2 frobnicate

# Garbage input: empty, binary, huge. Never a crash (exit 0 or 1 only).
: >"$tmp/empty.y"
run "empty file" 0 check "$tmp/empty.y"
head -c 65536 /dev/urandom >"$tmp/binary.y"
run "binary file" 1 check "$tmp/binary.y"
python3 - "$tmp/big.y" <<'PY'
import sys
with open(sys.argv[1], "w") as f:
    f.write('fluent f[String];\n')
    line = 'f += {"%06d"};\n'
    n = 0
    while f.tell() < 10 * 1024 * 1024:
        f.write(line % n); n += 1
PY
run "10 MB file" 0 check "$tmp/big.y"
python3 - "$tmp/big_errors.y" <<'PY'
import sys
with open(sys.argv[1], "w") as f:
    for i in range(20000):
        f.write('proc p%d() f += ) end proc\n' % i)
PY
run "many syntax errors" 1 check "$tmp/big_errors.y"
contains "many syntax errors" "$err" "more diagnostics not shown"

harness_summary
