#!/usr/bin/env bash
# Builds bench_interpreter and yagi, generates the interpreter benchmark instances
# (bench/generate_instances.py), checks each with `yagi check`, benchmarks each several times
# (each time in a fresh process) and prints a table of the medians.
#
# Usage: bench/interpreter.sh [BUILD_DIR] [BENCH_INTERPRETER_OPTION...]
#   BUILD_DIR defaults to build/ at the top of the source tree; it is configured first if it
#   has no CMakeCache.txt. Options after it go to every bench_interpreter call and override
#   the defaults (--runs 3 --min-time 1), e.g. bench/interpreter.sh build --runs 10.
# Instances:
#   elevator online  N = 10, 50, 200 floors, K = N/2 calls
#   elevator search  N = 4..8 floors, K = 3 calls
#   blocks           N = 3, 4, ... blocks while the next one should finish in BENCH_LIMIT
#                    seconds per run: N+1 is run only if 10 x the run time of N fits (one
#                    more block has cost 4-11 x so far), and N <= BENCH_BLOCKS_MAX
# Environment: BENCH_REPEATS (default 3) processes per instance; BENCH_LIMIT (default 30);
#   BENCH_BLOCKS_MAX (default 12); BENCH_JOBS (default 2) for the build.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(dirname "$here")"
build="$root/build"
if [ $# -gt 0 ] && [ "${1#-}" = "$1" ]; then
  build="$1"
  shift
fi
repeats="${BENCH_REPEATS:-3}"
limit="${BENCH_LIMIT:-30}"
blocks_max="${BENCH_BLOCKS_MAX:-12}"

if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo
fi
# Only the benchmark, the checker and what they link.
cmake --build "$build" -j"${BENCH_JOBS:-2}" --target bench_interpreter yagi

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
bench="$build/bench/bench_interpreter"
yagi="$build/interpreter/yagi"

build_type="$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$build/CMakeCache.txt")"
echo "build: $build (${build_type:-no build type}); cores: $(nproc); repeats: $repeats;" \
  "bench_interpreter options: --runs 3 --min-time 1 $*"
echo "load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"

# run_instance NAME GENERATOR-ARGUMENT... -- BENCH-OPTION...: generate, check, benchmark
# $repeats times, each in a fresh process; the results go to $tmp/NAME.jsonl, one JSON object
# per process.
run_instance() {
  local name="$1"
  shift
  local generator=()
  while [ $# -gt 0 ] && [ "$1" != "--" ]; do
    generator+=("$1")
    shift
  done
  [ $# -gt 0 ] && shift
  local program="$tmp/$name.y"
  python3 "$here/generate_instances.py" "${generator[@]}" -o "$program"
  if ! "$yagi" check "$program" >"$tmp/$name.check" 2>&1; then
    cat "$tmp/$name.check" >&2
    echo "interpreter.sh: yagi check rejects $name" >&2
    exit 2
  fi
  local i
  for ((i = 1; i <= repeats; i++)); do
    "$bench" --runs 3 --min-time 1 "$@" --json "$program" | tr -d '\n' >>"$tmp/$name.jsonl"
    echo >>"$tmp/$name.jsonl"
  done
  echo "  $name done (load average $(cut -d' ' -f1-3 /proc/loadavg))" >&2
  echo "$name" >>"$tmp/order"
}

for n in 10 50 200; do
  run_instance "elevator-online-N$n-K$((n / 2))" elevator --floors "$n" --calls "$((n / 2))" \
    -- "$@"
done
for n in 4 5 6 7 8; do
  run_instance "elevator-search-N$n-K3" elevator --floors "$n" --calls 3 --search -- "$@"
done
for ((n = 3; n <= blocks_max; n++)); do
  run_instance "blocks-N$n" blocks --blocks "$n" -- --timeout "$((limit * 4))" "$@"
  # Median run time of this instance in seconds; go on only if 10 x that fits the limit.
  ms="$(python3 -c 'import json,sys,statistics
print(statistics.median(json.loads(l)["run_ms"]["median"] for l in open(sys.argv[1])))' \
    "$tmp/blocks-N$n.jsonl")"
  if ! python3 -c 'import sys; sys.exit(0 if float(sys.argv[1]) * 10 <= float(sys.argv[2]) * 1000 else 1)' \
    "$ms" "$limit"; then
    echo "  blocks: stopping after N = $n ($ms ms per run; N = $((n + 1)) would need about" \
      "10 x that, over ${limit} s)" >&2
    break
  fi
done
echo "load average at end: $(cut -d' ' -f1-3 /proc/loadavg)"

# The table: per instance, the median over the processes of each process's medians.
python3 - "$tmp" <<'EOF'
import json
import statistics
import sys

tmp = sys.argv[1]
names = open(f"{tmp}/order").read().split()
head = ["instance", "actions", "states", "run ms", "actions/s", "plan ms", "states/s",
        "best states/s", "bytes/state", "peak MB"]
rows = []
for name in names:
    results = [json.loads(line) for line in open(f"{tmp}/{name}.jsonl") if line.strip()]
    med = lambda f: statistics.median(f(r) for r in results)
    searched = results[0]["states"] > 0
    row = [
        name,
        str(results[0]["actions"]),
        str(results[0]["states"]) if searched else "-",
        f'{med(lambda r: r["run_ms"]["median"]):.3f}',
        # A search instance's actions/s would mostly measure its planning: see plan ms.
        f'{med(lambda r: r["actions_per_s"]["median"]):,.0f}' if not searched else "-",
        f'{med(lambda r: r["search_ms"]["median"]):.3f}' if searched else "-",
        f'{med(lambda r: r["states_per_s"]["median"]):,.0f}' if searched else "-",
        # The fastest run of all processes: less sensitive to other load on the machine.
        f'{max(r["states_per_s"]["max"] for r in results):,.0f}' if searched else "-",
        f'{med(lambda r: r["memory"]["bytes_per_state"]):,.0f}' if searched else "-",
        f'{med(lambda r: r["memory"]["peak_after_kb"]) / 1024:.1f}',
    ]
    rows.append(row)
    spread = [f'{r["actions_per_s"]["median"]:,.0f}' for r in results]
    if searched:
        spread = [f'{r["states_per_s"]["median"]:,.0f}' for r in results]
    print(f"{name}: per process {'states/s' if searched else 'actions/s'} " + ", ".join(spread)
          + f"; timed runs per process {', '.join(str(r['runs']) for r in results)}")
widths = [max(len(head[i]), *(len(r[i]) for r in rows)) for i in range(len(head))]
print()
print("| " + " | ".join(h.ljust(w) for h, w in zip(head, widths)) + " |")
print("|" + "|".join("-" * (w + 2) for w in widths) + "|")
for r in rows:
    print("| " + " | ".join(c.rjust(w) if i else c.ljust(w) for i, (c, w) in enumerate(zip(r, widths))) + " |")
EOF
