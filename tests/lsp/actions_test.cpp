// Code actions, range formatting, settings and inlay hints (docs/lsp.md).

#include <doctest/doctest.h>

#include <algorithm>

#include "code_actions.hpp"
#include "diagnostics.hpp"
#include "formatting.hpp"
#include "inlay_hints.hpp"
#include "settings.hpp"
#include "workspace.hpp"

using namespace yagi::lsp;
using yagi::ByteRange;
using yagi::Encoding;
using yagi::LineIndex;
using yagi::Position;

namespace {

/// `edits` (LSP TextEdits in `encoding`) applied to `text`.
std::string apply(const std::string& text, const json& edits, Encoding encoding) {
  const LineIndex lines(text);
  std::vector<std::tuple<uint32_t, uint32_t, std::string>> byte_edits;
  for (const json& e : edits) {
    const Position start{e["range"]["start"]["line"], e["range"]["start"]["character"]};
    const Position end{e["range"]["end"]["line"], e["range"]["end"]["character"]};
    byte_edits.emplace_back(lines.offset(text, start, encoding), lines.offset(text, end, encoding),
                            e["newText"].get<std::string>());
  }
  std::sort(byte_edits.begin(), byte_edits.end(),
            [](const auto& a, const auto& b) { return std::get<0>(a) > std::get<0>(b); });
  std::string out = text;
  for (const auto& [begin, end, new_text] : byte_edits) out.replace(begin, end - begin, new_text);
  return out;
}

/// The edits of a code action's WorkspaceEdit for `uri` (checked to carry `version`).
json edits_of(const json& action, const std::string& uri, int version) {
  const json& changes = action["edit"]["documentChanges"];
  REQUIRE(changes.size() == 1);
  CHECK(changes[0]["textDocument"]["uri"] == uri);
  CHECK(changes[0]["textDocument"]["version"] == version);
  return changes[0]["edits"];
}

const json* find_action(const json& actions, const std::string& title) {
  for (const json& a : actions) {
    if (a["title"] == title) return &a;
  }
  return nullptr;
}

std::vector<std::string> codes(const Analysis& analysis) {
  std::vector<std::string> out;
  for (const json& d : to_lsp_diagnostics(analysis, DocsLinks{}, Encoding::kUtf16)) {
    out.push_back(d["code"]);
  }
  return out;
}

bool has(const std::vector<std::string>& list, const std::string& item) {
  return std::find(list.begin(), list.end(), item) != list.end();
}

ByteRange whole(const std::string& text) { return {0, static_cast<uint32_t>(text.size())}; }

/// The code actions on the whole text of a document opened with `text`.
struct Opened {
  Workspace ws;
  Document* doc;
  explicit Opened(const std::string& text, const std::string& uri = "untitled:a.y")
      : doc(&ws.open(uri, 3, text)) {}
  const Analysis& analysis() { return ws.analysis(*doc); }
  json actions(ByteRange range, CodeActionKinds kinds = {}) {
    return code_actions(analysis(), *doc, range, kinds, DocsLinks{}, Encoding::kUtf16);
  }
  /// The text after the action titled `title`, which must be offered for `range`.
  std::string after(const std::string& title, ByteRange range) {
    const json all = actions(range);
    const json* action = find_action(all, title);
    INFO(all.dump(2));
    REQUIRE(action != nullptr);
    return apply(doc->text(), edits_of(*action, doc->uri(), 3), Encoding::kUtf16);
  }
};

}  // namespace

// ------------------------------------------------------------------ settings

TEST_CASE("settings: defaults, every key, partial updates and bad types") {
  const Settings defaults;
  CHECK(defaults.inlay_hints);
  CHECK(defaults.workspace_trusted);
  CHECK_FALSE(defaults.lint_config_path);
  CHECK(defaults.run.choice == "random");

  const SettingsUpdate all = parse_settings(
      json::parse(
          R"({"lint": {"configPath": "cfg/yagi-lint.toml"}, "inlayHints": {"enabled": false},
                      "run": {"backend": "sim", "seed": 7, "choice": "first"},
                      "workspaceTrusted": false, "docsBaseUrl": "x"})"),
      defaults);
  CHECK(all.problems.empty());
  CHECK(all.settings.lint_config_path == "cfg/yagi-lint.toml");
  CHECK_FALSE(all.settings.inlay_hints);
  CHECK(all.settings.run.backend == "sim");
  CHECK(all.settings.run.seed == 7);
  CHECK(all.settings.run.choice == "first");
  CHECK_FALSE(all.settings.workspace_trusted);

  // Absent keys keep their values; null resets the optional ones.
  const SettingsUpdate some =
      parse_settings(json::parse(R"({"inlayHints": {"enabled": true}, "lint": {"configPath": null},
                                    "run": {"seed": null}})"),
                     all.settings);
  CHECK(some.problems.empty());
  CHECK(some.settings.inlay_hints);
  CHECK_FALSE(some.settings.lint_config_path);
  CHECK_FALSE(some.settings.run.seed);
  CHECK(some.settings.run.backend == "sim");
  CHECK_FALSE(some.settings.workspace_trusted);

  // Keys of the wrong type are ignored, each with a problem that names it.
  const SettingsUpdate bad =
      parse_settings(json::parse(R"({"inlayHints": {"enabled": "yes"}, "lint": 3,
                      "run": {"choice": "best", "seed": "x"}, "workspaceTrusted": 1})"),
                     defaults);
  CHECK(bad.settings == defaults);
  REQUIRE(bad.problems.size() == 5);
  CHECK(bad.problems[0].find("lint") != std::string::npos);
  CHECK(bad.problems[1].find("inlayHints.enabled") != std::string::npos);

  CHECK(parse_settings(json(nullptr), all.settings).settings == all.settings);
}

