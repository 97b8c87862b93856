#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz, docs/reliability.md) and runs them.
#
#   scripts/fuzz.sh TARGET|all [SECONDS] [-- LIBFUZZER_OPTIONS...]
#
# TARGET is one of source, edits, jsonrpc, interpreter; `all` runs each in turn, SECONDS each
# (default 60). One process at a time (the machine is shared). Needs clang-14 and
# libclang-rt-14-dev (`apt-get install clang-14 libclang-rt-14-dev`); the normal build does not.
#
# Directories (all ignored by git):
#   build-fuzz/                     the instrumented build (CC=clang-14, -DYAGI_FUZZ=ON)
#   fuzz-out/seeds/TARGET/          seeds, made anew from samples/ and the test fixtures
#   fuzz-out/corpus/TARGET/         the corpus libFuzzer grows; kept from run to run
#   fuzz-out/crashes/TARGET/        crash-*, timeout-*, oom-* inputs found
#   fuzz-out/logs/TARGET-TIME.log   the run's output; its last lines are the final stats
# A crash is reproduced with `build-fuzz/tests/fuzz/fuzz_TARGET fuzz-out/crashes/TARGET/crash-…`
# and, once fixed, committed to tests/fixtures/fuzz-regressions/TARGET/ (run by CTest fuzz.*).
set -euo pipefail
cd "$(dirname "$0")/.."

targets=(source edits jsonrpc interpreter)
which="${1:-all}"
seconds="${2:-60}"
shift $(($# > 2 ? 2 : $#))
[ "${1:-}" = "--" ] && shift
extra=("$@")

case "$which" in
  all) run_targets=("${targets[@]}") ;;
  source | edits | jsonrpc | interpreter) run_targets=("$which") ;;
  *)
    echo "usage: scripts/fuzz.sh source|edits|jsonrpc|interpreter|all [SECONDS]" >&2
    exit 2
    ;;
esac

build="${YAGI_FUZZ_BUILD:-build-fuzz}"
out="${YAGI_FUZZ_OUT:-fuzz-out}"
for tool in clang-14 clang++-14; do
  command -v "$tool" >/dev/null || {
    echo "fuzz.sh: $tool not found (apt-get install clang-14 libclang-rt-14-dev)" >&2
    exit 2
  }
done

launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache
  -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
if [ ! -f "$build/CMakeCache.txt" ]; then
  CC=clang-14 CXX=clang++-14 cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DYAGI_FUZZ=ON -DYAGI_BENCHMARKS=OFF -DYAGI_GRAMMAR_TESTS=OFF "${launcher[@]}" >/dev/null
fi
cmake --build "$build" -j"${YAGI_FUZZ_JOBS:-2}" \
  --target "${run_targets[@]/#/fuzz_}" >/dev/null

# Seeds: every YAGI file (source, edits, interpreter); the protocol transcripts as framed
# client streams plus a few scripted sessions (jsonrpc; the input format is in
# tests/fuzz/jsonrpc_target.cpp).
make_seeds() {
  local target="$1" dir="$out/seeds/$1"
  rm -rf "$dir"
  mkdir -p "$dir"
  if [ "$target" = jsonrpc ]; then
    python3 - "$dir" tests/fixtures/lsp <<'EOF'
import json, os, random, sys
out, fixtures = sys.argv[1], sys.argv[2]
def frame(message):
    body = json.dumps(message, ensure_ascii=False).encode("utf-8")
    return b"Content-Length: %d\r\n\r\n" % len(body) + body
for name in sorted(os.listdir(fixtures)):
    if not name.endswith(".jsonl"):
        continue
    stream = b"\x00\x40"
    base = os.path.abspath(fixtures)
    for line in open(os.path.join(fixtures, name), encoding="utf-8"):
        line = line.strip()
        if not line or line.startswith("//"):
            continue
        entry = json.loads(line.replace("${FIXTURES}", base))
        if "send" in entry:
            stream += frame(entry["send"])
        if "send_raw" in entry:
            stream += entry["send_raw"].encode("utf-8")
    open(os.path.join(out, "transcript-" + name[:-6]), "wb").write(stream)
rng = random.Random(20261212)
for i in range(16):
    data = bytes([1]) + bytes(rng.randrange(256) for _ in range(200))
    open(os.path.join(out, "scripted-%02d" % i), "wb").write(data)
EOF
  else
    find samples tests/fixtures tree-sitter-yagi/test -type f \( -name '*.y' -o -name '*.yagi' \) \
      -print0 | while IFS= read -r -d '' file; do
      cp "$file" "$dir/$(printf '%s' "$file" | tr '/' '_')"
    done
  fi
}

for target in "${run_targets[@]}"; do
  make_seeds "$target"
  corpus="$out/corpus/$target"
  crashes="$out/crashes/$target"
  mkdir -p "$corpus" "$crashes" "$out/logs"
  log="$out/logs/$target-$(date -u +%Y%m%dT%H%M%SZ).log"
  options=(-max_total_time="$seconds" -timeout=30 -rss_limit_mb=4096 -print_final_stats=1
    -artifact_prefix="$crashes/")
  case "$target" in
    source | edits | interpreter) options+=(-dict=tests/fuzz/yagi.dict -max_len=4096) ;;
    jsonrpc) options+=(-max_len=16384 -close_fd_mask=2) ;;  # the server logs to stderr
  esac
  echo "fuzz.sh: $target for ${seconds}s, log $log"
  status=0
  "$build/tests/fuzz/fuzz_$target" "${options[@]}" "${extra[@]}" "$corpus" \
    "$out/seeds/$target" >"$log" 2>&1 || status=$?
  grep -E '^(#[0-9]+ +DONE|stat::number_of_executed_units|stat::peak_rss_mb|==[0-9]+==ERROR|SUMMARY|fuzz:)' \
    "$log" || true
  echo "fuzz.sh: $target: corpus $(find "$corpus" -type f | wc -l) files," \
    "crashes $(find "$crashes" -type f | wc -l) files, exit $status"
  [ "$status" -eq 0 ] || exit "$status"
done
