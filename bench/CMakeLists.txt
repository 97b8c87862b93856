# Benchmarks. Run them all with bench/run.sh; see docs/benchmarks.md for recorded numbers.

# Full-parse throughput and incremental-reparse latency of the YAGI tree-sitter parser.
add_executable(bench_parse parse_bench.cpp)
target_link_libraries(bench_parse PRIVATE yagi_core yagi_warnings)
