// Spec 8.5: `search` plans breadth-first (fewest primitive actions), explores alternatives in
// the fixed order (choose branches as written, pick candidates ascending, picks in effects
// too), prunes configurations already visited, respects its limits, and executes the plan
// online, failing when the world deviates from it.

#include "runtime_test_support.hpp"

using namespace yagi;

namespace {

const char* kCorridor = R"(
fluent at[{"0", "1", "2", "3", "4"}];
fluent path[String];
fact link[{"0", "1", "2", "3", "4"}][{"0", "1", "2", "3", "4"}];
link = {<"0", "1">, <"1", "2">, <"2", "3">, <"3", "4">, <"0", "4">};
at = {"0"};
action go($from, $to)
precondition: <$from> in at and <$from, $to> in link;
effect:
  at = {<$to>};
  $hop = $from + "-" + $to;
  path += {<$hop>};
signal: "go " + $to;
end action
)";

}  // namespace

TEST_CASE("interpreter: search finds the plan with the fewest actions") {
  // Ascending pick order tries 0->1 first, but 0->4 reaches the goal in one action.
  auto r = test::run_program(std::string(kCorridor) + R"(
search
  while not (at == {"4"}) do
    pick <$f, $t> from link such go($f, $t); end pick
  end while
end search
)");
  INFO(r->message());
  REQUIRE(r->outcome.ok);
  CHECK(r->system->signals() == std::vector<std::string>{"go 4"});
  CHECK(test::line_of(r->state(), "path") == R"(path = {<"0-4">};)");
}

TEST_CASE("interpreter: among equally short plans the first in the fixed order wins") {
  auto r = test::run_program(R"(
fluent done[String];
action mark($x)
effect: done += {<$x>};
signal: "mark " + $x;
end action
search
  choose mark("second-written-later"); mark("x"); or mark("b"); or mark("a"); end choose
end search
)");
  REQUIRE(r->outcome.ok);
  // Branch 2 and 3 have one action; branch 2 is written first.
  CHECK(r->system->signals() == std::vector<std::string>{"mark b"});
  auto picks = test::run_program(R"(
fluent done[String];
action mark($x)
effect: done += {<$x>};
signal: "mark " + $x;
end action
search
  pick <$x> from {"b", "10", "a", "9"} such mark($x); end pick
end search
)");
  REQUIRE(picks->outcome.ok);
  CHECK(picks->system->signals() == std::vector<std::string>{"mark 9"});
}

TEST_CASE("interpreter: tests, assignments and conditions cost no actions in search") {
  auto r = test::run_program(R"(
fluent f[String];
action a($x)
effect: f += {<$x>};
signal: "a " + $x;
end action
search
  choose
    a("1"); a("2");
  or
    $v = "x"; $w = $v + "y"; test $w == "xy"; if true then a($w); end if
  end choose
end search
)");
  REQUIRE(r->outcome.ok);
  CHECK(r->system->signals() == std::vector<std::string>{"a xy"});
}

TEST_CASE("interpreter: a failed test prunes a branch; the search finds the other") {
  auto r = test::run_program(R"(
fluent f[String];
action a($x)
effect: f += {<$x>};
signal: "a " + $x;
end action
search
  pick <$x> from {"1", "2", "3"} such
    a($x);
    test $x == "3";
  end pick
end search
)");
  REQUIRE(r->outcome.ok);
  CHECK(r->system->signals() == std::vector<std::string>{"a 3"});
  CHECK(r->state() == "f = {<\"3\">};\n");
}

TEST_CASE("interpreter: signals are not sent while planning, and the plan runs online") {
  auto r = test::run_program(std::string(kCorridor) + R"(
$steps_before = "x";
search
  go("0", "1");
  choose go("1", "2"); or go("1", "0"); end choose
  go("2", "3");
end search
)");
  REQUIRE(r->outcome.ok);
  CHECK(r->system->signals() == std::vector<std::string>{"go 1", "go 2", "go 3"});
  REQUIRE(r->trace.size() == 3);
  CHECK(r->trace[2].action == "go");
  CHECK(r->trace[2].arguments == std::vector<std::string>{"2", "3"});
}

TEST_CASE("interpreter: variables assigned inside search keep their planned values") {
  auto r = test::run_program(R"(
fluent out[String];
action a($x)
effect: out += {<$x>};
end action
search
  pick <$x> from {"1", "2"} such $chosen = $x; end pick
  test $chosen == "2";
  a($chosen);
end search
$after = "after-" + $chosen;
out += {<$after>};
)");
  REQUIRE(r->outcome.ok);
  CHECK(r->state() == "out = {<\"2\">, <\"after-2\">};\n");
}

TEST_CASE("interpreter: a pick inside an effect is a choice point") {
  auto r = test::run_program(R"(
fluent pos[{"a", "b", "c"}];
fact link[{"a", "b", "c"}][{"a", "b", "c"}];
link = {<"a", "b">, <"a", "c">, <"c", "b">};
pos = {"a"};
action hop()
effect:
  pick <$p> from pos such
    pick <$p, $q> from link such pos = {<$q>}; end pick
  end pick
signal: "hop";
end action
search
  hop();
  test pos == {"c"};
  hop();
end search
)");
  REQUIRE(r->outcome.ok);
  CHECK(r->state() ==
        "pos = {<\"b\">};\nlink = {<\"a\", \"b\">, <\"a\", \"c\">, <\"c\", \"b\">};\n");
}

