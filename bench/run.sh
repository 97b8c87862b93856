#!/usr/bin/env bash
# Builds bench_parse, generates the benchmark program and runs the parse benchmark on it.
#
# Usage: bench/run.sh [BUILD_DIR] [BENCH_PARSE_OPTION...]
#   BUILD_DIR defaults to build/ at the top of the source tree; it is configured first if it
#   has no CMakeCache.txt. Options after it go to bench_parse and override the defaults
#   (--runs 20 --edits 200), e.g. bench/run.sh build --json.
# Environment: BENCH_LINES (default 10000) and BENCH_SEED (default 1) for the generator.
set -euo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/common.sh"

bench_build_dir "$@"
shift "$bench_shift"
bench_build bench_parse
bench_generate_program "${BENCH_LINES:-10000}" "${BENCH_SEED:-1}"
bench_header
# bench_parse refuses (exit 2) if the generated program has a syntax error.
"$build/bench/bench_parse" --runs 20 --edits 200 "$@" "$program"
