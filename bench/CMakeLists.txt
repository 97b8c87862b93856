# Benchmarks. Run them all with bench/run.sh; see docs/benchmarks.md for recorded numbers.

# Full-parse throughput and incremental-reparse latency of the YAGI tree-sitter parser.
add_executable(bench_parse parse_bench.cpp)
target_link_libraries(bench_parse PRIVATE yagi_core yagi_warnings)

# Linting throughput next to parse time (bench/lint.sh; docs/benchmarks.md, "Linting").
add_executable(bench_lint lint_bench.cpp)
target_link_libraries(bench_lint PRIVATE yagi_lint yagi_core yagi_warnings)

# Formatting throughput of yagi-fmt, against parse time (bench/format.sh).
add_executable(bench_format format_bench.cpp)
target_include_directories(bench_format PRIVATE ${PROJECT_SOURCE_DIR}/formatter/src)
target_link_libraries(bench_format PRIVATE yagi_format yagi_core yagi_warnings)

# Interpreter throughput: online actions/s, search states/s and memory per state
# (bench/interpreter.sh; docs/benchmarks.md, "Interpreter").
add_executable(bench_interpreter interpreter_bench.cpp)
target_link_libraries(bench_interpreter PRIVATE yagi_runtime yagi_core yagi_warnings)
