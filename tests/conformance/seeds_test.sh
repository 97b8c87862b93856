#!/usr/bin/env bash
# Reproducible seeds (spec 8.4): online pick/choose choose from a seeded generator, the seed
# is reported, and it can be set. Runs programs/seeds.y (whose picks depend on the seed)
#  1. twice with --seed 7 --choice random: identical state and signals, header names seed 7;
#  2. without --seed: the header reports the seed it drew; rerunning with that seed
#     reproduces the run;
#  3. with seeds 1..8: not all runs are alike (the program does depend on the seed).
# Usage: seeds_test.sh YAGI_BINARY [PROGRAM]
set -uo pipefail
. "$(dirname "$0")/../lib/harness.sh"
yagi="$1"
program="${2:-$(cd "$(dirname "$0")" && pwd)/programs/seeds.y}"
harness_setup
check() {   # check NAME CONDITION-RESULT(0/1) [DETAIL]
  if [ "$2" -eq 0 ]; then
    passed=$((passed + 1)); echo "ok   $1"
  else
    failed=$((failed + 1)); echo "FAIL $1${3:+: $3}"
  fi
}
# run TAG ARGS...: stdout (state) to TAG.out, signals on stderr to TAG.err
run() {
  local tag="$1"; shift
  timeout 60 "$yagi" run "$program" --backend console --print-state "$@" \
    </dev/null >"$tmp/$tag.out" 2>"$tmp/$tag.err"
  echo $? >"$tmp/$tag.rc"
}

run a --seed 7 --choice random
run b --seed 7 --choice random
check "seed 7 run exits 0" "$([ "$(cat "$tmp/a.rc")" = 0 ] && [ "$(cat "$tmp/b.rc")" = 0 ]; echo $?)" \
  "exit $(cat "$tmp/a.rc"), $(cat "$tmp/b.rc")"
check "seed 7 twice: same state" "$(cmp -s "$tmp/a.out" "$tmp/b.out"; echo $?)"
check "seed 7 twice: same signals" "$(cmp -s "$tmp/a.err" "$tmp/b.err"; echo $?)"
header="$(head -n 1 "$tmp/a.err")"
check "header reports seed 7" "$(grep -Eq '\(seed 7[,)]' <<<"$header"; echo $?)" "header: $header"
check "header reports choice random" "$(grep -q 'choice random' <<<"$header"; echo $?)" \
  "header: $header"

run c --choice random
drawn="$(head -n 1 "$tmp/c.err" | sed -nE 's/.*\(seed ([0-9]+)[,)].*/\1/p')"
check "header reports the drawn seed" "$([ -n "$drawn" ]; echo $?)" "header: $(head -n 1 "$tmp/c.err")"
if [ -n "$drawn" ]; then
  run d --seed "$drawn" --choice random
  check "rerun with the drawn seed $drawn: same state" "$(cmp -s "$tmp/c.out" "$tmp/d.out"; echo $?)"
  check "rerun with the drawn seed $drawn: same signals" \
    "$(tail -n +2 "$tmp/c.err" | cmp -s - <(tail -n +2 "$tmp/d.err"); echo $?)"
fi

for seed in 1 2 3 4 5 6 7 8; do
  run "s$seed" --seed "$seed" --choice random
done
distinct="$(for seed in 1 2 3 4 5 6 7 8; do md5sum <"$tmp/s$seed.out"; done | sort -u | wc -l)"
check "seeds 1..8 give different runs ($distinct distinct states)" "$([ "$distinct" -gt 1 ]; echo $?)"
check "seed 7 again: same state as before" "$(cmp -s "$tmp/a.out" "$tmp/s7.out"; echo $?)"

harness_summary
