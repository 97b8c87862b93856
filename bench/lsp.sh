#!/usr/bin/env bash
# Builds yagi-lsp, generates the benchmark program and times the server with a scripted client
# (bench/lsp_client.py): didChange -> publishDiagnostics, hover, definition, completion,
# formatting, and the server's peak memory.
#
# Usage: bench/lsp.sh [BUILD_DIR] [LSP_CLIENT_OPTION...]   (e.g. bench/lsp.sh build --runs 100)
# Environment: BENCH_LINES (default 10000) and BENCH_SEED (default 1) for the generator.
set -euo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/common.sh"

bench_build_dir "$@"
shift "$bench_shift"
bench_build yagi-lsp
bench_generate_program "${BENCH_LINES:-10000}" "${BENCH_SEED:-1}"
bench_header
python3 "$here/lsp_client.py" "$build/lsp/yagi-lsp" "$program" "$@"
