#!/usr/bin/env bash
# Builds bench_format, generates the benchmark program and formats it (docs/benchmarks.md,
# "Formatting (bench/format)").
#
# Usage: bench/format.sh [BUILD_DIR] [BENCH_FORMAT_OPTION...]
#   BUILD_DIR defaults to build/ at the top of the source tree; it is configured first if it
#   has no CMakeCache.txt. Options after it go to bench_format (default --runs 5).
# Environment: BENCH_LINES (default 100000) and BENCH_SEED (default 1) for the generator.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(dirname "$here")"
build="$root/build"
if [ $# -gt 0 ] && [ "${1#-}" = "$1" ]; then
  build="$1"
  shift
fi
lines="${BENCH_LINES:-100000}"
seed="${BENCH_SEED:-1}"

if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo
fi
cmake --build "$build" -j"$(nproc)" --target bench_format

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
program="$tmp/bench-$lines.y"
python3 "$here/generate_program.py" --lines "$lines" --seed "$seed" -o "$program"

build_type="$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$build/CMakeCache.txt")"
runtime="$(dpkg-query -W -f='${Version}' libtree-sitter0 2>/dev/null || echo unknown)"
echo "build: $build (${build_type:-no build type}); tree-sitter runtime: $runtime;" \
  "cores: $(nproc); generator: --lines $lines --seed $seed"
# bench_format refuses input with syntax errors (exit 2) and a formatter that fails (exit 3).
if [ $# -eq 0 ]; then set -- --runs 5; fi
"$build/bench/bench_format" "$@" "$program"
