#!/usr/bin/env bash
# Runs every sample program under samples/ the way its header comment says, and checks it.
#
# A sample's header (the comment block at the top of the file) gives its exact run commands
# from the repository root, each in backquotes: `yagi run samples/... [options]`. Every such
# command is run here with `--seed 1 --print-state --trace FILE` added, stdin from
# /dev/null, in the source directory, and must exit 0 within two minutes. Then:
#   * samples/.../NAME.expect, when present: the printed output (the program's own output
#     and the final state) must equal it, ignoring whitespace;
#   * the checks below (check_sample) test the final state and the signals of the trace.
# A scenario samples/.../NAME.sim.json must be used by one of the header's commands.
# Files that are only included by other samples carry the line `// sample: include-only`
# in their header and are skipped. Commands with `--backend ros:` need a ROS master and a
# robot node: tests/ros/ros_e2e_test.sh runs them, so they are skipped here.
#
# Usage: run_samples.sh YAGI_BINARY SOURCE_DIR
set -uo pipefail
. "$(dirname "$0")/../lib/harness.sh"
yagi="$1"
src="$2"
harness_setup
if [ ! -d "$src/samples" ]; then
  echo "no samples folder in $src" >&2
  exit 1
fi
cd "$src" || exit 1

# The header comment: the leading lines that are comments (blank lines between them end it
# only when a declaration follows, so read until the first line that is neither).
header() { awk '/^[[:space:]]*\/\// { print; next } /^[[:space:]]*$/ { next } { exit }' "$1"; }

# Signals of the trace, one per line.
signals() {
  python3 -c '
import json, sys
for line in open(sys.argv[1]):
    entry = json.loads(line)
    if entry.get("signal") is not None:
        print(entry["signal"])
' "$tmp/trace.jsonl" 2>/dev/null
}

count() { grep -o -- "$1" <<<"$2" | wc -l; }   # occurrences of regex $1 in text $2

# check_sample SAMPLE COMMAND: prints one line per problem.
check_sample() {
  local sample="$1" command="$2" out sigs
  out="$(cat "$tmp/out")"
  sigs="$(signals)"
  case "$sample" in
    samples/hello.y)
      [ "$sigs" = "say Hello, world!" ] || echo "signals: $sigs"
      ;;
    samples/blocks/blocks.y)
      # The shortest plan for the whole goal, in the planner's fixed order.
      [ "$sigs" = "$(printf '%s\n' 'move C from A to table' 'move D from B to table' \
        'move B from table to C' 'move A from table to B')" ] || echo "plan: $(tr '\n' '|' <<<"$sigs")"
      ;;
    samples/elevator/elevator.y)
      grep -q '^door open$' <<<"$(tail -n 1 <<<"$sigs")" || echo "does not end with the door open"
      for floor in 2 3 6; do
        grep -qx "button $floor off" <<<"$sigs" || echo "floor $floor not served"
      done
      if [[ "$command" == *sim:* ]]; then
        # The scenario's passengers call floors 5 and 1 while the car runs.
        for floor in 5 1; do
          grep -qx "button $floor off" <<<"$sigs" || echo "event call on floor $floor not served"
        done
      fi
      ;;
    samples/elevator/elevator_search.y)
      [ "$(wc -l <<<"$sigs")" -eq 12 ] || echo "plan has $(wc -l <<<"$sigs") actions, not 12"
      [ "$(head -n 1 <<<"$sigs")" = "button 3 off" ] || echo "plan does not serve floor 3 first"
      ;;
    samples/rcll/exploration.y)
      grep -qF 'explored = {<"M1">, <"M12">, <"M7">, <"R1">};' <<<"$out" \
        || echo "not every announced machine explored"
      grep -qF 'phase = {<"EXPLORATION">};' <<<"$out" || echo "phase is not EXPLORATION"
      # R1 is unreachable and one light is misread: two machines reported, one per code.
      local types
      types="$(grep '^machine_types = ' <<<"$out")"
      [ "$(count '<"' "$types")" -eq 2 ] || echo "reported types: $types"
      grep -qF '"T1">' <<<"$types" && grep -qF '"T5">' <<<"$types" || echo "reported types: $types"
      [ "$(count '^skill-exec-wait ppgoto' "$sigs")" -eq 4 ] || echo "not four drives"
      [ "$(count '^refbox-send MachineReport' "$sigs")" -eq 2 ] || echo "not two reports"
      ;;
    samples/ros/delivery.y)
      grep -qF 'delivered = {<"coffee", "office">, <"tea", "lab">};' <<<"$out" ||
        echo "not both orders delivered"
      grep -qF 'at = {<"dock">};' <<<"$out" || echo "not back at the dock"
      [ "$(tail -n 1 <<<"$sigs")" = dock ] || echo "does not end docking"
      ;;
    samples/rcll/production.y)
      grep -qF 'phase = {<"POST_GAME">};' <<<"$out" || echo "phase did not end"
      grep -qF 'holding = {};' <<<"$out" || echo "the robot still holds a puck"
      [ "$(count '"Del1">' "$(grep '^is_at = ' <<<"$out")")" -eq 3 ] || echo "not three pucks delivered"
      [ "$(count '"P3">' "$(grep '^puck_state = ' <<<"$out")")" -eq 3 ] || echo "not three P3 products"
      [ "$(count '^skill-exec-wait deliver' "$sigs")" -eq 3 ] || echo "not three deliveries"
      ;;
  esac
}

