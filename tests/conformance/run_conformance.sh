#!/usr/bin/env bash
# Runs a folder of conformance programs the way shared/conformance/README.md says, and
# compares final state (--print-state, ignoring whitespace), exit code, and signals (--trace).
# Usage: run_conformance.sh YAGI_BINARY DIR
set -uo pipefail
. "$(dirname "$0")/../lib/harness.sh"
yagi="$1"
dir="$2"
harness_setup
if [ ! -d "$dir" ]; then
  echo "conformance folder $dir not found" >&2
  exit 1
fi
shopt -s nullglob
for program in "$dir"/*.y; do
  name="$(basename "$program" .y)"
  base="$dir/$name"
  backend=console
  [ -f "$base.sim.json" ] && backend="sim:$base.sim.json"
  input=/dev/null
  [ -f "$base.stdin" ] && input="$base.stdin"
  expected_exit=0
  [ -f "$base.exit" ] && expected_exit="$(tr -d '[:space:]' <"$base.exit")"
  (cd "$dir" && timeout 120 "$yagi" run "$program" --choice first --print-state \
    --backend "$backend" --trace "$tmp/trace.jsonl" <"$input" >"$tmp/out" 2>"$tmp/err")
  status=$?
  problems=()
  [ "$status" -eq "$expected_exit" ] || problems+=("exit $status, expected $expected_exit")
  if [ -f "$base.expect" ]; then
    if [ "$(tr -d '[:space:]' <"$tmp/out")" != "$(tr -d '[:space:]' <"$base.expect")" ]; then
      problems+=("state differs: $(tr '\n' ' ' <"$tmp/out")")
    fi
  elif [ "$expected_exit" -eq 2 ] && [ -s "$tmp/out" ]; then
    problems+=("a static error must print no state")
  fi
  if [ -f "$base.signals" ]; then
    python3 -c '
import json, sys
for line in open(sys.argv[1]):
    entry = json.loads(line)
    if entry.get("signal") is not None:
        print(entry["signal"])
' "$tmp/trace.jsonl" >"$tmp/signals" 2>/dev/null
    if ! diff -q "$tmp/signals" "$base.signals" >/dev/null; then
      problems+=("signals differ: $(tr '\n' '|' <"$tmp/signals")")
    fi
  fi
  if [ "${#problems[@]}" -eq 0 ]; then
    passed=$((passed + 1))
    echo "ok   $name"
  else
    failed=$((failed + 1))
    echo "FAIL $name: ${problems[*]}"
    sed 's/^/     stderr: /' "$tmp/err" | head -5
  fi
done
harness_summary && [ "$passed" -gt 0 ]