TEST_CASE("interpreter: a search in a procedure sees the procedure's frame") {
  auto r = test::run_program(std::string(kCorridor) + R"(
proc reach($goal)
  search
    while not (<$goal> in at) do
      pick <$f, $t> from link such go($f, $t); end pick
    end while
  end search
end proc
reach("3");
)");
  REQUIRE(r->outcome.ok);
  CHECK(r->system->signals() == std::vector<std::string>{"go 1", "go 2", "go 3"});
}

TEST_CASE("interpreter: duplicate pruning makes a search over a cycle terminate") {
  // Without pruning this search would run forever: toggling returns to visited states, and
  // the goal is unreachable.
  runtime::RunOptions options = test::first_choice();
  options.search_max_states = 100000;
  auto r = test::run_program(R"(
fluent light[{"on", "off"}];
fluent never[String];
light = {"off"};
action toggle()
effect:
  if light == {"on"} then light = {"off"}; else light = {"on"}; end if
end action
search
  while never == {} do
    choose toggle(); or $x = "idle"; end choose
  end while
end search
)",
                             options);
  REQUIRE_FALSE(r->outcome.ok);
  CHECK(r->message().rfind("search found no plan", 0) == 0);
  // A reachable goal behind the cycle is still found, by the shortest route.
  auto found = test::run_program(R"(
fluent n[{"0", "1", "2"}];
n = {"0"};
action up()
effect:
  if n == {"0"} then n = {"1"}; else if n == {"1"} then n = {"2"}; else n = {"0"}; end if end if
signal: "up";
end action
action down()
effect:
  if n == {"2"} then n = {"1"}; else if n == {"1"} then n = {"0"}; else n = {"2"}; end if end if
signal: "down";
end action
search
  while not (n == {"2"}) do choose up(); or down(); end choose end while
end search
)");
  REQUIRE(found->outcome.ok);
  CHECK(found->system->signals() == std::vector<std::string>{"down"});
}

TEST_CASE("interpreter: search limits fail the statement and name the limit") {
  runtime::RunOptions options = test::first_choice();
  options.search_max_states = 50;
  auto r = test::run_program(R"(
fluent count[String];
action add($x)
effect: count += {<$x>};
end action
search
  $n = "";
  while true do
    $n = $n + "1";
    add($n);
  end while
end search
)",
                             options);
  REQUIRE_FALSE(r->outcome.ok);
  CHECK(r->message() == "search gave up after expanding 50 states (--search-max-states)");
  CHECK(r->state() == "count = {};\n");  // nothing executed
}

TEST_CASE("interpreter: no plan fails the search statement") {
  auto r = test::run_program(R"(
fluent f[String];
action a()
precondition: <"x"> in f;
end action
search
  choose a(); or test false; end choose
end search
f += {"not-reached"};
)");
  REQUIRE_FALSE(r->outcome.ok);
  CHECK(r->message().rfind("search found no plan", 0) == 0);
  CHECK(r->state() == "f = {};\n");
}

TEST_CASE("interpreter: an event between planning and execution makes the plan deviate") {
  // The plan is go(0,1), go(1,2). After the first action's step the robot reports that it
  // was carried back to 0, so go(1,2)'s precondition no longer holds.
  auto r = test::run_program(std::string(kCorridor) + R"(
exogenous-event carried($to)
  at = {<$to>};
end exogenous-event
search
  go("0", "1");
  go("1", "2");
end search
)",
                             test::first_choice(), [](test::FakeSystem& s) {
                               // step 1: link = ..., step 2: at = ..., step 3: go(0,1)
                               s.schedule_by_name(3, "carried", {{"$to", "0"}});
                             });
  REQUIRE_FALSE(r->outcome.ok);
  CHECK(r->message() ==
        R"(execution deviated from the plan: precondition of go("1", "2") no longer holds)");
  CHECK(r->system->signals() == std::vector<std::string>{"go 1"});
  CHECK(test::line_of(r->state(), "at") == R"(at = {<"0">};)");
}

TEST_CASE("interpreter: a pick whose planned tuple vanished deviates") {
  auto r = test::run_program(R"(
fluent f[String];
fluent out[String];
f = {"a", "b"};
exogenous-event gone($x)
  f -= {<$x>};
end exogenous-event
action note($x)
effect: out += {<$x>};
end action
search
  $first = "yes";
  pick <$x> from f such note($x); end pick
end search
)",
                             test::first_choice(),
                             [](test::FakeSystem& s) { s.schedule_by_position(2, "gone", {"a"}); });
  REQUIRE_FALSE(r->outcome.ok);
  CHECK(r->message() ==
        R"(execution deviated from the plan: the planned pick <"a"> no longer matches)");
}