mapfile -t programs < <(find samples -name '*.y' | sort)
for sample in "${programs[@]}"; do
  if header "$sample" | grep -q '^// sample: include-only'; then
    echo "skip $sample (include-only)"
    continue
  fi
  base="${sample%.y}"
  mapfile -t commands < <(header "$sample" | grep -o '`yagi run [^`]*`' | tr -d '`')
  if [ "${#commands[@]}" -eq 0 ]; then
    failed=$((failed + 1))
    echo "FAIL $sample: the header gives no \`yagi run ...\` command"
    continue
  fi
  if [ -f "$base.sim.json" ] && ! printf '%s\n' "${commands[@]}" | grep -qF "sim:$base.sim.json"; then
    failed=$((failed + 1))
    echo "FAIL $sample: no header command uses $base.sim.json"
  fi
  for command in "${commands[@]}"; do
    if [[ "$command" == *"--backend ros:"* ]]; then
      echo "skip $command (ROS: tests/ros/ros_e2e_test.sh)"
      continue
    fi
    read -ra words <<<"$command"
    problems=()
    if [ "${words[2]:-}" != "$sample" ]; then
      problems+=("the command runs ${words[2]:-nothing}, not $sample")
    else
      rm -f "$tmp/trace.jsonl"
      timeout 120 "$yagi" run "${words[@]:2}" --seed 1 --print-state --trace "$tmp/trace.jsonl" \
        </dev/null >"$tmp/out" 2>"$tmp/err"
      status=$?
      [ "$status" -eq 0 ] || problems+=("exit $status")
      if [ -f "$base.expect" ] &&
        [ "$(tr -d '[:space:]' <"$tmp/out")" != "$(tr -d '[:space:]' <"$base.expect")" ]; then
        problems+=("output differs from $base.expect: $(tr '\n' ' ' <"$tmp/out" | cut -c1-400)")
      fi
      while IFS= read -r problem; do
        [ -n "$problem" ] && problems+=("$problem")
      done < <(check_sample "$sample" "$command")
    fi
    if [ "${#problems[@]}" -eq 0 ]; then
      passed=$((passed + 1))
      echo "ok   $command"
    else
      failed=$((failed + 1))
      echo "FAIL $command: $(printf '%s; ' "${problems[@]}")"
      sed 's/^/     stderr: /' "$tmp/err" | tail -5
    fi
  done
done
harness_summary && [ "$passed" -gt 0 ]