TEST_CASE("settings: the section of didChangeConfiguration") {
  CHECK(configuration_section(json::parse(R"({"settings": {"yagi": {"a": 1}, "b": 2}})")) ==
        json::parse(R"({"a": 1})"));
  CHECK(configuration_section(json::parse(R"({"settings": {"inlayHints": {}}})")) ==
        json::parse(R"({"inlayHints": {}})"));
  CHECK(configuration_section(json::parse(R"({"settings": null})")).is_null());
  CHECK(configuration_section(json::parse("{}")).is_null());
}

// ------------------------------------------------------------------ code actions

TEST_CASE("code actions: a lint fix as a quick fix, preferred when safe") {
  const std::string text =
      "fluent f[{\"a\", \"b\"}];\n"
      "f += {\"a\"};;\n"
      "test <\"b\"> in f;\n";
  Opened o(text);
  REQUIRE(has(codes(o.analysis()), "L501"));
  const uint32_t stray = static_cast<uint32_t>(text.find(";;") + 1);
  const json actions = o.actions({stray, stray});
  const json* fix = find_action(actions, "remove the `;`");
  REQUIRE(fix != nullptr);
  CHECK((*fix)["kind"] == "quickfix");
  CHECK((*fix)["isPreferred"] == true);
  REQUIRE((*fix)["diagnostics"].size() == 1);
  CHECK((*fix)["diagnostics"][0]["code"] == "L501");
  CHECK(o.after("remove the `;`", {stray, stray}) ==
        "fluent f[{\"a\", \"b\"}];\nf += {\"a\"};\ntest <\"b\"> in f;\n");
  // Nothing for a range far from the finding.
  CHECK(find_action(o.actions({0, 3}), "remove the `;`") == nullptr);
}

TEST_CASE("code actions: an unsafe fix is offered, not preferred") {
  Opened o("fluent f[String];\nf += {\"a\"};\ntest true;\ntest <\"a\"> in f;\n");
  const json actions = o.actions(whole(o.doc->text()));
  const json* fix = nullptr;
  for (const json& a : actions) {
    if (a["diagnostics"][0]["code"] == "L503") fix = &a;
  }
  REQUIRE(fix != nullptr);
  CHECK(fix->value("isPreferred", false) == false);
  CHECK((*fix)["title"].get<std::string>().find("(unsafe)") != std::string::npos);
}

TEST_CASE("code actions: source.fixAll.yagi applies every safe fix, honouring context.only") {
  const std::string text =
      "fluent f[{\"a\", \"b\", \"a\"}];\n"
      "f += {\"a\"};;\n"
      "test <\"b\"> in f;\n"
      "test true;\n";
  Opened o(text);
  const json* all = nullptr;
  // Without `only`, fix-all comes next to a finding it fixes.
  const auto fix_all_in = [](const json& list) {
    return std::count_if(list.begin(), list.end(),
                         [](const json& a) { return a["kind"] == "source.fixAll.yagi"; });
  };
  CHECK(fix_all_in(o.actions({0, 0})) == 0);
  const uint32_t stray = static_cast<uint32_t>(text.find(";;") + 1);
  const json actions = o.actions({stray, stray});
  CHECK(fix_all_in(actions) == 1);
  for (const json& a : actions) {
    if (a["kind"] == "source.fixAll.yagi") all = &a;
  }
  REQUIRE(all != nullptr);
  CHECK((*all)["diagnostics"].size() == 2);  // L105 and L501; L503's fix is unsafe
  const std::string fixed = apply(text, edits_of(*all, o.doc->uri(), 3), Encoding::kUtf16);
  CHECK(fixed ==
        "fluent f[{\"a\", \"b\"}];\n"
        "f += {\"a\"};\n"
        "test <\"b\"> in f;\n"
        "test true;\n");

  CodeActionKinds source{std::vector<std::string>{"source"}};
  const json only_source = o.actions(whole(text), source);
  REQUIRE(only_source.size() == 1);
  CHECK(only_source[0]["kind"] == "source.fixAll.yagi");
  CodeActionKinds quick{std::vector<std::string>{"quickfix"}};
  for (const json& a : o.actions(whole(text), quick)) CHECK(a["kind"] == "quickfix");
  CodeActionKinds fix_all{std::vector<std::string>{"source.fixAll"}};
  CHECK(o.actions(whole(text), fix_all).size() == 1);
  CodeActionKinds other{std::vector<std::string>{"refactor"}};
  CHECK(o.actions(whole(text), other).empty());
}

