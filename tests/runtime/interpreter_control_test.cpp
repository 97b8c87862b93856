// Spec 8.3-8.4: statements online — foreach order and its once-evaluated set, pick and
// choose in "first" mode, if and while, procedures, lexical scope, `F;` printing, and
// Interpreter::call().

#include "runtime_test_support.hpp"

using namespace yagi;

TEST_CASE("interpreter: foreach visits matching tuples in ascending value order") {
  auto r = test::run_program(R"(
fluent f[String];
action say($x)
signal: "say " + $x;
end action
f = {"b", "10", "a", "9", "-1", "007", "7"};
foreach <$x> in f do say($x); end for
)");
  REQUIRE(r->outcome.ok);
  CHECK(r->system->signals() == std::vector<std::string>{"say -1", "say 007", "say 7", "say 9",
                                                         "say 10", "say a", "say b"});
}

TEST_CASE("interpreter: foreach evaluates its set once") {
  auto r = test::run_program(R"(
fluent f[String];
fluent seen[String];
f = {"1", "2"};
foreach <$x> in f do
  $y = $x + "0";
  f += {<$y>};
  seen += {<$x>};
end for
)");
  REQUIRE(r->outcome.ok);
  CHECK(test::line_of(r->state(), "seen") == R"(seen = {<"1">, <"2">};)");
  CHECK(test::line_of(r->state(), "f") == R"(f = {<"1">, <"2">, <"10">, <"20">};)");
}

TEST_CASE("interpreter: first mode takes the first pick candidate and the first branch") {
  auto r = test::run_program(R"(
fluent f[String];
fluent out[String];
f = {"b", "a", "c"};
pick <$x> from f such $y = "pick-" + $x; out += {<$y>}; end pick
choose out += {"branch-1"}; or out += {"branch-2"}; end choose
)");
  REQUIRE(r->outcome.ok);
  CHECK(test::line_of(r->state(), "out") == R"(out = {<"branch-1">, <"pick-a">};)");
}

TEST_CASE("interpreter: there is no backtracking online") {
  auto r = test::run_program(R"(
fluent out[String];
choose test false; or out += {"second"}; end choose
)");
  CHECK_FALSE(r->outcome.ok);
  CHECK(r->state() == "out = {};\n");
}

TEST_CASE("interpreter: if, else and while decide at each evaluation") {
  auto r = test::run_program(R"(
fluent count[String];
fluent out[String];
count = {"0"};
while not (<"3"> in count) do
  if <"0"> in count then count = {"1"};
  else
    if <"1"> in count then count = {"2"}; else count = {"3"}; end if
  end if
  out += count;
end while
)");
  REQUIRE(r->outcome.ok);
  CHECK(test::line_of(r->state(), "out") == R"(out = {<"1">, <"2">, <"3">};)");
  // 1 assignment, then per iteration: condition, if, (inner if), assignment, `out +=`; then
  // the final condition.
  CHECK(r->interpreter->steps() == 1 + 4 + 5 + 5 + 1);
}

TEST_CASE("interpreter: lexical scope — a procedure sees globals, not its caller's frame") {
  auto r = test::run_program(R"(
fluent out[String][String];
$g = "global";
proc show($tag) out += {<$tag, $g>}; end proc
proc shadow($g) show("callee"); out += {<"param", $g>}; end proc
// $g is bound (the global), so in a pattern it is matched, not rebound.
proc binder()
  foreach <$g> in {"bound", "global"} do out += {<"binder", $g>}; end for
  foreach <$b> in {"bound"} do show("in-binder"); out += {<"fresh", $b>}; end for
end proc
shadow("shadow");
binder();
)");
  REQUIRE(r->outcome.ok);
  CHECK(
      test::line_of(r->state(), "out") ==
      R"(out = {<"binder", "global">, <"callee", "global">, <"fresh", "bound">, <"in-binder", "global">, <"param", "shadow">};)");
}

TEST_CASE("interpreter: a callee cannot read its caller's locals (not dynamic scope)") {
  // The checker rejects the read statically; run anyway, the interpreter must not find the
  // caller's variable either.
  auto r = test::run_program(R"(
fluent out[String];
proc callee() out += {<$local>}; end proc
proc caller() $local = "x"; callee(); end proc
caller();
)",
                             test::first_choice(), [](test::FakeSystem&) {}, false);
  REQUIRE_FALSE(r->outcome.ok);
  CHECK(r->message() == "$local is unbound");
  REQUIRE(r->outcome.failure->stack.size() == 2);
  CHECK(r->outcome.failure->stack[0].description == "proc callee()");
  CHECK(r->outcome.failure->stack[1].description == "proc caller()");
}

