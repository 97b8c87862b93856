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

# Fault tests of `yagi run --db` with a process robot that times out, answers garbage or dies,
# and runs stopped by SIGTERM, SIGINT (also while waiting for the robot) and SIGKILL: the
# database is left at the last completed action (tests/cli/faults_test.py).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME cli.faults COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/faults_test.py
  $<TARGET_FILE:yagi> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.faults PROPERTIES TIMEOUT 600 LABELS fault)

# Hostile strings (quotes, SQL, shell metacharacters, NUL, invalid UTF-8) through `yagi run`:
# stored, printed and compared exactly, never executed (tests/cli/hostile_strings_test.py).
add_test(NAME cli.hostile_strings
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/hostile_strings_test.py
    $<TARGET_FILE:yagi>)
set_tests_properties(cli.hostile_strings PROPERTIES LABELS fault)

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
add_subdirectory(common)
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
# docs/security.md's statements about processes, libraries and the network, checked against
# the binaries' imports and the sources.
add_test(NAME docs.security_audit
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs/security_audit_test.sh ${PROJECT_SOURCE_DIR}
    $<TARGET_FILE:yagi> $<TARGET_FILE:yagi-lsp> $<TARGET_FILE:yagi-lint> $<TARGET_FILE:yagi-fmt>)
add_subdirectory(lsp)
add_subdirectory(ros)
add_subdirectory(fuzz)
add_subdirectory(sanitizers)

# `yagi console`: scripted sessions on piped stdin, and the line editor on a pseudo terminal.
add_test(NAME cli.console COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/console_test.sh
  $<TARGET_FILE:yagi> ${PROJECT_SOURCE_DIR})

# The VS Code extension (editors/vscode). editors.vscode installs its locked npm dependencies,
# compiles it and runs its unit tests (the vscode API mocked); the others need that first
# (fixture vscode_npm) and share its out/ directory (lock editors_vscode_out):
#   editors.vscode.grammar       TextMate grammar tests (vscode-tmgrammar-test)
#   editors.vscode.lsp           the real yagi-lsp over stdio, driven by the extension's code
#   editors.vscode.lsp_commands  the server's run commands and code lenses (yagi.run, ...)
#   editors.vscode.vsix          npm run package, then the .vsix's contents
# Needs npm and the npm registry; without npm the tests are reported as skipped.
find_program(NPM npm)
set(YAGI_VSCODE_TESTS editors.vscode editors.vscode.grammar editors.vscode.lsp
  editors.vscode.lsp_commands editors.vscode.vsix)
if(NPM)
  set(vscode_dir ${PROJECT_SOURCE_DIR}/editors/vscode)
  add_test(NAME editors.vscode
    COMMAND sh -c "\"${NPM}\" ci --no-audit --no-fund && \"${NPM}\" run compile && \"${NPM}\" test"
    WORKING_DIRECTORY ${vscode_dir})
  set_tests_properties(editors.vscode PROPERTIES TIMEOUT 900 FIXTURES_SETUP vscode_npm)
  add_test(NAME editors.vscode.grammar COMMAND ${NPM} run test:grammar WORKING_DIRECTORY ${vscode_dir})
  add_test(NAME editors.vscode.lsp
    COMMAND ${CMAKE_COMMAND} -E env YAGI_LSP=$<TARGET_FILE:yagi-lsp> ${NPM} run test:integration
    WORKING_DIRECTORY ${vscode_dir})
  add_test(NAME editors.vscode.lsp_commands
    COMMAND ${CMAKE_COMMAND} -E env YAGI_LSP=$<TARGET_FILE:yagi-lsp> ${NPM} run test:integration-run
    WORKING_DIRECTORY ${vscode_dir})
  add_test(NAME editors.vscode.vsix
    COMMAND sh -c "\"${NPM}\" run package && \"${NPM}\" run test:package"
    WORKING_DIRECTORY ${vscode_dir})
  foreach(t ${YAGI_VSCODE_TESTS})
    set_tests_properties(${t} PROPERTIES RESOURCE_LOCK editors_vscode_out)
    if(NOT t STREQUAL "editors.vscode")
      set_tests_properties(${t} PROPERTIES FIXTURES_REQUIRED vscode_npm TIMEOUT 300)
    endif()
  endforeach()
else()
  message(STATUS "npm not found: the editors.vscode* tests (the VS Code extension) will be skipped")
  foreach(t ${YAGI_VSCODE_TESTS})
    add_test(NAME ${t}
      COMMAND sh -c "echo '${t} skipped: npm not found (install Node.js >= 20 with npm)'; exit 77")
    set_tests_properties(${t} PROPERTIES SKIP_RETURN_CODE 77)
  endforeach()
endif()

# Neovim with the shipped configuration (editors/neovim/yagi.lua), headless: diagnostics and
# a hover from yagi-lsp on a file with an error.
find_program(NVIM nvim)
if(NVIM)
  add_test(NAME editors.neovim
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/editors/neovim_test.sh ${NVIM} $<TARGET_FILE:yagi-lsp>
      ${PROJECT_SOURCE_DIR})
  set_tests_properties(editors.neovim PROPERTIES TIMEOUT 60)
else()
  message(STATUS "nvim not found: test editors.neovim will be skipped")
  add_test(NAME editors.neovim COMMAND sh -c "echo 'editors.neovim skipped: nvim not found'; exit 77")
  set_tests_properties(editors.neovim PROPERTIES SKIP_RETURN_CODE 77)
endif()
