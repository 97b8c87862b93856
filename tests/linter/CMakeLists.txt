# yagi-lint's tests: the doctest units (fixtures, fixes, suppressions, configuration, docs),
# the CLI scripts (formats, exit codes, SARIF, fixes on disk, .gitignore) and the real
# pre-commit run.

file(GLOB YAGI_LINT_TEST_SOURCES CONFIGURE_DEPENDS *.cpp)
add_executable(yagi_lint_tests ${PROJECT_SOURCE_DIR}/tests/unit/main.cpp ${YAGI_LINT_TEST_SOURCES})
target_include_directories(yagi_lint_tests PRIVATE ${PROJECT_SOURCE_DIR}/linter/src)
target_link_libraries(yagi_lint_tests PRIVATE yagi_lint yagi_core doctest::doctest yagi_warnings)
target_compile_definitions(yagi_lint_tests PRIVATE YAGI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
doctest_discover_tests(yagi_lint_tests TEST_PREFIX "lint.")

add_test(NAME lint.cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh
  $<TARGET_FILE:yagi-lint> ${PROJECT_SOURCE_DIR} $<TARGET_FILE:yagi>)
add_test(NAME lint.pre_commit COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pre_commit_test.sh
  $<TARGET_FILE:yagi-lint> ${PROJECT_SOURCE_DIR})
