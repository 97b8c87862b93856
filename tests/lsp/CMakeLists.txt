# yagi-lsp's tests: doctest units for the protocol layer and the server layer, and the
# protocol transcripts (tests/fixtures/lsp/*.jsonl) run against the real binary over stdio.

file(GLOB YAGI_LSP_TEST_SOURCES CONFIGURE_DEPENDS *.cpp)
add_executable(yagi_lsp_tests ${PROJECT_SOURCE_DIR}/tests/unit/main.cpp ${YAGI_LSP_TEST_SOURCES})
target_link_libraries(yagi_lsp_tests PRIVATE yagi_lsp_server doctest::doctest yagi_warnings)
target_compile_definitions(yagi_lsp_tests PRIVATE YAGI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
doctest_discover_tests(yagi_lsp_tests TEST_PREFIX "lsp.")

find_package(Python3 REQUIRED COMPONENTS Interpreter)
file(GLOB YAGI_LSP_TRANSCRIPTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/fixtures/lsp/*.jsonl)
foreach(transcript ${YAGI_LSP_TRANSCRIPTS})
  get_filename_component(name ${transcript} NAME_WE)
  add_test(NAME lsp.transcript.${name}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_transcripts.py
      $<TARGET_FILE:yagi-lsp> ${transcript})
endforeach()
add_test(NAME lsp.check_mode COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_mode_test.sh
  $<TARGET_FILE:yagi-lsp> ${PROJECT_SOURCE_DIR})

# Fault test: 1,000 rapid edits with hovers, completions and cancellations, 10,000 syntax
# errors, a 10 MB document, a client that disconnects mid-request (tests/lsp/storm_test.py).
# A sanitizer build's shadow memory makes the memory limits meaningless: they are off there
# (the numbers are still printed).
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=")
  set(YAGI_STORM_MEMORY --memory-limit-mb 0)
else()
  set(YAGI_STORM_MEMORY --memory-limit-mb 50 --errors-limit-mb 100)
endif()
add_test(NAME lsp.storm
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/storm_test.py
    $<TARGET_FILE:yagi-lsp> ${PROJECT_SOURCE_DIR} ${YAGI_STORM_MEMORY})
set_tests_properties(lsp.storm PROPERTIES TIMEOUT 900 LABELS fault)
