// Spec 6: the value order, value and set comparisons, connectives (left to right, with
// short-circuit), and quantifiers.

#include "runtime_test_support.hpp"
#include "yagi/runtime/value.hpp"

using namespace yagi;
using runtime::compare_tuples;
using runtime::compare_values;

TEST_CASE("interpreter: the value order of spec 6") {
  CHECK(compare_values("9", "10") < 0);
  CHECK(compare_values("-3", "2") < 0);
  CHECK(compare_values("10", "a") < 0);
  CHECK(compare_values("2", "1a") < 0);
  CHECK(compare_values("a10", "a9") < 0);
  CHECK(compare_values("007", "7") < 0);
  CHECK(compare_values("7", "007") > 0);
  CHECK(compare_values("-10", "-9") < 0);
  CHECK(compare_values("123456789012345678901234567890", "123456789012345678901234567891") < 0);
  CHECK(compare_values("99999999999999999999999", "100000000000000000000000") < 0);
  CHECK(compare_values("abc", "abc") == 0);
  CHECK(compare_values("", "a") < 0);
  CHECK(compare_tuples({"9", "b"}, {"10", "a"}) < 0);
  CHECK(compare_tuples({"a"}, {"a", "b"}) < 0);
}

TEST_CASE("interpreter: value comparisons in formulas use the value order") {
  auto r = test::run_program(R"(
fluent ok[String];
if "9" < "10" then ok += {"lt"}; end if
if "10" > "9" then ok += {"gt"}; end if
if "-3" <= "2" then ok += {"le"}; end if
if "a" >= "10" then ok += {"ge-int-first"}; end if
if "2" < "1a" then ok += {"int-before-text"}; end if
if "a10" < "a9" then ok += {"bytes"}; end if
if "007" < "7" then ok += {"text-tiebreak"}; end if
if "007" != "7" then ok += {"ne-text"}; end if
if "x" + "y" == "xy" then ok += {"concat"}; end if
if "7" <= "7" and "7" >= "7" then ok += {"reflexive"}; end if
if "9" > "10" then ok += {"wrong"}; end if
)");
  REQUIRE(r->outcome.ok);
  CHECK(
      test::line_of(r->state(), "ok") ==
      R"(ok = {<"bytes">, <"concat">, <"ge-int-first">, <"gt">, <"int-before-text">, <"le">, <"lt">, <"ne-text">, <"reflexive">, <"text-tiebreak">};)");
}

TEST_CASE("interpreter: set comparisons") {
  auto r = test::run_program(R"(
fluent f[{"a", "b", "c"}];
fluent g[{"a", "b", "c"}];
fluent ok[String];
f = {"a", "b"};
g = {"a", "b"};
if f == g then ok += {"eq"}; end if
if not (f != g) then ok += {"not-ne"}; end if
if {"a"} <= f then ok += {"subset"}; end if
if f <= g then ok += {"subset-equal"}; end if
if {"a"} < f then ok += {"proper"}; end if
if not (f < g) then ok += {"not-proper-equal"}; end if
if f >= {"b"} then ok += {"superset"}; end if
if f > {"b"} then ok += {"proper-superset"}; end if
if not (f > g) then ok += {"not-proper-superset-equal"}; end if
if not ({"c"} <= f) then ok += {"not-subset"}; end if
if f + {"c"} == {"a", "b", "c"} then ok += {"union"}; end if
if f - {"a"} == {"b"} then ok += {"difference"}; end if
if {} <= f then ok += {"empty-subset"}; end if
)");
  REQUIRE(r->outcome.ok);
  CHECK(
      test::line_of(r->state(), "ok") ==
      R"(ok = {<"difference">, <"empty-subset">, <"eq">, <"not-ne">, <"not-proper-equal">, <"not-proper-superset-equal">, <"not-subset">, <"proper">, <"proper-superset">, <"subset">, <"subset-equal">, <"superset">, <"union">};)");
}

TEST_CASE("interpreter: connectives short-circuit left to right") {
  // $u is a local that is never bound at run time: reading it is a runtime error, so the
  // formulas that do not fail prove that the right operand was not evaluated.
  const std::string program = R"(
fluent ok[String];
proc p($which)
  if false then $u = "x"; end if
  if $which == "and" then
    if false and $u == "x" then ok += {"wrong"}; end if
    ok += {"and"};
  end if
  if $which == "or" then
    if true or $u == "x" then ok += {"or"}; end if
  end if
  if $which == "implies" then
    if false implies $u == "x" then ok += {"implies"}; end if
  end if
  if $which == "evaluated" then
    if true and $u == "x" then ok += {"wrong"}; end if
  end if
end proc
p("and");
p("or");
p("implies");
p("evaluated");
)";
  auto r = test::run_program(program);
  CHECK_FALSE(r->outcome.ok);
  CHECK(r->message() == "$u is unbound");
  CHECK(test::line_of(r->state(), "ok") == R"(ok = {<"and">, <"implies">, <"or">};)");
}

TEST_CASE("interpreter: precedence and implication") {
  auto r = test::run_program(R"(
fluent ok[String];
if true or false and false then ok += {"and-binds-tighter"}; end if
if not false and true then ok += {"not-binds-tightest"}; end if
if false implies false implies false then ok += {"implies-right-assoc"}; end if
if not (true implies false) then ok += {"implies-false"}; end if
)");
  REQUIRE(r->outcome.ok);
  CHECK(
      test::line_of(r->state(), "ok") ==
      R"(ok = {<"and-binds-tighter">, <"implies-false">, <"implies-right-assoc">, <"not-binds-tightest">};)");
}

TEST_CASE("interpreter: exists and all") {
  auto r = test::run_program(R"(
fluent at[{"r1", "r2", "p1"}][{"A", "B"}];
fluent none[String];
fluent ok[String];
at = {<"r1", "A">, <"r2", "B">, <"p1", "A">};
if exists <$x, "A"> in at such $x == "p1" then ok += {"exists-such"}; end if
if exists <$x, "B"> in at then ok += {"exists"}; end if
if not (exists <$x> in none) then ok += {"exists-empty"}; end if
if all <$x> in none such false then ok += {"all-empty"}; end if
if all <$x, "A"> in at such $x != "r2" then ok += {"all-filtered"}; end if
if not (all <$x, _> in at such $x != "r2") then ok += {"all-fails"}; end if
if exists <$x, $l> in at such exists <$y, $l> in at such $x != $y then ok += {"nested"}; end if
)");
  REQUIRE(r->outcome.ok);
  CHECK(
      test::line_of(r->state(), "ok") ==
      R"(ok = {<"all-empty">, <"all-fails">, <"all-filtered">, <"exists">, <"exists-empty">, <"exists-such">, <"nested">};)");
}
