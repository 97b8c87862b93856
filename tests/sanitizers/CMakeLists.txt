# Only in a sanitizer build (the `asan` and `tsan` presets): a program with deliberate bugs
# shows that a sanitizer report makes a test fail under the preset's options.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*address")
  set(YAGI_SANITIZER_BUILD asan)
elseif(CMAKE_CXX_FLAGS MATCHES "-fsanitize=thread")
  set(YAGI_SANITIZER_BUILD tsan)
endif()
if(YAGI_SANITIZER_BUILD)
  find_package(Threads REQUIRED)
  add_executable(yagi_sanitizer_canary canary.cpp)
  target_link_libraries(yagi_sanitizer_canary PRIVATE Threads::Threads yagi_warnings)
  add_test(NAME sanitizers.canary COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/canary_test.sh
    $<TARGET_FILE:yagi_sanitizer_canary> ${YAGI_SANITIZER_BUILD})
endif()
