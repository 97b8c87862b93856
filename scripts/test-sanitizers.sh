#!/usr/bin/env bash
# The test suite under AddressSanitizer, UndefinedBehaviorSanitizer and LeakSanitizer: the
# CMake preset `asan` (CMakePresets.json) builds everything into build-asan/, and CTest runs
# with the preset's sanitizer options (any report fails its test) and exclusions. What is
# excluded and why: docs/reliability.md, "Sanitizers". Extra arguments go to ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
start=$SECONDS
cmake --preset asan "${launcher[@]}"
cmake --build --preset asan -j"$(nproc)"
built=$SECONDS
ctest --preset asan -j"$(nproc)" "$@"
echo "test-sanitizers: built in $((built - start)) s, tested in $((SECONDS - built)) s"
