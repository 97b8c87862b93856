# Formatter tests: doctest units, golden fixtures (tests/fixtures/format), idempotence and
# preservation over every YAGI file in the repository, and the yagi-fmt command end to end.
file(GLOB YAGI_FORMAT_TEST_SOURCES CONFIGURE_DEPENDS *.cpp)
add_executable(yagi_format_tests ${YAGI_FORMAT_TEST_SOURCES})
target_link_libraries(yagi_format_tests PRIVATE yagi_format yagi_core yagi_test_common doctest::doctest
  yagi_warnings)
# The safety-check and writer tests reach into the library's private headers.
target_include_directories(yagi_format_tests PRIVATE ${PROJECT_SOURCE_DIR}/formatter/src)
target_compile_definitions(yagi_format_tests PRIVATE YAGI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
doctest_discover_tests(yagi_format_tests TEST_PREFIX "format.")

add_test(NAME format.cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fmt_cli_test.sh
  $<TARGET_FILE:yagi-fmt> ${PROJECT_SOURCE_DIR})
