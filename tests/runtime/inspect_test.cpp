// The inspection API (runtime/inspect.hpp): the initial state after the top-level
// initialisation, and formulas, sets and values evaluated in a snapshot with witnesses.

#include "yagi/runtime/inspect.hpp"

#include "runtime_test_support.hpp"
#include "yagi/frontend/expression.hpp"

using namespace yagi;

namespace {

std::string tuples_of(const runtime::Inspector& inspector, const runtime::Snapshot& snapshot,
                      const std::string& relation) {
  const auto index = inspector.relation(relation);
  REQUIRE(index.has_value());
  std::string out;
  for (const runtime::Tuple& tuple : snapshot.state.relation(*index)) {
    out += runtime::format_tuple(tuple);
  }
  return out;
}

frontend::Expression expression(const std::string& text) {
  std::string error;
  std::optional<frontend::Expression> parsed = frontend::parse_expression(text, error);
  INFO(error);
  REQUIRE(parsed.has_value());
  return *parsed;
}

std::string witnesses_text(const runtime::FormulaValue& value) {
  std::string out;
  for (const runtime::Witness& witness : value.witnesses) {
    out += "{";
    for (const auto& [name, v] : witness) out += name + "=" + v + " ";
    out += "}";
  }
  return out;
}

/// The condition of the first statement of procedure `name`'s body (nested `depth` levels
/// into the first statement's body).
const ast::Formula& condition_in(const test::Loaded& loaded, const std::string& name,
                                 int depth = 0) {
  const ast::ProcDecl* proc = loaded.model.procedure(name);
  REQUIRE(proc != nullptr);
  const ast::Statement* s = &proc->body.statements.front();
  for (int i = 0; i < depth; ++i) s = &s->body.statements.front();
  REQUIRE(s->condition != nullptr);
  return *s->condition;
}

}  // namespace

TEST_CASE("inspect: the initial state runs the top-level initialisation up to the first call") {
  auto loaded = test::load_text(R"(
fluent at[{"a", "b", "c"}];
fact link[{"a", "b", "c"}][{"a", "b", "c"}];
fluent seen[{"a", "b", "c"}];
action go($to) effect: at = {<$to>}; end action
link = {<"a", "b">, <"b", "c">};
$start = "a";
at = {<$start>};
foreach <$x, $y> in link do seen += {<$y>}; end for
go("c");
seen = {};
)");
  const runtime::InitialState initial = runtime::initial_state(*loaded->program, loaded->model);
  CHECK_FALSE(initial.failure.has_value());
  CHECK(initial.statements_run == 4);
  REQUIRE(initial.stopped_at.has_value());
  CHECK(initial.stop_reason == "calls an action or procedure");
  const runtime::Inspector inspector(*loaded->program, loaded->model);
  CHECK(tuples_of(inspector, initial.snapshot, "at") == R"(<"a">)");
  // Nothing after the call runs: `seen = {}` would have emptied it.
  CHECK(tuples_of(inspector, initial.snapshot, "seen") == R"(<"b"><"c">)");
  CHECK(initial.snapshot.globals.at("start") == "a");
}

TEST_CASE("inspect: search, pick and choose end the initialisation, also nested") {
  auto loaded = test::load_text(R"(
fluent f[{"a", "b"}];
f = {<"a">};
if <"a"> in f then
  pick <$x> from f such f -= {<$x>}; end pick
end if
f += {<"b">};
)");
  const runtime::InitialState initial = runtime::initial_state(*loaded->program, loaded->model);
  CHECK(initial.stop_reason == "contains a pick");
  CHECK(initial.statements_run == 1);
  const runtime::Inspector inspector(*loaded->program, loaded->model);
  CHECK(tuples_of(inspector, initial.snapshot, "f") == R"(<"a">)");
}

TEST_CASE("inspect: a failing initialisation statement leaves the state before it") {
  auto loaded = test::load_text(R"(
fluent f[{"a", "b"}];
f = {<"a">};
test <"b"> in f;
f += {<"b">};
)");
  const runtime::InitialState initial = runtime::initial_state(*loaded->program, loaded->model);
  REQUIRE(initial.failure.has_value());
  CHECK(initial.failure->message.find("test is false") != std::string::npos);
  const runtime::Inspector inspector(*loaded->program, loaded->model);
  CHECK(tuples_of(inspector, initial.snapshot, "f") == R"(<"a">)");
}

TEST_CASE("inspect: an endless pure loop is cut off by the step limit") {
  auto loaded = test::load_text(R"(
fluent f[{"a"}];
while true do f = {<"a">}; end while
)");
  runtime::InitialStateOptions options;
  options.max_steps = 50;
  const runtime::InitialState initial =
      runtime::initial_state(*loaded->program, loaded->model, options);
  REQUIRE(initial.failure.has_value());
  CHECK(initial.failure->message.find("50 steps") != std::string::npos);
}

