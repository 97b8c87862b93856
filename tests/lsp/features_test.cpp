#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "completion.hpp"
#include "diagnostics.hpp"
#include "folding.hpp"
#include "formatting.hpp"
#include "hover.hpp"
#include "navigation.hpp"
#include "symbols.hpp"
#include "uri.hpp"
#include "workspace.hpp"

using namespace yagi::lsp;
using yagi::Encoding;

namespace {

const char* kLib =
    "// Everyone greeted so far.\n"
    "fluent greeted[{\"ä\", \"漢字\", \"world\"}];\n"
    "\n"
    "// Greets $who, once.\n"
    "action greet($who)\n"
    "precondition: not (<$who> in greeted);\n"
    "effect: greeted += <$who>;\n"
    "signal: \"say \" + $who;\n"
    "end action\n";

const char* kMain =
    "@include \"lib.y\";\n"
    "greet(\"漢字\");\n"
    "test <\"漢字\"> in greeted;\n"
    "if <\"ä\"> in greeted then\n"
    "  greet(\"world\");\n"
    "end if\n";

struct TempDir {
  std::filesystem::path path;
  TempDir() {
    path = std::filesystem::temp_directory_path() /
           ("yagi-lsp-test-" + std::to_string(::getpid()) + "-" +
            std::to_string(reinterpret_cast<uintptr_t>(this)));
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name, std::ios::binary) << text;
    return (path / name).string();
  }
};

/// The byte offset of the n-th occurrence of `needle` in `text`.
uint32_t at(const std::string& text, const std::string& needle, int n = 0) {
  size_t pos = text.find(needle);
  while (n-- > 0) pos = text.find(needle, pos + 1);
  REQUIRE(pos != std::string::npos);
  return static_cast<uint32_t>(pos);
}

}  // namespace

TEST_CASE("features: include resolved from disk; hover, definition, references across files") {
  TempDir dir;
  const std::string lib = dir.write("lib.y", kLib);
  Workspace ws;
  const Document& main = ws.open(uri_of_path((dir.path / "main.y").string()), 1, kMain);
  const Analysis& a = ws.analysis(main);
  CHECK(to_lsp_diagnostics(a, DocsLinks{}, Encoding::kUtf16).empty());

  const json h = hover(a, at(kMain, "greeted"), Encoding::kUtf16);
  const std::string text = h["contents"]["value"];
  CHECK(text.find("fluent greeted[{\"ä\", \"漢字\", \"world\"}]") != std::string::npos);
  CHECK(text.find("column 1: 3 values") != std::string::npos);
  CHECK(text.find("Everyone greeted so far.") != std::string::npos);
  // `test <"漢字"> in greeted;`: the name starts after 16 UTF-16 units.
  CHECK(h["range"]["start"] == json{{"line", 2}, {"character", 15}});

  const json d = definition(a, at(kMain, "greet("), Encoding::kUtf16);
  CHECK(d["uri"] == uri_of_path(lib));
  CHECK(d["range"]["start"] == json{{"line", 4}, {"character", 7}});

  const json refs = references(a, at(kMain, "greet(", 1), true, Encoding::kUtf16);
  CHECK(refs.size() == 3);  // the declaration and two calls
  CHECK(references(a, at(kMain, "greet("), false, Encoding::kUtf16).size() == 2);
  CHECK(document_highlight(a, at(kMain, "greet("), Encoding::kUtf16).size() == 2);

  CHECK(hover(a, at(kMain, "test"), Encoding::kUtf16).is_null());
}

