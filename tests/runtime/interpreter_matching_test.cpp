// Spec 6, matching: constants and bound variables must equal, `_` matches anything, unbound
// variables bind, and a variable occurring twice must match equal elements — the same rule
// for membership, exists, all, pick and foreach.

#include "runtime_test_support.hpp"

using namespace yagi;

TEST_CASE("interpreter: a repeated variable matches equal elements only") {
  auto r = test::run_program(R"(
fluent pair[{"a", "b"}][{"a", "b"}];
fluent same[String];
fluent ok[String];
pair = {<"a", "a">, <"a", "b">, <"b", "b">};
foreach <$x, $x> in pair do same += {<$x>}; end for
if exists <$y, $y> in pair such $y == "b" then ok += {"exists"}; end if
if <"a", "a"> in pair then ok += {"member"}; end if
if not (all <$z, $z> in pair such $z == "a") then ok += {"all"}; end if
pick <$p, $p> from pair - {<"a", "a">} such $q = "pick-" + $p; ok += {<$q>}; end pick
)");
  REQUIRE(r->outcome.ok);
  CHECK(test::line_of(r->state(), "same") == R"(same = {<"a">, <"b">};)");
  CHECK(test::line_of(r->state(), "ok") ==
        R"(ok = {<"all">, <"exists">, <"member">, <"pick-b">};)");
}

TEST_CASE("interpreter: constants, bound variables and wildcards in patterns") {
  auto r = test::run_program(R"(
fluent at[{"r1", "r2", "p1"}][{"A", "B"}];
fluent hits[String][String];
at = {<"r1", "A">, <"r2", "B">, <"p1", "A">};
$loc = "B";
foreach <$x, $loc> in at do hits += {<"bound", $x>}; end for
foreach <"r1", $l> in at do hits += {<"const", $l>}; end for
foreach <_, $l> in at do hits += {<"wild", $l>}; end for
foreach <_, _> in at do hits += {<"count", "x">}; end for
if <"p1", _> in at then hits += {<"member-wild", "yes">}; end if
if not (<"p1", "B"> in at) then hits += {<"member-const", "no">}; end if
if <$anything, "A"> in at then hits += {<"member-unbound", "yes">}; end if
)");
  REQUIRE(r->outcome.ok);
  CHECK(
      test::line_of(r->state(), "hits") ==
      R"(hits = {<"bound", "r2">, <"const", "A">, <"count", "x">, <"member-const", "no">, <"member-unbound", "yes">, <"member-wild", "yes">, <"wild", "A">, <"wild", "B">};)");
}

TEST_CASE("interpreter: a binder's variables are bound for its body only") {
  auto r = test::run_program(R"(
fluent f[String];
fluent out[String][String];
f = {"a", "b"};
proc p()
  foreach <$x> in f do out += {<"in", $x>}; end for
  // After the foreach $x is unbound again, so this pattern binds it afresh.
  pick <$x> from {"z"} such out += {<"after", $x>}; end pick
  // A variable bound outside a pattern is matched, not rebound.
  $x = "b";
  foreach <$x> in f do out += {<"bound", $x>}; end for
end proc
p();
)");
  REQUIRE(r->outcome.ok);
  CHECK(test::line_of(r->state(), "out") ==
        R"(out = {<"after", "z">, <"bound", "b">, <"in", "a">, <"in", "b">};)");
}
