# Fuzz targets (docs/reliability.md). Each target is a plain function (targets.hpp, one file
# per target) that the normal build runs over the committed crash regressions
# (tests/fixtures/fuzz-regressions/TARGET/) and the seeds (every .y file of the repository) as
# the CTest tests fuzz.*; with -DYAGI_FUZZ=ON (clang) each also gets a libFuzzer binary
# fuzz_TARGET (entry.cpp). scripts/fuzz.sh builds and runs those.

add_library(yagi_fuzz_targets STATIC support.cpp source_target.cpp edits_target.cpp
  jsonrpc_target.cpp interpreter_target.cpp)
target_include_directories(yagi_fuzz_targets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${PROJECT_SOURCE_DIR}/interpreter/src/runtime/backends)
target_link_libraries(yagi_fuzz_targets PUBLIC yagi_lsp_server yagi_runtime yagi_lint yagi_format
  yagi_core yagi_test_common PRIVATE yagi_warnings)

# The repository walk and file reading are the formatter tests' (tests/formatter/test_support).
add_executable(yagi_fuzz_regressions ${PROJECT_SOURCE_DIR}/tests/unit/main.cpp
  regressions_test.cpp ${PROJECT_SOURCE_DIR}/tests/formatter/test_support.cpp)
target_include_directories(yagi_fuzz_regressions PRIVATE ${PROJECT_SOURCE_DIR}/tests/formatter)
target_link_libraries(yagi_fuzz_regressions PRIVATE yagi_fuzz_targets doctest::doctest
  yagi_warnings)
target_compile_definitions(yagi_fuzz_regressions PRIVATE YAGI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
doctest_discover_tests(yagi_fuzz_regressions TEST_PREFIX "fuzz.")

if(YAGI_FUZZ)
  foreach(target source edits jsonrpc interpreter)
    add_executable(fuzz_${target} entry.cpp)
    target_compile_definitions(fuzz_${target} PRIVATE YAGI_FUZZ_TARGET=run_${target})
    target_link_libraries(fuzz_${target} PRIVATE yagi_fuzz_targets yagi_warnings)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