TEST_CASE("features: an open buffer of an included file wins over the disk") {
  TempDir dir;
  dir.write("lib.y", kLib);
  Workspace ws;
  const Document& main = ws.open(uri_of_path((dir.path / "main.y").string()), 1, kMain);
  ws.open(uri_of_path((dir.path / "lib.y").string()), 1, "fluent other[String];\n");
  const json diags =
      to_lsp_diagnostics(ws.analysis(main), DocsLinks{"file:///docs/"}, Encoding::kUtf16);
  REQUIRE_FALSE(diags.empty());
  CHECK(diags[0]["code"] == "E021");
  CHECK(diags[0]["source"] == "yagi");
  CHECK(diags[0]["severity"] == 1);
  CHECK(diags[0]["codeDescription"]["href"] ==
        "file:///docs/diagnostics.md#e021-undeclared-callable");
}

TEST_CASE("features: lint findings are published with a link to their rule page") {
  Workspace ws;
  const Document& doc = ws.open("untitled:lint", 1,
                                "fluent f[String];\naction unused($x)\neffect: f += <$x>;\n"
                                "end action\nf = {<\"a\">};\n");
  const json diags =
      to_lsp_diagnostics(ws.analysis(doc), DocsLinks{"https://x/"}, Encoding::kUtf16);
  bool found = false;
  for (const json& d : diags) {
    const std::string code = d["code"];
    if (code.front() != 'L') continue;
    found = true;
    CHECK(d["codeDescription"]["href"] == "https://x/rules/" + code + ".md");
  }
  CHECK(found);
}

TEST_CASE("features: document symbols, folding ranges, completion") {
  Workspace ws;
  const std::string text = std::string(kLib) + "proc main()\n  greet(\"ä\");\nend proc\n";
  const Document& doc = ws.open("untitled:sym", 1, text);
  const Analysis& a = ws.analysis(doc);

  const json symbols = document_symbols(a, Encoding::kUtf16);
  REQUIRE(symbols.size() == 3);
  CHECK(symbols[0]["name"] == "greeted");
  CHECK(symbols[0]["children"][0]["name"] == "column 1");
  CHECK(symbols[1]["name"] == "greet");
  CHECK(symbols[1]["children"][0]["name"] == "$who");
  // The action's sections follow its parameters, each selected at its keyword.
  REQUIRE(symbols[1]["children"].size() == 4);
  CHECK(symbols[1]["children"][1]["name"] == "precondition");
  CHECK(symbols[1]["children"][1]["selectionRange"]["start"] ==
        json{{"line", 5}, {"character", 0}});
  CHECK(symbols[1]["children"][2]["name"] == "effect");
  CHECK(symbols[1]["children"][3]["name"] == "signal");
  CHECK(symbols[1]["children"][3]["range"]["start"]["line"] == 7);
  CHECK(symbols[2]["name"] == "main");

  const json folds = folding_ranges(a, Encoding::kUtf16);
  REQUIRE(folds.size() == 2);
  CHECK(folds[0] == json{{"startLine", 4}, {"endLine", 8}});
  CHECK(folds[1] == json{{"startLine", 9}, {"endLine", 11}});

  const json items = completion(a, at(text, "greet(\"ä\")"), Encoding::kUtf16)["items"];
  bool snippet = false, relation = false, keyword = false, foreign_variable = false;
  for (const json& item : items) {
    if (item["label"] == "greet") snippet = item["insertText"] == "greet(${1:\\$who})";
    if (item["label"] == "greeted") relation = true;
    if (item["label"] == "search") keyword = true;
    if (item["label"] == "$who") foreign_variable = true;  // $who belongs to greet, not main
  }
  CHECK(snippet);
  CHECK(relation);
  CHECK(keyword);
  CHECK_FALSE(foreign_variable);
  bool own_variable = false;
  const json in_greet = completion(a, at(text, "effect"), Encoding::kUtf16)["items"];
  for (const json& item : in_greet) {
    own_variable = own_variable || item["label"] == "$who";
  }
  CHECK(own_variable);
}

