cmake_minimum_required(VERSION 3.25)
project(yagi VERSION 0.1.0 DESCRIPTION "YAGI language toolchain" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(YAGI_WERROR "Treat compiler warnings as errors" ON)
option(YAGI_GRAMMAR_TESTS "Run the tree-sitter CLI corpus/highlight tests and the parser-is-current check from CTest" ON)
option(YAGI_BENCHMARKS "Build the benchmarks under bench/" ON)
# libFuzzer targets (tests/fuzz, docs/reliability.md): needs clang (CC=clang-14 CXX=clang++-14)
# and its own build directory; every library is built with coverage instrumentation, AddressSanitizer
# and UndefinedBehaviorSanitizer. scripts/fuzz.sh configures, builds and runs it.
option(YAGI_FUZZ "Build the libFuzzer targets under tests/fuzz (clang only)" OFF)
if(YAGI_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "YAGI_FUZZ needs clang (configure with CC=clang-14 CXX=clang++-14)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings for our own C++ code (the generated parser is C and gets its own, milder set).
add_library(yagi_warnings INTERFACE)
target_compile_options(yagi_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion $<$<BOOL:${YAGI_WERROR}>:-Werror>)

find_package(PkgConfig REQUIRED)
pkg_check_modules(TREE_SITTER REQUIRED IMPORTED_TARGET tree-sitter)
find_package(doctest REQUIRED)

enable_testing()
include(doctest)

add_subdirectory(tree-sitter-yagi)
add_subdirectory(interpreter)
add_subdirectory(formatter)
add_subdirectory(linter)
add_subdirectory(lsp)
add_subdirectory(tests)
if(YAGI_BENCHMARKS)
  add_subdirectory(bench)
endif()
