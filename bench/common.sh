# Shared by the benchmark scripts (sourced, not run): where the tree and the build folder are,
# building one benchmark target, generating the benchmark program, and the header line.
#
#   . "$(dirname "${BASH_SOURCE[0]}")/common.sh"
#   bench_build_dir "$@"; shift "$bench_shift"   # BUILD_DIR, if the first argument is one
#   bench_build TARGET...                         # configure if needed, build only these
#   bench_generate_program LINES SEED             # sets $program (a temp file, removed at exit)
#   bench_header                                  # build type, runtime, cores, generator

here="$(cd "$(dirname "${BASH_SOURCE[1]}")" && pwd)"
root="$(dirname "$here")"

bench_build_dir() {
  build="$root/build"
  bench_shift=0
  if [ $# -gt 0 ] && [ "${1#-}" = "$1" ]; then
    build="$1"
    bench_shift=1
  fi
}

bench_build() {
  if [ ! -f "$build/CMakeCache.txt" ]; then
    cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo
  fi
  # Only the benchmark and what it links: the rest of the tree need not build for this.
  cmake --build "$build" -j"${BENCH_JOBS:-$(nproc)}" --target "$@"
}

bench_generate_program() {
  bench_lines="$1"
  bench_seed="$2"
  bench_tmp="$(mktemp -d)"
  trap 'rm -rf "$bench_tmp"' EXIT
  program="$bench_tmp/bench-$bench_lines.y"
  python3 "$here/generate_program.py" --lines "$bench_lines" --seed "$bench_seed" -o "$program"
}

bench_header() {
  local build_type runtime
  build_type="$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$build/CMakeCache.txt")"
  runtime="$(dpkg-query -W -f='${Version}' libtree-sitter0 2>/dev/null || echo unknown)"
  echo "build: $build (${build_type:-no build type}); tree-sitter runtime: $runtime;" \
    "cores: $(nproc); generator: --lines $bench_lines --seed $bench_seed"
}