TEST_CASE("features: completion keeps what matches the typed word, capped and marked incomplete") {
  Workspace ws;
  std::string text;
  for (int i = 0; i < 300; ++i) text += "fluent grid" + std::to_string(i) + "[String];\n";
  text += "proc main()\n  gr";
  const Document& doc = ws.open("untitled:many", 1, text);
  const Analysis& a = ws.analysis(doc);
  const json typed = completion(a, static_cast<uint32_t>(text.size()), Encoding::kUtf16);
  CHECK(typed["isIncomplete"] == true);
  CHECK(typed["items"].size() == 200);
  for (const json& item : typed["items"]) {
    const std::string label = item["label"];
    CHECK(label.rfind("gr", 0) == 0);  // all 300 relations match `gr`, no keyword does
  }
  // A longer word narrows the list below the cap (letters in order, as editors filter).
  const std::string longer = text + "id299";
  const Document& doc2 = ws.open("untitled:many2", 1, longer);
  const json narrowed =
      completion(ws.analysis(doc2), static_cast<uint32_t>(longer.size()), Encoding::kUtf16);
  CHECK(narrowed["isIncomplete"] == false);
  REQUIRE(narrowed["items"].size() == 1);
  CHECK(narrowed["items"][0]["label"] == "grid299");
}

TEST_CASE("features: completion inside a tuple offers the domain values of the column") {
  Workspace ws;
  const std::string text =
      "fluent on[{\"A\", \"B\"}][{\"ä\", \"漢字\", \"table\"}];\n"
      "test <\"A\", \"table\"> in on;\n"
      "on += <\"B\", \"ä\">;\n";
  const Document& doc = ws.open("untitled:dom", 1, text);
  const Analysis& a = ws.analysis(doc);
  // Inside `"table"` of the test's pattern: column 2, the element's range is replaced.
  const json second = completion(a, at(text, "table\">") + 1, Encoding::kUtf16)["items"];
  REQUIRE(second.size() == 3);
  CHECK(second[0]["label"] == "\"ä\"");
  CHECK(second[1]["label"] == "\"漢字\"");
  CHECK(second[2]["detail"] == "column 2 of on");
  CHECK(second[0]["textEdit"]["range"] == json{{"start", {{"line", 1}, {"character", 11}}},
                                               {"end", {{"line", 1}, {"character", 18}}}});
  // Inside `"B"` of the assignment: column 1.
  const json first = completion(a, at(text, "B\", \"ä\">"), Encoding::kUtf16)["items"];
  REQUIRE(first.size() == 2);
  CHECK(first[0]["label"] == "\"A\"");
  // Outside a tuple: the general list.
  CHECK(completion(a, 0, Encoding::kUtf16)["items"].size() > 30);
}

TEST_CASE("features: formatting returns edits that produce the formatted text") {
  Workspace ws;
  const std::string text = "fluent   f[String] ;\nf = {<\"漢字\">};\n";
  Document& doc = ws.open("untitled:fmt", 1, text);
  const json edits = format_document(doc, json{{"tabSize", 2}}, Encoding::kUtf16);
  REQUIRE_FALSE(edits.empty());
  // Apply back to front through the document itself.
  for (auto it = edits.rbegin(); it != edits.rend(); ++it) {
    const json& r = (*it)["range"];
    doc.apply_change(TextRange{{r["start"]["line"], r["start"]["character"]},
                               {r["end"]["line"], r["end"]["character"]}},
                     (*it)["newText"], Encoding::kUtf16);
  }
  CHECK(doc.text() == "fluent f[String];\nf = {<\"漢字\">};\n");
  CHECK(format_document(doc, json::object(), Encoding::kUtf16).empty());
  Document& broken = ws.open("untitled:broken", 1, "fluent f[String\n");
  CHECK(format_document(broken, json::object(), Encoding::kUtf16).empty());
}

TEST_CASE("uri: file URIs round-trip through percent-encoding") {
  CHECK(uri_of_path("/a b/ä.y") == "file:///a%20b/%C3%A4.y");
  CHECK(path_of_uri("file:///a%20b/%C3%A4.y") == "/a b/ä.y");
  CHECK(path_of_uri("untitled:1") == "untitled:1");
}
