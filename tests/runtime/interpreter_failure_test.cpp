// Spec 8.4: failures (false precondition, false test, empty pick, system-interface error,
// unbound variable) propagate to the top-level item; the run stops there and reports the
// message, the failing range and the call stack, innermost first.

#include "runtime_test_support.hpp"

using namespace yagi;

namespace {

std::string text_of(const test::RunResult& r, const SourceRange& range) {
  REQUIRE(range.valid());
  return std::string(r.loaded->program->sources.file(range.file).slice(range.bytes));
}

}  // namespace

TEST_CASE("interpreter: a false precondition fails through every caller, with the stack") {
  auto r = test::run_program(R"(
fluent marks[String];
action mark($m)
effect: marks += {<$m>};
end action
action never($why)
precondition: false;
end action
proc inner($n)
  mark("inner-before");
  never("because " + $n);
  mark("inner-after");
end proc
proc outer()
  mark("outer-before");
  inner("7");
  mark("outer-after");
end proc
outer();
mark("top-after");
)");
  REQUIRE_FALSE(r->outcome.ok);
  const runtime::Failure& f = *r->outcome.failure;
  CHECK(f.message == R"(precondition of never("because 7") is false)");
  CHECK(text_of(*r, f.range) == "false");
  REQUIRE(f.stack.size() == 3);
  CHECK(f.stack[0].description == R"(action never("because 7"))");
  CHECK(text_of(*r, f.stack[0].call_site) == R"(never("because " + $n);)");
  CHECK(f.stack[1].description == R"(proc inner("7"))");
  CHECK(text_of(*r, f.stack[1].call_site) == R"(inner("7");)");
  CHECK(f.stack[2].description == "proc outer()");
  CHECK(text_of(*r, f.stack[2].call_site) == "outer();");
  CHECK(test::line_of(r->state(), "marks") == R"(marks = {<"inner-before">, <"outer-before">};)");
}

TEST_CASE("interpreter: a false test fails") {
  auto r = test::run_program(R"(
fluent f[String];
f += {"a"};
test <"a"> in f;
f += {"b"};
test f == {"a"};
f += {"c"};
)");
  REQUIRE_FALSE(r->outcome.ok);
  CHECK(r->message() == R"(test is false: f == {"a"})");
  CHECK(r->outcome.failure->stack.empty());
  CHECK(r->state() == "f = {<\"a\">, <\"b\">};\n");
}

TEST_CASE("interpreter: an empty pick fails, in a procedure and in an effect") {
  auto r = test::run_program(R"(
fluent f[String];
proc p() pick <$x> from f such f += {<$x>}; end pick end proc
p();
)");
  REQUIRE_FALSE(r->outcome.ok);
  CHECK(r->message() == "pick: no tuple of f matches <$x>");
  auto e = test::run_program(R"(
fluent f[String];
fluent g[String];
action a()
effect:
  g += {"changed"};
  pick <$x> from f such g += {<$x>}; end pick
end action
a();
)");
  REQUIRE_FALSE(e->outcome.ok);
  CHECK(e->message() == "pick: no tuple of f matches <$x>");
  CHECK(e->state() == "f = {};\ng = {};\n");  // the effect applied nothing
}

TEST_CASE("interpreter: the system interface's errors and missing answers fail the action") {
  const std::string program = R"(
fluent light[{"red", "green"}][{"on", "off"}];
action read() external ($color, $state)
effect: light = {<$color, $state>};
signal: "read";
end action
read();
)";
  auto error = test::run_program(program, test::first_choice(),
                                 [](test::FakeSystem& s) { s.fail_signals = true; });
  REQUIRE_FALSE(error->outcome.ok);
  CHECK(error->message() == "the system interface failed to execute read(): robot unplugged");
  auto missing = test::run_program(program, test::first_choice(),
                                   [](test::FakeSystem& s) { s.answer_lines = {"red"}; });
  REQUIRE_FALSE(missing->outcome.ok);
  CHECK(missing->message() == "the system interface's answer to read() has no value for $state");
  CHECK(missing->state() == "light = {};\n");
  REQUIRE(missing->system->requests.size() == 1);
  CHECK(missing->system->requests[0].externals == std::vector<std::string>{"$color", "$state"});
}

TEST_CASE("interpreter: later top-level items do not run after a failure") {
  auto r = test::run_program(R"(
fluent f[String];
f += {"1"};
test false;
f += {"2"};
)");
  CHECK_FALSE(r->outcome.ok);
  CHECK(r->state() == "f = {<\"1\">};\n");
  CHECK(r->interpreter->steps() == 2);
}

TEST_CASE("interpreter: a runaway recursion fails instead of exhausting memory") {
  auto r = test::run_program(R"(
proc forever() forever(); end proc
forever();
)");
  REQUIRE_FALSE(r->outcome.ok);
  CHECK(r->message().find("nested deeper than") != std::string::npos);
}
