file(GLOB YAGI_UNIT_TEST_SOURCES CONFIGURE_DEPENDS unit/*.cpp)
add_executable(yagi_unit_tests ${YAGI_UNIT_TEST_SOURCES})
target_link_libraries(yagi_unit_tests PRIVATE yagi_core doctest::doctest yagi_warnings)
target_compile_definitions(yagi_unit_tests PRIVATE YAGI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
doctest_discover_tests(yagi_unit_tests)

if(YAGI_GRAMMAR_TESTS)
  add_test(NAME grammar.corpus_and_highlight
    COMMAND ${PROJECT_SOURCE_DIR}/scripts/tree-sitter-cli.sh test
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/tree-sitter-yagi)
  add_test(NAME grammar.parser_is_current
    COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-parser-current.sh)
endif()