TEST_CASE("code actions: declare an undeclared relation, columns inferred from its uses") {
  const std::string text =
      "fluent at[String];\n"
      "at += {\"kitchen\"};\n"
      "proc p()\n"
      "  location += {<\"kitchen\", \"r1\">};\n"
      "end proc\n"
      "test <\"hall\", _> in location;\n";
  Opened o(text);
  const uint32_t use = static_cast<uint32_t>(text.find("location"));
  const std::string fixed = o.after("declare the fluent `location`", {use, use});
  // After the last relation declaration before the first item that uses it (the procedure).
  CHECK(fixed ==
        "fluent at[String];\n"
        "fluent location[{\"kitchen\", \"hall\"}][{\"r1\"}];\n"
        "at += {\"kitchen\"};\n"
        "proc p()\n"
        "  location += {<\"kitchen\", \"r1\">};\n"
        "end proc\n"
        "test <\"hall\", _> in location;\n");
  Opened again(fixed);
  CHECK_FALSE(has(codes(again.analysis()), "E020"));
  // Two uses reported, one declaration offered.
  const auto e020 = codes(o.analysis());
  CHECK(std::count(e020.begin(), e020.end(), "E020") == 2);
  const json all = o.actions(whole(text));
  CHECK(std::count_if(all.begin(), all.end(), [](const json& a) {
          return a["title"] == "declare the fluent `location`";
        }) == 1);
}

TEST_CASE("code actions: a declaration goes above the first use when nothing is declared before") {
  const std::string text =
      "// Greets.\n"
      "seen += {<$x>};\n"
      "test <$y> in seen;\n";
  Opened o(text);
  const uint32_t use = static_cast<uint32_t>(text.find("seen"));
  const std::string fixed = o.after("declare the fluent `seen`", {use, use});
  // Variables say nothing about a column: `String`; the doc comment stays with its item.
  CHECK(fixed.substr(0, fixed.find("// Greets.")) == "fluent seen[String];\n");
  const uint32_t query = static_cast<uint32_t>(text.find("seen", use + 1));
  CHECK(o.after("declare the fluent `seen`", {query, query}).substr(0, 21) ==
        "fluent seen[String];\n");
}

TEST_CASE("code actions: declare an undeclared action for a call") {
  const std::string text =
      "fluent at[String];\n"
      "proc go($to)\n"
      "  goto(\"kitchen\", $to);\n"
      "end proc\n"
      "go(\"hall\");\n";
  Opened o(text);
  const uint32_t call = static_cast<uint32_t>(text.find("goto"));
  const std::string fixed = o.after("declare the action `goto`", {call, call + 4});
  CHECK(fixed ==
        "fluent at[String];\n"
        "\n"
        "action goto($a, $to)\n"
        "end action\n"
        "proc go($to)\n"
        "  goto(\"kitchen\", $to);\n"
        "end proc\n"
        "go(\"hall\");\n");
  Opened again(fixed);
  const auto after = codes(again.analysis());
  CHECK_FALSE(has(after, "E021"));
  CHECK_FALSE(has(after, "E023"));
  // A relation is not offered for a name that is a callable, nor an action for a relation.
  Opened clash("fluent f[String];\nf(\"a\");\n");
  for (const json& a : clash.actions(whole(clash.doc->text()))) {
    CHECK(a["title"].get<std::string>().find("declare") == std::string::npos);
  }
}

