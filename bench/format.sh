#!/usr/bin/env bash
# Builds bench_format, generates the benchmark program and formats it (docs/benchmarks.md,
# "Formatting (bench/format)").
#
# Usage: bench/format.sh [BUILD_DIR] [BENCH_FORMAT_OPTION...]
#   BUILD_DIR defaults to build/ at the top of the source tree; it is configured first if it
#   has no CMakeCache.txt. Options after it go to bench_format (default --runs 5).
# Environment: BENCH_LINES (default 100000) and BENCH_SEED (default 1) for the generator.
set -euo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/common.sh"

bench_build_dir "$@"
shift "$bench_shift"
bench_build bench_format
bench_generate_program "${BENCH_LINES:-100000}" "${BENCH_SEED:-1}"
bench_header
# bench_format refuses input with syntax errors (exit 2) and a formatter that fails (exit 3).
if [ $# -eq 0 ]; then set -- --runs 5; fi
"$build/bench/bench_format" "$@" "$program"
