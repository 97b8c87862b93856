// The server's inspecting features without a client: the shown state (cached per program
// version, none for a program with errors, the last run preferred), hover values and
// condition values, value tables, code lenses.

#include <doctest/doctest.h>

#include "code_lens.hpp"
#include "hover.hpp"
#include "program_state.hpp"
#include "workspace.hpp"

using namespace yagi::lsp;
using yagi::Encoding;

namespace {

uint32_t offset_of(const std::string& text, const std::string& needle) {
  const size_t pos = text.find(needle);
  REQUIRE(pos != std::string::npos);
  return static_cast<uint32_t>(pos);
}

std::string hover_value(const Analysis& analysis, uint32_t offset, const StateLookup& state) {
  const json h = hover(analysis, offset, Encoding::kUtf16, &state);
  REQUIRE(h.is_object());
  return h["contents"]["value"].get<std::string>();
}

const char* kProgram =
    "fluent door_open;\n"
    "fact name[String];\n"
    "action open() effect: door_open = {<>}; end action\n"
    "proc twice($n)\n"
    "  if <$n> in name then open(); end if\n"
    "end proc\n"
    "name = {<\"a|b\">, <\"c\">};\n"
    "door_open = {<>};\n"
    "test <$x> in name;\n"
    "open();\n"
    "name = {};\n";

}  // namespace

TEST_CASE("run features: the initial state in hovers, and its cache") {
  Workspace workspace;
  const Document& doc = workspace.open("untitled:p", 1, kProgram);
  const Analysis& analysis = workspace.analysis(doc);
  ProgramStates states;
  const StateLookup state = states.state(doc.uri(), analysis, workspace.generation(), nullptr);
  REQUIRE(state.view);
  CHECK(state.view->kind == StateView::Kind::kInitial);
  // Computed once per generation: the same view comes back.
  CHECK(states.state(doc.uri(), analysis, workspace.generation(), nullptr).view == state.view);

  const std::string text = doc.text();
  const std::string name = hover_value(analysis, offset_of(text, "name["), state);
  CHECK(name.find("It ends before the statement at line 10, which calls an action or procedure") !=
        std::string::npos);
  // `|` is escaped in a table cell; `name = {}` after the call did not run.
  CHECK(name.find("| \"a\\|b\" |\n| \"c\" |\n\n2 tuples") != std::string::npos);
  const std::string door = hover_value(analysis, offset_of(text, "door_open;"), state);
  CHECK(door.find("`true` (`{<>}`)") != std::string::npos);

  // A top-level test: a pattern variable that is not a global is existential.
  const std::string test = hover_value(analysis, offset_of(text, "in name;"), state);
  CHECK(test.find("**Value of this test.** `true` in the initial state. Witnesses:\n"
                  "- `$x = \"a|b\"`\n- `$x = \"c\"`") != std::string::npos);
  // Inside a procedure the parameter is bound by the call: not evaluated.
  const std::string cond = hover_value(analysis, offset_of(text, "in name then"), state);
  CHECK(cond.find("Not evaluated: it uses `$n`") != std::string::npos);
}

TEST_CASE("run features: the last run is preferred; a program with errors has no state") {
  Workspace workspace;
  Document& doc = workspace.open("untitled:p", 1, kProgram);
  ProgramStates states;
  auto last = std::make_shared<LastRun>();
  last->run_id = 4;
  last->ok = true;
  last->steps = 3;
  last->relations["name"] = {{"z"}};
  last->relations["gone"] = {{"x"}};
  const StateLookup state =
      states.state(doc.uri(), workspace.analysis(doc), workspace.generation(), last);
  REQUIRE(state.view);
  CHECK(state.view->kind == StateView::Kind::kLastRun);
  CHECK(state.view->description == "Final state of run 4 (completed, 3 steps).");
  const std::string name =
      hover_value(workspace.analysis(doc), offset_of(doc.text(), "name["), state);
  CHECK(name.find("| \"z\" |") != std::string::npos);

  doc.apply_change(std::nullopt, std::string(kProgram) + "undeclared += {<\"a\">};\n",
                   Encoding::kUtf16);
  workspace.changed();
  const Analysis& broken = workspace.analysis(doc);
  const StateLookup none = states.state(doc.uri(), broken, workspace.generation(), last);
  CHECK_FALSE(none.view);
  CHECK(none.unavailable == "the program has errors");
  CHECK(hover_value(broken, offset_of(doc.text(), "name["), none)
            .find("*Value unavailable: the program has errors.*") != std::string::npos);
}

TEST_CASE("run features: value tables stop after max_rows") {
  yagi::runtime::TupleSet tuples;
  for (int i = 0; i < 5; ++i) tuples.insert({std::to_string(i), "x"});
  const std::string table = value_table(tuples, 2, 3);
  CHECK(table.rfind("| 1 | 2 |\n|---|---|\n| \"0\" | \"x\" |", 0) == 0);
  CHECK(table.find("\"3\"") == std::string::npos);
  CHECK(table.find("… and 2 more") != std::string::npos);
}

TEST_CASE("run features: code lenses for procedures, the program and top-level tests") {
  Workspace workspace;
  const Document& doc = workspace.open("untitled:p", 1, kProgram);
  const json lenses = code_lenses(workspace.analysis(doc), doc.uri(), Encoding::kUtf16);
  REQUIRE(lenses.size() == 3);
  CHECK(lenses[0]["command"]["arguments"][0] ==
        json{{"uri", "untitled:p"}, {"procedure", "twice"}, {"parameters", {"$n"}}});
  CHECK(lenses[1]["command"]["title"] == "▶ Run program");
  CHECK(lenses[1]["range"]["start"]["line"] == 6);
  CHECK(lenses[2]["command"]["arguments"][0]["expression"] == "<$x> in name");
}
