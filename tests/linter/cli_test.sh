#!/usr/bin/env bash
# yagi-lint as a user runs it: exit statuses, the four output formats (SARIF checked against
# the required-fields schema, JSON against `yagi check --format json`), --statistics, --diff
# and --fix on disk, directory search with .gitignore, configuration discovery and errors,
# and files shared by several programs.
#
# Usage: cli_test.sh YAGI_LINT SOURCE_DIR [YAGI]
set -uo pipefail
. "$(dirname "$0")/../lib/harness.sh"
lint="$(absolute "$1")"
src="$(cd "$2" && pwd)"
yagi="${3:+$(absolute "$3")}"
fixtures="$src/tests/fixtures/lint"
harness_setup

# expect_status WANT CMD...: runs CMD, output in $tmp/out and $tmp/err.
expect_status() {
  local want="$1"
  shift
  "$@" >"$tmp/out" 2>"$tmp/err"
  local got=$?
  if [ "$got" -eq "$want" ]; then ok; else fail "exit $got, expected $want: $*"; cat "$tmp/out" "$tmp/err"; fi
}
expect_grep() {  # expect_grep PATTERN FILE
  if grep -qE -- "$1" "$2"; then ok; else fail "no match for '$1' in $2:"; cat "$2"; fi
}

cd "$tmp"

# --- exit statuses ------------------------------------------------------------------------
expect_status 0 "$lint" "$src/samples"
expect_grep "^All checks passed\.$" "$tmp/out"
expect_status 0 "$lint" "$fixtures/L302-unused-action.y"          # warnings only
expect_grep "L302 unused-action" "$tmp/out"
expect_status 1 "$lint" --fail-on warning "$fixtures/L302-unused-action.y"
printf 'undeclared;\n' >core_error.y
expect_status 1 "$lint" core_error.y
expect_grep "core_error.y:1:1: error: .* \[E020 undeclared-relation\]" "$tmp/out"
expect_status 0 "$lint" --exit-zero core_error.y
expect_status 2 "$lint" no_such_file.y
expect_grep "no such file" "$tmp/err"
expect_status 2 "$lint" --format xml core_error.y
expect_status 2 "$lint" --no-such-option
expect_status 2 "$lint" --select L999 core_error.y
expect_status 2 "$lint" --ignore E020 core_error.y
expect_grep "errors cannot be configured" "$tmp/err"
expect_status 0 "$lint" --list-rules
expect_grep "^L101  argument-outside-domain" "$tmp/out"

# --- JSON: yagi check's objects plus rule and fix -----------------------------------------
expect_status 1 "$lint" --format json core_error.y
cp "$tmp/out" lint.json
if [ -n "$yagi" ]; then
  "$yagi" check --format json core_error.y >check.json 2>/dev/null
  if python3 - lint.json check.json <<'PY'
import json, sys
lint = json.load(open(sys.argv[1])); check = json.load(open(sys.argv[2]))
assert [{k: v for k, v in o.items() if k not in ("rule", "fix")} for o in lint] == check, (lint, check)
assert all(o["rule"] == "undeclared-relation" and o["fix"] is None for o in lint)
PY
  then ok; else fail "JSON objects differ from yagi check's"; fi
fi
cp "$fixtures/fix/binders.y" binders.y
expect_status 0 "$lint" --format json binders.y
if python3 - "$tmp/out" <<'PY'
import json, sys
found = json.load(open(sys.argv[1]))
fixes = [o["fix"] for o in found if o["code"] == "L306"]
assert len(fixes) == 3 and all(f["applicability"] == "safe" for f in fixes), found
assert fixes[0]["edits"] == [{"line": 5, "column": 14, "endLine": 5, "endColumn": 16, "newText": "_"}], fixes[0]
PY
then ok; else fail "JSON fix objects"; fi

# --- SARIF --------------------------------------------------------------------------------
expect_status 1 "$lint" --format sarif core_error.y "$fixtures/L105-duplicate-domain-value.y"
cp "$tmp/out" out.sarif
if python3 -c "import jsonschema" 2>/dev/null; then
  if python3 - out.sarif "$src/tests/linter/sarif-2.1.0-required.schema.json" <<'PY'
import json, sys, jsonschema
sarif = json.load(open(sys.argv[1])); schema = json.load(open(sys.argv[2]))
jsonschema.validate(sarif, schema)
run = sarif["runs"][0]
ids = [r["id"] for r in run["tool"]["driver"]["rules"]]
assert len(ids) == len(set(ids)) and "E020" in ids and "L105" in ids
for result in run["results"]:
    assert ids[result["ruleIndex"]] == result["ruleId"]
    loc = result["locations"][0]["physicalLocation"]["artifactLocation"]
    assert not loc["uri"].startswith("/"), loc
levels = {r["ruleId"]: r["level"] for r in run["results"]}
assert levels["E020"] == "error" and levels["L105"] == "warning", levels
assert any("fixes" in r for r in run["results"])
PY
  then ok; else fail "SARIF does not validate"; fi
else
  echo "note: python3-jsonschema not installed; SARIF checked for JSON only"
  python3 -m json.tool out.sarif >/dev/null && ok || fail "SARIF is not JSON"
fi

