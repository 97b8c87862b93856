file(GLOB YAGI_UNIT_TEST_SOURCES CONFIGURE_DEPENDS unit/*.cpp)
add_executable(yagi_unit_tests ${YAGI_UNIT_TEST_SOURCES})
target_link_libraries(yagi_unit_tests PRIVATE yagi_core doctest::doctest yagi_warnings)
target_compile_definitions(yagi_unit_tests PRIVATE YAGI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
doctest_discover_tests(yagi_unit_tests)

# Interpreter tests: their own executable, so runtime work never blocks the core's tests.
file(GLOB YAGI_RUNTIME_TEST_SOURCES CONFIGURE_DEPENDS runtime/*.cpp)
if(YAGI_RUNTIME_TEST_SOURCES)
  add_executable(yagi_runtime_tests unit/main.cpp ${YAGI_RUNTIME_TEST_SOURCES})
  target_link_libraries(yagi_runtime_tests PRIVATE yagi_runtime yagi_core doctest::doctest
    yagi_warnings)
  target_compile_definitions(yagi_runtime_tests PRIVATE YAGI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  doctest_discover_tests(yagi_runtime_tests TEST_PREFIX "runtime.")
endif()

if(YAGI_GRAMMAR_TESTS)
  add_test(NAME grammar.corpus_and_highlight
    COMMAND ${PROJECT_SOURCE_DIR}/scripts/tree-sitter-cli.sh test
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/tree-sitter-yagi)
  add_test(NAME grammar.parser_is_current
    COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-parser-current.sh)
endif()

add_test(NAME cli.check COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_cli_test.sh
  $<TARGET_FILE:yagi> ${PROJECT_SOURCE_DIR})

# System-interface backend and store tests: the private backend headers, the SQLite C API (the
# store tests inspect the file the way a user would), and the example plug-in built first so
# the plug-in test can load it.
if(TARGET yagi_runtime_tests)
  find_package(SQLite3 REQUIRED)
  target_include_directories(yagi_runtime_tests PRIVATE ${PROJECT_SOURCE_DIR}/interpreter/src)
  target_link_libraries(yagi_runtime_tests PRIVATE SQLite::SQLite3)
  target_compile_definitions(yagi_runtime_tests PRIVATE
    YAGI_EXAMPLE_PLUGIN="$<TARGET_FILE:yagi_example_plugin>")
  add_dependencies(yagi_runtime_tests yagi_example_plugin)
  # The ROS plug-in's mapping (ros_mapping_test.cpp) is validated without ROS.
  target_link_libraries(yagi_runtime_tests PRIVATE yagi_ros_mapping)
endif()

# The shared conformance programs (shared/conformance beside the checkout), run end to end.
add_test(NAME conformance.shared
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/conformance/run_conformance.sh $<TARGET_FILE:yagi>
    ${PROJECT_SOURCE_DIR}/../shared/conformance)
add_subdirectory(linter)
add_subdirectory(formatter)

# The sample programs, each run the way its header says (with its sim scenario), checked.
add_test(NAME samples.run
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/samples/run_samples.sh $<TARGET_FILE:yagi>
    ${PROJECT_SOURCE_DIR})

# Our own conformance programs (same format as shared/conformance), and reproducible seeds.
add_test(NAME conformance.own
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/conformance/run_conformance.sh $<TARGET_FILE:yagi>
    ${CMAKE_CURRENT_SOURCE_DIR}/conformance/programs)
add_test(NAME conformance.seeds
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/conformance/seeds_test.sh $<TARGET_FILE:yagi>)

# Every ```yagi block of docs/language-tour.md runs with the exit status the tour says.
add_test(NAME docs.language_tour
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs/language_tour_test.sh $<TARGET_FILE:yagi>
    ${PROJECT_SOURCE_DIR})
add_subdirectory(lsp)
add_subdirectory(ros)

# `yagi console`: scripted sessions on piped stdin, and the line editor on a pseudo terminal.
add_test(NAME cli.console COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/console_test.sh
  $<TARGET_FILE:yagi> ${PROJECT_SOURCE_DIR})

# The VS Code extension (editors/vscode): install its locked npm dependencies, compile it and
# run its unit tests (grammar, language configuration, .y detection, server path). Needs npm
# and the npm registry; without npm the test is reported as skipped.
find_program(NPM npm)
if(NPM)
  add_test(NAME editors.vscode
    COMMAND sh -c "\"${NPM}\" ci --no-audit --no-fund && \"${NPM}\" run compile && \"${NPM}\" test"
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/editors/vscode)
  set_tests_properties(editors.vscode PROPERTIES TIMEOUT 900)
else()
  message(STATUS "npm not found: test editors.vscode (the VS Code extension) will be skipped")
  add_test(NAME editors.vscode
    COMMAND sh -c "echo 'editors.vscode skipped: npm not found (install Node.js >= 20 with npm)'; exit 77")
  set_tests_properties(editors.vscode PROPERTIES SKIP_RETURN_CODE 77)
endif()
