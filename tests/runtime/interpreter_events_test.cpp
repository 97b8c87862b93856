// Spec 8.6: after every online step the queued exogenous events run, in order, each in a new
// frame with its parameters bound by name or by position; an unknown event or one with the
// wrong values is reported and dropped, and so is one whose body fails (state unchanged).

#include "runtime_test_support.hpp"

using namespace yagi;

namespace {

const char* kProgram = R"(
fluent got[String][String];
fluent phase[{"SETUP", "RUN"}];
$g = "global";
exogenous-event pair($a, $b)
  got += {<$a, $b>};
end exogenous-event
exogenous-event start()
  phase = {"RUN"};
  got += {<"start", $g>};
end exogenous-event
exogenous-event bad($p)
  got += {<"bad", "partial">};
  phase = {<$p>};
end exogenous-event
action idle()
signal: "sleep";
end action
phase = {"SETUP"};
while phase == {"SETUP"} do idle(); end while
)";

}  // namespace

TEST_CASE("interpreter: events are processed after each step, by name and by position") {
  auto r = test::run_program(kProgram, test::first_choice(), [](test::FakeSystem& s) {
    s.schedule_by_name(1, "pair", {{"$b", "by-name-b"}, {"$a", "by-name-a"}});
    s.schedule_by_position(1, "pair", {"pos-a", "pos-b"});
    s.schedule_by_position(5, "start", {});
  });
  REQUIRE(r->outcome.ok);
  CHECK(r->warnings.empty());
  CHECK(test::line_of(r->state(), "got") ==
        R"(got = {<"by-name-a", "by-name-b">, <"pos-a", "pos-b">, <"start", "global">};)");
  CHECK(test::line_of(r->state(), "phase") == R"(phase = {<"RUN">};)");
  // Steps: 1 $g =, 2 phase =, 3 condition, 4 idle, 5 condition (start arrives), 6 idle,
  // 7 condition.
  std::string polls;
  for (uint64_t p : r->system->polls) polls += std::to_string(p) + " ";
  INFO("polls: " << polls << " failure: " << r->message());
  CHECK(r->system->polls == std::vector<uint64_t>{1, 2, 3, 4, 5, 6, 7});
  CHECK(r->system->signals() == std::vector<std::string>{"sleep", "sleep"});
}

TEST_CASE("interpreter: unknown events and wrong values are reported and dropped") {
  auto r = test::run_program(kProgram, test::first_choice(), [](test::FakeSystem& s) {
    s.schedule_by_name(1, "nosuch", {});
    s.schedule_by_position(1, "pair", {"only-one"});
    s.schedule_by_name(1, "pair", {{"$a", "x"}, {"$c", "y"}});
    s.schedule_by_name(1, "pair", {{"$a", "x"}});
    s.schedule_by_position(2, "start", {});
  });
  REQUIRE(r->outcome.ok);
  REQUIRE(r->warnings.size() == 4);
  CHECK(r->warnings[0] == R"(exogenous event "nosuch" is not declared; dropped)");
  CHECK(r->warnings[1] == R"(exogenous event "pair" takes 2 values but 1 was given; dropped)");
  CHECK(r->warnings[2] == R"(exogenous event "pair" has no parameter $c; dropped)");
  CHECK(r->warnings[3] == R"(exogenous event "pair" takes 2 values but 1 was given; dropped)");
  CHECK(test::line_of(r->state(), "got") == R"(got = {<"start", "global">};)");
}

TEST_CASE("interpreter: an event whose body fails is dropped and changes nothing") {
  auto r = test::run_program(kProgram, test::first_choice(), [](test::FakeSystem& s) {
    s.schedule_by_position(1, "bad", {"NOT-A-PHASE"});
    s.schedule_by_position(3, "bad", {"RUN"});
  });
  REQUIRE(r->outcome.ok);
  REQUIRE(r->warnings.size() == 1);
  CHECK(r->warnings[0].rfind(R"(exogenous event bad("NOT-A-PHASE") failed and was dropped)", 0) ==
        0);
  CHECK(test::line_of(r->state(), "got") == R"(got = {<"bad", "partial">};)");
}

TEST_CASE("interpreter: events are not considered while planning, only while executing") {
  // Planning cannot know the event, so it plans a(); executing a() delivers it, and the
  // plan's test then fails: the search deviates.
  auto r = test::run_program(R"(
fluent f[String];
exogenous-event e()
  f += {"event"};
end exogenous-event
action a()
effect: f += {"a"};
end action
search
  a();
  test not (<"event"> in f);
end search
)",
                             test::first_choice(),
                             [](test::FakeSystem& s) { s.schedule_by_position(1, "e", {}); });
  REQUIRE_FALSE(r->outcome.ok);
  CHECK(r->message() == R"(execution deviated from the plan: test is false: not (<"event"> in f))");
  CHECK(r->system->polls == std::vector<uint64_t>{1});  // no polling while planning
  CHECK(r->state() == "f = {<\"a\">, <\"event\">};\n");
}
