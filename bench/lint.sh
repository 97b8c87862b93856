#!/usr/bin/env bash
# Builds bench_lint, generates the benchmark program and times linting it next to parsing it.
#
# Usage: bench/lint.sh [BUILD_DIR] [BENCH_LINT_OPTION...]
#   BUILD_DIR defaults to build/ at the top of the source tree (configured if needed).
#   Options after it go to bench_lint (default --runs 5), e.g. bench/lint.sh build --json.
# Environment: BENCH_LINES (default 100000) and BENCH_SEED (default 1) for the generator.
set -euo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/common.sh"

bench_build_dir "$@"
shift "$bench_shift"
bench_build bench_lint
bench_generate_program "${BENCH_LINES:-100000}" "${BENCH_SEED:-1}"
bench_header
"$build/bench/bench_lint" --runs 5 "$@" "$program"
