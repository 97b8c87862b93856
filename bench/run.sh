#!/usr/bin/env bash
# Builds bench_parse, generates the benchmark program and runs the parse benchmark on it.
#
# Usage: bench/run.sh [BUILD_DIR] [BENCH_PARSE_OPTION...]
#   BUILD_DIR defaults to build/ at the top of the source tree; it is configured first if it
#   has no CMakeCache.txt. Options after it go to bench_parse and override the defaults
#   (--runs 20 --edits 200), e.g. bench/run.sh build --json.
# Environment: BENCH_LINES (default 10000) and BENCH_SEED (default 1) for the generator.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(dirname "$here")"
build="$root/build"
if [ $# -gt 0 ] && [ "${1#-}" = "$1" ]; then
  build="$1"
  shift
fi
lines="${BENCH_LINES:-10000}"
seed="${BENCH_SEED:-1}"

if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo
fi
# Only the benchmark and what it links: the rest of the tree need not build for this.
cmake --build "$build" -j"$(nproc)" --target bench_parse

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
program="$tmp/bench-$lines.y"
python3 "$here/generate_program.py" --lines "$lines" --seed "$seed" -o "$program"

build_type="$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$build/CMakeCache.txt")"
runtime="$(dpkg-query -W -f='${Version}' libtree-sitter0 2>/dev/null || echo unknown)"
echo "build: $build (${build_type:-no build type}); tree-sitter runtime: $runtime;" \
  "cores: $(nproc); generator: --lines $lines --seed $seed"
# bench_parse refuses (exit 2) if the generated program has a syntax error.
"$build/bench/bench_parse" --runs 20 --edits 200 "$@" "$program"