TEST_CASE("code actions: add the missing `end …` of an unclosed construct") {
  const std::string text =
      "fluent f[String];\n"
      "proc fill()\n"
      "  while f == {} do\n"
      "    f += {\"a\"}; // one\n"
      "end proc\n";
  Opened o(text);
  REQUIRE(has(codes(o.analysis()), "E003"));
  const uint32_t keyword = static_cast<uint32_t>(text.find("while"));
  const json actions = o.actions({keyword, keyword});
  const json* fix = find_action(actions, "add the missing `end while`");
  REQUIRE(fix != nullptr);
  CHECK((*fix)["diagnostics"][0]["code"] == "E003");
  CHECK((*fix)["isPreferred"] == true);
  const std::string fixed = o.after("add the missing `end while`", {keyword, keyword});
  CHECK(fixed ==
        "fluent f[String];\n"
        "proc fill()\n"
        "  while f == {} do\n"
        "    f += {\"a\"}; // one\n"
        "  end while\n"
        "end proc\n");
  Opened again(fixed);
  CHECK(codes(again.analysis()) == std::vector<std::string>{"L303"});  // `fill` is never called

  // At the end of the file, and with two constructs open: each gets its closer.
  const std::string open_two = "proc p()\n  if true then\n    test true;";
  Opened two(open_two);
  std::string step = two.after("add the missing `end if`", whole(open_two));
  CHECK(step == "proc p()\n  if true then\n    test true;\n  end if");
  Opened three(step);
  CHECK(three.after("add the missing `end proc`", whole(step)) ==
        "proc p()\n  if true then\n    test true;\n  end if\nend proc");

  // A misspelt closer is replaced.
  const std::string misspelt = "proc p()\n  test true;\nend prc\n";
  Opened m(misspelt);
  const json ms = m.actions(whole(misspelt));
  REQUIRE_FALSE(ms.empty());
  CHECK(apply(misspelt, edits_of(ms[0], m.doc->uri(), 3), Encoding::kUtf16) ==
        "proc p()\n  test true;\nend proc\n");
}

// ------------------------------------------------------------------ range formatting

TEST_CASE("range formatting: only the top-level items the range touches") {
  const std::string text =
      "fluent   f[String];\n"
      "proc p()\n"
      "f+={\"a\"};\n"
      "    test  <\"a\"> in f;\n"
      "end proc\n"
      "p( );\n";
  Workspace ws;
  const Document& doc = ws.open("untitled:r.y", 1, text);
  const uint32_t inside = static_cast<uint32_t>(text.find("test"));
  const json edits =
      format_document_range(doc, {inside, inside + 4}, json::object(), Encoding::kUtf16);
  REQUIRE_FALSE(edits.empty());
  for (const json& e : edits) {
    CHECK(e["range"]["start"]["line"] >= 1);
    CHECK(e["range"]["end"]["line"] <= 4);
  }
  CHECK(apply(text, edits, Encoding::kUtf16) ==
        "fluent   f[String];\n"
        "proc p()\n"
        "  f += {\"a\"};\n"
        "  test <\"a\"> in f;\n"
        "end proc\n"
        "p( );\n");
  // A range over two items formats both; a range on no item (or a broken file) nothing.
  const json two = format_document_range(doc, {0, inside}, json::object(), Encoding::kUtf16);
  CHECK(apply(text, two, Encoding::kUtf16).substr(0, 18) == "fluent f[String];\n");
  Workspace broken_ws;
  const Document& broken = broken_ws.open("untitled:b.y", 1, "fluent  f[String];\nproc p(\n");
  CHECK(format_document_range(broken, {0, 5}, json::object(), Encoding::kUtf16).empty());
}

// ------------------------------------------------------------------ inlay hints

TEST_CASE("inlay hints: parameter names at calls, UTF-16 positions, range, same-name variables") {
  const std::string text =
      "action goto($from, $to)\n"
      "signal: \"goto \" + $from + \" \" + $to;\n"
      "end action\n"
      "proc tour($to)\n"
      "  /* ä漢😀 */ goto(\"hall\" + \"x\", $to);\n"
      "end proc\n"
      "tour(\"kitchen\");\n";
  Opened o(text);
  const json hints = inlay_hints(o.analysis(), whole(text), Encoding::kUtf16);
  REQUIRE(hints.size() == 2);
  // `"hall"` is after `  /* ä漢😀 */ goto(`: 2 + 3 + 1 + 1 + 2 + 4 + 5 UTF-16 units.
  CHECK(hints[0]["position"] == json::parse(R"({"line": 4, "character": 18})"));
  CHECK(hints[0]["label"] == "$from:");
  CHECK(hints[0]["kind"] == 2);
  CHECK(hints[0]["paddingRight"] == true);
  // `$to` passed as `$to`: no hint; `tour("kitchen")` gets `$to:`.
  CHECK(hints[1]["label"] == "$to:");
  CHECK(hints[1]["position"] == json::parse(R"({"line": 6, "character": 5})"));
  // UTF-8 columns count bytes.
  const json utf8 = inlay_hints(o.analysis(), whole(text), Encoding::kUtf8);
  CHECK(utf8[0]["position"]["character"] == 2 + 3 + 2 + 3 + 4 + 4 + 5);
  // Only the requested range.
  const uint32_t last_line = static_cast<uint32_t>(text.find("tour(\""));
  const json tail =
      inlay_hints(o.analysis(), {last_line, static_cast<uint32_t>(text.size())}, Encoding::kUtf16);
  REQUIRE(tail.size() == 1);
  CHECK(tail[0]["label"] == "$to:");
}
