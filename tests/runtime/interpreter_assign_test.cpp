// Spec 8.2: assignments evaluate the right side first, `_` expands over the assigned
// relation's domains, and a domain error leaves the state exactly as before the action or
// top-level statement.

#include "runtime_test_support.hpp"

using namespace yagi;

TEST_CASE("interpreter: `_` expands to the cartesian product of the column domains") {
  auto r = test::run_program(R"(
fluent grid[{"1", "2"}][{"a", "b", "c"}];
fluent row[{"1", "2"}][{"a", "b", "c"}];
fluent todo[{"x", "y"}];
grid += {<_, _>};
row = {<"2", _>};
todo += {<_>};
todo -= {<_>} - {"y"};
)");
  REQUIRE(r->outcome.ok);
  CHECK(test::line_of(r->state(), "grid") ==
        R"(grid = {<"1", "a">, <"1", "b">, <"1", "c">, <"2", "a">, <"2", "b">, <"2", "c">};)");
  CHECK(test::line_of(r->state(), "row") == R"(row = {<"2", "a">, <"2", "b">, <"2", "c">};)");
  CHECK(test::line_of(r->state(), "todo") == R"(todo = {<"y">};)");
}

TEST_CASE("interpreter: `-=` with `_` removes every matching tuple") {
  auto r = test::run_program(R"(
fluent at[{"robot", "box"}][{"A", "B", "C"}];
at = {<"robot", "A">, <"box", "B">};
at += {<"robot", "C">};
at -= {<"robot", _>};
)");
  REQUIRE(r->outcome.ok);
  CHECK(test::line_of(r->state(), "at") == R"(at = {<"box", "B">};)");
}

TEST_CASE("interpreter: the right side is evaluated before the relation changes") {
  auto r = test::run_program(R"(
fluent f[{"a", "b", "c"}];
fluent g[{"a", "b", "c"}];
f = {"a", "b"};
f = f;
g = f + {"c"};
f = f - f + g - {"a"};
)");
  REQUIRE(r->outcome.ok);
  CHECK(test::line_of(r->state(), "f") == R"(f = {<"b">, <"c">};)");
  CHECK(test::line_of(r->state(), "g") == R"(g = {<"a">, <"b">, <"c">};)");
}

TEST_CASE("interpreter: a domain error in an effect leaves the state as before the action") {
  auto r = test::run_program(R"(
fluent f[{"a", "b"}];
fluent g[{"a", "b"}];
fluent log[String];
action bad($v)
effect:
  f = {"b"};
  log += {"effect-ran"};
  foreach <$x> in {"a"} do g += {<$x>}; end for
  g += {<$v>};
end action
f = {"a"};
bad("zzz");
log += {"not-reached"};
)");
  CHECK_FALSE(r->outcome.ok);
  CHECK(r->message() ==
        R"(domain error: "zzz" is not in the domain of column 1 of "g" (in <"zzz">))");
  CHECK(r->state() == "f = {<\"a\">};\ng = {};\nlog = {};\n");
  REQUIRE(r->outcome.failure->stack.size() == 1);
  CHECK(r->outcome.failure->stack[0].description == R"(action bad("zzz"))");
}

TEST_CASE("interpreter: a top-level assignment with a domain error changes nothing") {
  auto r = test::run_program(R"(
fluent f[{"a", "b"}];
proc p($v) f += {"a"}; f += {<$v>}; end proc
p("c");
)");
  CHECK_FALSE(r->outcome.ok);
  // The procedure's first assignment completed (it is its own step); the second failed whole.
  CHECK(r->state() == "f = {<\"a\">};\n");
}

TEST_CASE("interpreter: an arity violation is a domain error too (runtime guard)") {
  // The checker proves this statically; the interpreter must still refuse it when run.
  auto r = test::run_program(R"(
fluent f[String][String];
proc p($v) f = {<"x", "y">}; f = {<$v>} + {<"a", "b">}; end proc
p("c");
)",
                             test::first_choice(), [](test::FakeSystem&) {}, false);
  CHECK_FALSE(r->outcome.ok);
  CHECK(r->message() == R"(domain error: <"c"> has 1 element but "f" has arity 2)");
  CHECK(r->state() == "f = {<\"x\", \"y\">};\n");
}

TEST_CASE("interpreter: variable assignment binds in the current frame") {
  auto r = test::run_program(R"(
fluent out[String][String];
$g = "global";
proc p()
  $g = "local";
  out += {<"in-p", $g>};
end proc
p();
out += {<"top", $g>};
$g = "changed";
out += {<"top-again", $g>};
)");
  REQUIRE(r->outcome.ok);
  CHECK(test::line_of(r->state(), "out") ==
        R"(out = {<"in-p", "local">, <"top", "global">, <"top-again", "changed">};)");
}