# --- GitHub annotations and statistics -----------------------------------------------------
expect_status 0 "$lint" --format github "$fixtures/L302-unused-action.y"
expect_grep "^::warning file=[^,]*L302-unused-action.y,line=6,col=8,endLine=6,endColumn=13,title=L302 unused-action::action \`never\`" "$tmp/out"
expect_status 0 "$lint" --statistics "$fixtures/L306-unused-variable.y" "$fixtures/L302-unused-action.y"
expect_grep "^ +3  L306  unused-variable +\[\*\] 1 fixable$" "$tmp/out"
expect_grep "^ +1  L302  unused-action" "$tmp/out"
expect_grep "^ +4  total$" "$tmp/out"

# --- --diff writes nothing, --fix writes the fixed text ------------------------------------
cp "$fixtures/fix/empty_statements.y" fixme.y
expect_status 1 "$lint" --diff fixme.y
expect_grep "^-flip\(\);;$" "$tmp/out"
expect_grep "^\+flip\(\);$" "$tmp/out"
cmp -s fixme.y "$fixtures/fix/empty_statements.y" && ok || fail "--diff changed the file"
expect_status 0 "$lint" --fix fixme.y
cmp -s fixme.y "$fixtures/fix/empty_statements.fixed.y" && ok || fail "--fix result differs"
expect_grep "fixed 3 findings in 1 file" "$tmp/err"
expect_status 0 "$lint" --diff fixme.y                           # nothing left to fix
cp "$fixtures/fix/unsafe.y" unsafe.y
expect_status 0 "$lint" --fix unsafe.y
cmp -s unsafe.y "$fixtures/fix/unsafe.fixed.y" && ok || fail "--fix applied an unsafe fix"
expect_status 0 "$lint" --fix --unsafe-fixes unsafe.y
cmp -s unsafe.y "$fixtures/fix/unsafe.unsafe.y" && ok || fail "--unsafe-fixes result differs"
expect_status 2 "$lint" --fix --diff unsafe.y

# --- directories: *.y and *.yagi, .gitignore, exclude --------------------------------------
mkdir -p proj/ignored proj/sub proj/build/out proj/keep
printf 'fluent a;\n' >proj/a.y
printf 'fluent b;\n' >proj/ignored/b.y
printf 'fluent c;\n' >proj/c.skip.y
printf 'fluent d;\n' >proj/sub/d.yagi
printf 'fluent e;\n' >proj/e.txt
printf 'fluent f;\n' >proj/build/out/f.y
printf 'fluent k;\n' >proj/keep/k.skip.y
printf 'ignored/\n*.skip.y\n!keep/*.skip.y\n' >proj/.gitignore
printf 'exclude = ["build/**"]\n' >proj/yagi-lint.toml
expect_status 0 "$lint" proj
expect_grep "^proj/a.y:1:8: warning" "$tmp/out"
expect_grep "^proj/sub/d.yagi:1:8:" "$tmp/out"
expect_grep "^proj/keep/k.skip.y:1:8:" "$tmp/out"
if grep -qE "b.y|c.skip.y|e.txt|f.y" "$tmp/out"; then fail "ignored files were linted"; cat "$tmp/out"; else ok; fi
expect_status 0 "$lint" proj/build/out/f.y                           # named: linted
expect_grep "f.y:1:8" "$tmp/out"
expect_status 0 "$lint" --force-exclude proj/build/out/f.y
expect_grep "^All checks passed" "$tmp/out"

# --- configuration: discovery, per-file ignores, errors ------------------------------------
mkdir -p conf/lib
printf 'fluent a;\naction x()\nsignal: "x";\nend action\n' >conf/lib/l.y
cat >conf/yagi-lint.toml <<'TOML'
[severity]
unused-relation = "error"
[per-file-ignores]
"lib/*.y" = ["L302"]
TOML
expect_status 1 "$lint" conf/lib/l.y
expect_grep "l.y:1:8: error: .*L301" "$tmp/out"
if grep -q L302 "$tmp/out"; then fail "per-file-ignores did not apply"; else ok; fi
printf 'select = ["L3"]\n\n[severity]\nunused-actoin = "warning"\n' >conf/yagi-lint.toml
expect_status 2 "$lint" conf/lib/l.y
expect_grep "conf/yagi-lint.toml:4:1: unknown rule unused-actoin" "$tmp/err"
printf 'select = [' >conf/yagi-lint.toml
expect_status 2 "$lint" conf/lib/l.y
expect_grep "yagi-lint.toml:1:" "$tmp/err"
rm conf/yagi-lint.toml
printf '[lint]\nignore = ["L3"]\n' >conf/yagi.toml
expect_status 0 "$lint" conf/lib/l.y
expect_grep "^All checks passed" "$tmp/out"
expect_status 0 "$lint" --config /dev/null conf/lib/l.y        # explicit config wins
expect_grep "L301" "$tmp/out"

# --- a library shared by two programs -------------------------------------------------------
mkdir -p shared
cat >shared/lib.y <<'Y'
action a()
signal: "a";
end action
action b()
signal: "b";
end action
action never()
signal: "never";
end action
Y
printf '@include "lib.y";\na();\n' >shared/one.y
printf '@include "lib.y";\nb();\n' >shared/two.y
expect_status 0 "$lint" shared
expect_grep "lib.y:7:8: warning: action \`never\`" "$tmp/out"
if grep -qE "action \`(a|b)\`" "$tmp/out"; then fail "a or b reported unused"; cat "$tmp/out"; else ok; fi
expect_grep "^Found 1 finding " "$tmp/out"

harness_summary