TEST_CASE("interpreter: a setting action reached in search fails it (runtime guard)") {
  auto r = test::run_program(R"(
fluent s[{"ok", "fail"}];
action probe() external ($r)
effect: s = {<$r>};
signal: "probe";
end action
proc look() probe(); end proc
search look(); end search
)",
                             test::first_choice(), [](test::FakeSystem&) {}, false);
  REQUIRE_FALSE(r->outcome.ok);
  CHECK(r->message().rfind("setting action probe in search", 0) == 0);
  CHECK(r->system->requests.empty());
}

TEST_CASE("interpreter: a nested search is part of the outer plan") {
  auto r = test::run_program(R"(
fluent f[String];
action a($x)
effect: f += {<$x>};
signal: "a " + $x;
end action
search
  choose a("1"); or a("2"); end choose
  search a("3"); end search
  test <"2"> in f;
end search
)");
  REQUIRE(r->outcome.ok);
  CHECK(r->system->signals() == std::vector<std::string>{"a 2", "a 3"});
}

TEST_CASE("interpreter: planning explores breadth-first with foreach and procedures") {
  // Collect both boxes; each procedure call moves one box; the order is the ascending order.
  auto r = test::run_program(R"(
fluent box[{"b1", "b2"}][{"A", "B"}];
box = {<"b1", "A">, <"b2", "A">};
action carry($b, $from, $to)
precondition: <$b, $from> in box;
effect: box -= {<$b, $from>}; box += {<$b, $to>};
signal: "carry " + $b + " " + $to;
end action
proc move_all($to)
  foreach <$b, $from> in box do
    if $from != $to then carry($b, $from, $to); end if
  end for
end proc
search
  choose move_all("A"); or move_all("B"); end choose
  test box == {<"b1", "B">, <"b2", "B">};
end search
)");
  REQUIRE(r->outcome.ok);
  CHECK(r->system->signals() == std::vector<std::string>{"carry b1 B", "carry b2 B"});
}

TEST_CASE("interpreter: a plan that needs fewer steps online than planned still succeeds") {
  // Planned: inc(), inc(). After the first, an event jumps to the goal; the loop ends and
  // the search block completes.
  const std::string program = R"(
fluent n[{"0", "1", "2", "3"}];
n = {"0"};
exogenous-event jump($to)
  n = {<$to>};
end exogenous-event
action inc()
effect:
  if n == {"0"} then n = {"1"}; else if n == {"1"} then n = {"2"}; else n = {"3"}; end if end if
signal: "inc";
end action
search
  while not (n == {"2"}) do inc(); end while
end search
)";
  // Steps: 1 n =, 2 condition, 3 inc(), 4 condition, ...
  auto early = test::run_program(program, test::first_choice(), [](test::FakeSystem& s) {
    s.schedule_by_position(3, "jump", {"2"});
  });
  INFO(early->message());
  REQUIRE(early->outcome.ok);
  CHECK(early->system->signals() == std::vector<std::string>{"inc"});
  // The other way round the plan runs out: the program needs an action the plan lacks.
  auto late = test::run_program(program, test::first_choice(), [](test::FakeSystem& s) {
    s.schedule_by_position(5, "jump", {"0"});
  });
  REQUIRE_FALSE(late->outcome.ok);
  CHECK(late->message() ==
        "execution deviated from the plan: the plan is complete, but the program goes on");
  CHECK(late->system->signals() == std::vector<std::string>{"inc", "inc"});
}

TEST_CASE("interpreter: a search 100000 actions deep ends cleanly") {
  // A five-digit counter: 100000 states in one line, each one action after the previous;
  // incrementing 99999 wraps to 00000, a visited state, so the search ends with no plan. Its
  // plans are 100000 transitions long (releasing them must not recurse that deep).
  std::string program = R"(
fluent d[{"0", "1", "2", "3", "4"}][{"0", ..., "9"}];
fact next[{"0", ..., "9"}][{"0", ..., "9"}];
next = {<"0", "1">, <"1", "2">, <"2", "3">, <"3", "4">, <"4", "5">, <"5", "6">, <"6", "7">,
        <"7", "8">, <"8", "9">, <"9", "0">};
d = {<"0", "0">, <"1", "0">, <"2", "0">, <"3", "0">, <"4", "0">};
action inc()
effect:
)";
  // Digit k changes; when it wraps to "0", digit k+1 is incremented too (the carry).
  std::string body;
  for (int k = 4; k >= 0; --k) {
    const std::string p = std::to_string(k);
    std::string level = "pick <\"" + p + "\", $a" + p + "> from d such pick <$a" + p + ", $b" + p +
                        "> from next such d -= {<\"" + p + "\", $a" + p + ">}; d += {<\"" + p +
                        "\", $b" + p + ">};";
    if (!body.empty()) level += " if $b" + p + " == \"0\" then " + body + " end if";
    body = level + " end pick end pick";
  }
  program += body + "\nend action\nsearch while true do inc(); end while end search\n";
  runtime::RunOptions options = test::first_choice();
  options.search_max_states = 1000000;
  auto r = test::run_program(program, options);
  REQUIRE_FALSE(r->outcome.ok);
  CHECK(r->message() == "search found no plan (200000 states explored)");
}
