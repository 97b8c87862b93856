// is_incomplete_input: when the console reads another line before it checks an input.

#include <doctest/doctest.h>

#include "yagi/syntax/incomplete_input.hpp"

using yagi::syntax::is_incomplete_input;

TEST_CASE("incomplete input: complete texts need no more lines") {
  CHECK_FALSE(is_incomplete_input(""));
  CHECK_FALSE(is_incomplete_input("\n  // just a comment\n"));
  CHECK_FALSE(is_incomplete_input("fluent f[String];"));
  CHECK_FALSE(is_incomplete_input("f;"));
  CHECK_FALSE(is_incomplete_input("proc p() f; end proc\n"));
  CHECK_FALSE(is_incomplete_input("if true then f; end if // done\n"));
}

TEST_CASE("incomplete input: an open construct waits for its end") {
  CHECK(is_incomplete_input("proc p()\n"));
  CHECK(is_incomplete_input("proc p()\n  f;\n"));
  CHECK(is_incomplete_input("action a($x)\nprecondition: true;\n"));
  CHECK(is_incomplete_input("if true then f;\n"));
  CHECK(is_incomplete_input("while true do\n"));
  CHECK(is_incomplete_input("choose f; or\n"));
  CHECK(is_incomplete_input("search\n"));
  CHECK(is_incomplete_input("proc p() if true then f; end if\n"));
}

TEST_CASE("incomplete input: an item cut before its end waits for the rest") {
  CHECK(is_incomplete_input("fluent f[String]\n"));
  CHECK(is_incomplete_input("fluent f[String\n"));
  CHECK(is_incomplete_input("f += {\"a\"\n"));
  CHECK(is_incomplete_input("$x =\n"));
  CHECK(is_incomplete_input("foo(\n"));
  CHECK(is_incomplete_input("f // the semicolon comes next\n"));
}

TEST_CASE("incomplete input: open strings and comments wait for their close") {
  CHECK(is_incomplete_input("$x = \"abc\n"));
  CHECK(is_incomplete_input("/* a comment\n"));
}

TEST_CASE("incomplete input: an error before the end is reported, not waited on") {
  CHECK_FALSE(is_incomplete_input(")\n"));
  CHECK_FALSE(is_incomplete_input("end proc\n"));
  CHECK_FALSE(is_incomplete_input("fluent;\n"));
  CHECK_FALSE(is_incomplete_input("f; ) g;\n"));
  CHECK_FALSE(is_incomplete_input("while true do f; end while f; end\n"));
}