TEST_CASE("inspect: formulas with the witnesses of their existential variables") {
  auto loaded = test::load_text(R"(
fluent at[{"r1", "r2", "box"}][{"A", "B"}];
at = {<"r1", "A">, <"r2", "B">, <"box", "A">};
$here = "A";
)");
  const runtime::InitialState initial = runtime::initial_state(*loaded->program, loaded->model);
  const runtime::Inspector inspector(*loaded->program, loaded->model);

  SUBCASE("membership binds unbound variables, one witness per matching tuple") {
    const auto e = expression(R"(<$who, "A"> in at)");
    REQUIRE(e.kind == frontend::Expression::Kind::kFormula);
    const runtime::FormulaValue v = inspector.formula(initial.snapshot, *e.formula);
    CHECK(v.value);
    CHECK(witnesses_text(v) == "{$who=box }{$who=r1 }");
  }
  SUBCASE("exists with such: only the tuples for which it holds; globals are constants") {
    const auto e = expression(R"(exists <$r, $p> in at such $p == $here and $r != "box")");
    const runtime::FormulaValue v = inspector.formula(initial.snapshot, *e.formula);
    CHECK(v.value);
    CHECK(witnesses_text(v) == "{$r=r1 $p=A }");
  }
  SUBCASE("a false formula has no witnesses") {
    const auto e = expression(R"(exists <$r, "B"> in at such $r == "box")");
    const runtime::FormulaValue v = inspector.formula(initial.snapshot, *e.formula);
    CHECK_FALSE(v.value);
    CHECK(v.witnesses.empty());
  }
  SUBCASE("not, all and comparisons bind nothing") {
    const auto e = expression(R"(all <$r, $p> in at such $p == "A" or $r == "r2")");
    const runtime::FormulaValue v = inspector.formula(initial.snapshot, *e.formula);
    CHECK(v.value);
    CHECK(v.witnesses.empty());
  }
  SUBCASE("or: the witnesses of the first true side") {
    const auto e = expression(R"(<"r3", $p> in at or <"r2", $q> in at)");
    const runtime::FormulaValue v = inspector.formula(initial.snapshot, *e.formula);
    CHECK(v.value);
    CHECK(witnesses_text(v) == "{$q=B }");
  }
  SUBCASE("the witness limit") {
    const auto e = expression(R"(<$r, $p> in at)");
    const runtime::FormulaValue v = inspector.formula(initial.snapshot, *e.formula, 2);
    CHECK(v.witnesses.size() == 2);
    CHECK(v.more_witnesses);
  }
  SUBCASE("sets and values") {
    const auto s = expression(R"(at - {<"box", "A">})");
    REQUIRE(s.kind == frontend::Expression::Kind::kSet);
    CHECK(inspector.set(initial.snapshot, *s.set).size() == 2);
    const auto relation = expression("at");
    REQUIRE(relation.kind == frontend::Expression::Kind::kSet);
    CHECK(inspector.set(initial.snapshot, *relation.set).size() == 3);
    const auto value = expression(R"("at " + $here)");
    REQUIRE(value.kind == frontend::Expression::Kind::kValue);
    CHECK(inspector.value(initial.snapshot, *value.value) == "at A");
  }
  SUBCASE("an unbound variable or an undeclared relation is an evaluation error") {
    const auto value = expression("$nowhere");
    CHECK_THROWS_AS(inspector.value(initial.snapshot, *value.value), runtime::EvaluationError);
    const auto missing = expression(R"(<"a"> in nothing)");
    CHECK_THROWS_AS(inspector.formula(initial.snapshot, *missing.formula),
                    runtime::EvaluationError);
  }
}

TEST_CASE("inspect: parse_expression refuses what is no expression") {
  std::string error;
  CHECK_FALSE(frontend::parse_expression("at = {};", error).has_value());
  CHECK(error.find("not a formula") != std::string::npos);
  CHECK_FALSE(frontend::parse_expression("true; go()", error).has_value());
  CHECK_FALSE(frontend::parse_expression("", error).has_value());
}

TEST_CASE("inspect: state_from takes relations by name and drops what does not fit") {
  auto loaded = test::load_text("fluent f[String];\nfluent g[String][String];\n");
  const runtime::Inspector inspector(*loaded->program, loaded->model);
  std::map<std::string, runtime::TupleSet> relations;
  relations["g"] = {{"a", "b"}, {"c"}};
  relations["gone"] = {{"x"}};
  const runtime::State state = inspector.state_from(relations);
  CHECK(state.relation(*inspector.relation("g")).size() == 1);
  CHECK(state.relation(*inspector.relation("f")).empty());
}

TEST_CASE("inspect: enclosing_variables lists what the context binds, not the formula") {
  auto loaded = test::load_text(R"(
fluent at[String][String];
$g = "A";
proc p($who)
  if <$who, $where> in at then test true; end if
end proc
proc q()
  foreach <$r, $l> in at do
    if exists <$o, $l2> in at such $l2 == $l and $o != $r and $l2 != $g then test true; end if
  end for
end proc
)");
  CHECK(runtime::enclosing_variables(loaded->model, condition_in(*loaded, "p")) ==
        std::vector<std::string>{"who"});
  CHECK(runtime::enclosing_variables(loaded->model, condition_in(*loaded, "q", 1)) ==
        std::vector<std::string>{"l", "r"});
}
