#!/usr/bin/env bash
# Builds bench_lint, generates the benchmark program and times linting it next to parsing it.
#
# Usage: bench/lint.sh [BUILD_DIR] [BENCH_LINT_OPTION...]
#   BUILD_DIR defaults to build/ at the top of the source tree (configured if needed).
#   Options after it go to bench_lint (default --runs 5), e.g. bench/lint.sh build --json.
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
cmake --build "$build" -j"$(nproc)" --target bench_lint

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
program="$tmp/bench-$lines.y"
python3 "$here/generate_program.py" --lines "$lines" --seed "$seed" -o "$program"

build_type="$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$build/CMakeCache.txt")"
echo "build: $build (${build_type:-no build type}); cores: $(nproc);" \
  "generator: --lines $lines --seed $seed"
"$build/bench/bench_lint" --runs 5 "$@" "$program"