TEST_CASE("interpreter: recursion gets a frame per call") {
  auto r = test::run_program(R"(
fluent out[String];
proc count($n)
  out += {<$n>};
  if $n < "3" then
    pick <$m> from {"1", "2", "3"} such
      if $m > $n then count($m); end if
    end pick
  end if
  $done = "done-" + $n;
  out += {<$done>};
end proc
count("1");
)");
  REQUIRE(r->outcome.ok);
  // first mode picks "1" at every level: "1" > "1" is false, so no deeper call happens.
  CHECK(test::line_of(r->state(), "out") == R"(out = {<"1">, <"done-1">};)");
  auto deep = test::run_program(R"(
fluent out[String];
proc count($n)
  out += {<$n>};
  if $n == "1" then count("2"); end if
  if $n == "2" then count("3"); end if
  $done = "done-" + $n;
  out += {<$done>};
end proc
count("1");
)");
  CHECK(test::line_of(deep->state(), "out") ==
        R"(out = {<"1">, <"2">, <"3">, <"done-1">, <"done-2">, <"done-3">};)");
}

TEST_CASE("interpreter: `F;` prints the relation, sorted") {
  auto r = test::run_program(R"(
fluent f[String][String];
fluent empty[String];
f = {<"b", "1">, <"a", "10">, <"a", "9">};
f;
empty;
)");
  REQUIRE(r->outcome.ok);
  CHECK(r->output.str() == "f = {<\"a\", \"9\">, <\"a\", \"10\">, <\"b\", \"1\">};\nempty = {};\n");
}

TEST_CASE("interpreter: format_state lists every relation in declaration order") {
  auto r = test::run_program(R"(
fluent zeta[String];
fact alpha[{"x"}][String];
fluent flag;
alpha = {<"x", "1">};
flag = {<>};
zeta = {"q"};
)");
  REQUIRE(r->outcome.ok);
  CHECK(r->state() == "zeta = {<\"q\">};\nalpha = {<\"x\", \"1\">};\nflag = {<>};\n");
}

TEST_CASE("interpreter: call() runs a procedure or an action after run()") {
  auto r = test::run_program(R"(
fluent f[String];
$suffix = "!";
action add($x)
precondition: not (<$x> in f);
effect: f += {<$x>};
end action
proc twice($x) add($x); add($x + $suffix); end proc
)");
  REQUIRE(r->outcome.ok);
  runtime::Outcome o = r->interpreter->call("twice", {"a"});
  CHECK(o.ok);
  o = r->interpreter->call("add", {"b"});
  CHECK(o.ok);
  CHECK(r->state() == "f = {<\"a\">, <\"a!\">, <\"b\">};\n");
  o = r->interpreter->call("add", {"b"});
  REQUIRE_FALSE(o.ok);
  CHECK(o.failure->message == R"(precondition of add("b") is false)");
  o = r->interpreter->call("nothing", {});
  REQUIRE_FALSE(o.ok);
  CHECK(o.failure->message == R"("nothing" is not a declared action or procedure)");
  o = r->interpreter->call("twice", {});
  REQUIRE_FALSE(o.ok);
  CHECK(o.failure->message == R"("twice" takes 1 argument but is called with 0)");
}

TEST_CASE("interpreter: zero-arity relations are booleans") {
  auto r = test::run_program(R"(
fluent door;
fluent log[String];
if not (<> in door) then log += {"closed-at-start"}; end if
door = {<>};
if <> in door and door == {<>} then log += {"open"}; end if
door += <>;
if door == {<>} then log += {"idempotent"}; end if
door -= {<>};
if door == {} then log += {"closed"}; end if
door = {<>};
)");
  REQUIRE(r->outcome.ok);
  CHECK(
      r->state() ==
      "door = {<>};\nlog = {<\"closed\">, <\"closed-at-start\">, <\"idempotent\">, <\"open\">};\n");
}

TEST_CASE("interpreter: the trace records every executed action") {
  auto r = test::run_program(R"(
fluent light[{"red", "green"}];
action quiet($x)
end action
action read() external ($color)
effect: light = {<$color>};
signal: "read";
end action
quiet("q");
read();
)",
                             test::first_choice(),
                             [](test::FakeSystem& s) { s.answer_lines = {"green"}; });
  REQUIRE(r->outcome.ok);
  REQUIRE(r->trace.size() == 2);
  CHECK(r->trace[0].step == 1);
  CHECK(r->trace[0].action == "quiet");
  CHECK(r->trace[0].arguments == std::vector<std::string>{"q"});
  CHECK_FALSE(r->trace[0].signal.has_value());
  CHECK(r->trace[1].step == 2);
  CHECK(r->trace[1].signal == std::optional<std::string>("read"));
  CHECK(r->trace[1].bindings == std::map<std::string, std::string>{{"$color", "green"}});
  // Only actions with a signal reach the robot.
  REQUIRE(r->system->requests.size() == 1);
  CHECK(r->system->requests[0].step == 2);
  CHECK(r->system->requests[0].action == "read");
  CHECK(r->state() == "light = {<\"green\">};\n");
}
