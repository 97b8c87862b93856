// prepareRename and rename: edits across includes and across the programs of the workspace,
// `$` handling, invalid names and clashes.

#include <doctest/doctest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "cross_file.hpp"
#include "protocol/jsonrpc.hpp"
#include "rename.hpp"
#include "uri.hpp"
#include "workspace.hpp"
#include "workspace_index.hpp"

using namespace yagi::lsp;
using yagi::Encoding;
namespace fs = std::filesystem;

namespace {

struct RenameDir {
  fs::path root;
  RenameDir() {
    root = fs::temp_directory_path() / ("yagi-lsp-rename-" + std::to_string(::getpid()) + "-" +
                                        std::to_string(reinterpret_cast<uintptr_t>(this)));
    fs::create_directories(root);
  }
  ~RenameDir() { fs::remove_all(root); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(root / name, std::ios::binary) << text;
    return (root / name).string();
  }
  std::string uri(const std::string& name) const { return uri_of_path((root / name).string()); }
};

uint32_t at(const std::string& text, const std::string& needle, int n = 0) {
  size_t pos = text.find(needle);
  while (n-- > 0) pos = text.find(needle, pos + 1);
  REQUIRE(pos != std::string::npos);
  return static_cast<uint32_t>(pos);
}

/// Applies LSP edits (UTF-16 positions) to `text`.
std::string apply(std::string text, const json& edits) {
  std::vector<std::pair<uint32_t, uint32_t>> spans;
  std::vector<std::string> replacements;
  const yagi::LineIndex lines(text);
  for (const json& e : edits) {
    const auto pos = [&](const json& p) {
      return lines.offset(text, yagi::Position{p["line"], p["character"]}, Encoding::kUtf16);
    };
    spans.emplace_back(pos(e["range"]["start"]), pos(e["range"]["end"]));
    replacements.push_back(e["newText"]);
  }
  for (size_t i = spans.size(); i-- > 0;) {  // edits are in document order
    text.replace(spans[i].first, spans[i].second - spans[i].first, replacements[i]);
  }
  return text;
}

/// The message of the RequestFailed error `f` throws ("" when it does not throw).
template <typename F>
std::string refusal(F f) {
  try {
    f();
  } catch (const protocol::RequestError& e) {
    CHECK(e.code() == protocol::ErrorCode::kRequestFailed);
    return e.what();
  }
  return "";
}

const std::string kLib =
    "fluent greeted[String];\n"
    "fluent seen[String];\n"
    "// Greets $who.\n"
    "action greet($who)\n"
    "precondition: not (<$who> in greeted);\n"
    "effect: greeted += <$who>;\n"
    "end action\n"
    "proc wave($to)\n"
    "  $n = \"1\";\n"
    "  greet($to);\n"
    "end proc\n"
    "exogenous-event rang($bell)\n"
    "  seen += <$bell>;\n"
    "end exogenous-event\n";

const std::string kMain =
    "@include \"lib.y\";\n"
    "$g = \"x\";\n"
    "greet(\"ä\");\n"
    "proc uses_global($p)\n"
    "  greet($g);\n"
    "  greet($p);\n"
    "end proc\n"
    "proc no_global($q)\n"
    "  greet($q);\n"
    "end proc\n";

}  // namespace

TEST_CASE("rename: a relation across an include, as `changes`") {
  RenameDir d;
  d.write("lib.y", kLib);
  Workspace ws;
  WorkspaceIndex index;
  const Document& main = ws.open(d.uri("main.y"), 3, kMain + "test <\"a\"> in greeted;\n");
  const json edit =
      rename(ws, index, main, at(main.text(), "greeted"), "welcomed", Encoding::kUtf16, false);
  REQUIRE(edit.contains("changes"));
  CHECK(edit["changes"].size() == 2);
  const std::string lib_after = apply(kLib, edit["changes"][d.uri("lib.y")]);
  CHECK(lib_after.find("greeted") == std::string::npos);
  CHECK(lib_after.find("fluent welcomed[String];") != std::string::npos);
  CHECK(lib_after.find("not (<$who> in welcomed)") != std::string::npos);
  CHECK(apply(main.text(), edit["changes"][d.uri("main.y")]).find("in welcomed;") !=
        std::string::npos);
}

TEST_CASE("rename: documentChanges carry the versions of open documents") {
  RenameDir d;
  d.write("lib.y", kLib);
  Workspace ws;
  WorkspaceIndex index;
  const Document& main = ws.open(d.uri("main.y"), 7, kMain);
  const json edit =
      rename(ws, index, main, at(main.text(), "greet("), "hello", Encoding::kUtf16, true);
  REQUIRE(edit["documentChanges"].size() == 2);
  // By path: lib.y (from disk, version null), then main.y (open, version 7).
  CHECK(edit["documentChanges"][0]["textDocument"] ==
        json{{"uri", d.uri("lib.y")}, {"version", nullptr}});
  CHECK(edit["documentChanges"][1]["textDocument"] ==
        json{{"uri", d.uri("main.y")}, {"version", 7}});
  CHECK(edit["documentChanges"][0]["edits"].size() == 2);  // declaration, call in wave
  CHECK(edit["documentChanges"][1]["edits"].size() == 4);
}

TEST_CASE("rename: variables with or without `$`; the doc comment is left alone") {
  Workspace ws;
  WorkspaceIndex index;
  const Document& doc = ws.open("untitled:lib", 1, kLib);
  for (const std::string name : {"$person", "person"}) {
    const json edit = rename(ws, index, doc, at(kLib, "$who", 2), name, Encoding::kUtf16, false);
    const json& edits = edit["changes"]["untitled:lib"];
    REQUIRE(edits.size() == 3);
    CHECK(edits[0]["newText"] == "$person");
    const std::string after = apply(kLib, edits);
    CHECK(after.find("action greet($person)") != std::string::npos);
    CHECK(after.find("// Greets $who.") != std::string::npos);
    CHECK(after.find("greeted += <$person>") != std::string::npos);
  }
}

TEST_CASE("rename: invalid and reserved names are refused") {
  Workspace ws;
  WorkspaceIndex index;
  const Document& doc = ws.open("untitled:lib", 1, kLib);
  const uint32_t relation = at(kLib, "greeted");
  const uint32_t variable = at(kLib, "$who", 1);  // the first is in the doc comment
  const auto rn = [&](uint32_t offset, const std::string& name) {
    return refusal([&] { rename(ws, index, doc, offset, name, Encoding::kUtf16, false); });
  };
  CHECK(rn(relation, "2x").find("not a valid name") != std::string::npos);
  CHECK(rn(relation, "a-b").find("not a valid name") != std::string::npos);
  CHECK(rn(relation, "_x").find("not a valid name") != std::string::npos);
  CHECK(rn(relation, "").find("empty") != std::string::npos);
  CHECK(rn(relation, "$x").find("not a valid name") != std::string::npos);
  CHECK(rn(relation, "if") == "`if` is a reserved word");
  CHECK(rn(relation, "exogenous-event").find("not a valid name") != std::string::npos);
  CHECK(rn(variable, "$").find("empty") != std::string::npos);
  CHECK(rn(variable, "$1").find("not a valid name") != std::string::npos);
  CHECK(rn(variable, "$if").empty());  // `$if` is a variable token like any other
  CHECK(rn(at(kLib, "String"), "x").find("no relation, action") != std::string::npos);
  CHECK(invalid_name_reason("for", false).empty());  // `for` is not reserved (spec 1)
}

TEST_CASE("rename: clashes in each namespace") {
  Workspace ws;
  WorkspaceIndex index;
  const Document& doc = ws.open("untitled:lib", 1, kLib);
  const auto rn = [&](const std::string& needle, const std::string& name, int n = 0) {
    return refusal(
        [&] { rename(ws, index, doc, at(kLib, needle, n), name, Encoding::kUtf16, false); });
  };
  CHECK(rn("greeted", "seen") ==
        "cannot rename to `seen`: the fluent `seen` is already declared at untitled:lib:2:8");
  CHECK(rn("greeted", "greet").empty());  // relations and callables are separate (spec 4)
  CHECK(rn("greet(", "wave").find("the procedure `wave`") != std::string::npos);
  CHECK(rn("wave", "greet").find("the action `greet`") != std::string::npos);
  CHECK(rn("rang", "greet").empty());  // events have their own namespace
  CHECK(rn("greet(", "rang").empty());
  CHECK(rn("greeted", "greeted").empty());  // the same name: no clash with itself
  // Variables: another variable of the same declaration clashes, one of another does not.
  CHECK(rn("$to", "$n").find("the local variable `$n`") != std::string::npos);
  CHECK(rn("$to", "$who").empty());
  CHECK(rn("$bell", "who").empty());
}

TEST_CASE("rename: variables and globals") {
  RenameDir d;
  d.write("lib.y", kLib);
  Workspace ws;
  WorkspaceIndex index;
  const Document& main = ws.open(d.uri("main.y"), 1, kMain);
  const auto rn = [&](const std::string& needle, const std::string& name, int n = 0) {
    return refusal(
        [&] { rename(ws, index, main, at(kMain, needle, n), name, Encoding::kUtf16, false); });
  };
  // $p's procedure reads the global $g: renaming $p to $g would capture it.
  CHECK(rn("$p", "$g").find("the global variable `$g`") != std::string::npos);
  // $q's procedure does not read $g: shadowing it is harmless.
  CHECK(rn("$q", "$g").empty());
  // The global renamed to the parameter of a procedure that reads it: captured.
  CHECK(rn("$g", "$p").find("the parameter `$p`") != std::string::npos);
  CHECK(rn("$g", "$q").empty());
  const json edit = rename(ws, index, main, at(kMain, "$g"), "glob", Encoding::kUtf16, false);
  CHECK(edit["changes"][d.uri("main.y")].size() == 2);
}

TEST_CASE("rename: other programs of the workspace that include the declaring file") {
  RenameDir d;
  d.write("lib.y", kLib);
  d.write("main.y", kMain);
  d.write("other.y", "@include \"lib.y\";\nfluent welcomed[String];\ntest <\"a\"> in greeted;\n");
  d.write("unrelated.y", "fluent greeted[String];\ngreeted = {};\n");
  WorkspaceIndex index;
  index.start({d.root.string()}, Encoding::kUtf16, nullptr);
  index.wait();
  Workspace ws;
  const Document& lib = ws.open(d.uri("lib.y"), 2, kLib);
  const json edit = rename(ws, index, lib, at(kLib, "greet("), "hello", Encoding::kUtf16, false);
  CHECK(edit["changes"].size() == 2);  // lib.y and main.y
  CHECK(edit["changes"][d.uri("main.y")].size() == 4);
  // References of `greeted` from lib.y reach other.y, not the unrelated file.
  const json refs =
      workspace_references(ws, index, lib, at(kLib, "greeted"), true, Encoding::kUtf16);
  REQUIRE(refs.size() == 4);
  CHECK(refs[3]["uri"] == d.uri("other.y"));
  CHECK(workspace_references(ws, index, lib, at(kLib, "greeted"), false, Encoding::kUtf16).size() ==
        3);
  // other.y declares `welcomed`: renaming `greeted` to it clashes there.
  CHECK(refusal([&] {
          rename(ws, index, lib, at(kLib, "greeted"), "welcomed", Encoding::kUtf16, false);
        }).find("other.y:2:8") != std::string::npos);
}

TEST_CASE("prepareRename: range and placeholder; keywords, literals and whitespace") {
  Workspace ws;
  const Document& doc = ws.open("untitled:lib", 1, kLib);
  const Analysis& a = ws.analysis(doc);
  const json name = prepare_rename(a, at(kLib, "greet(") + 2, Encoding::kUtf16);
  CHECK(name["placeholder"] == "greet");
  CHECK(name["range"] == json{{"start", {{"line", 3}, {"character", 7}}},
                              {"end", {{"line", 3}, {"character", 12}}}});
  CHECK(prepare_rename(a, at(kLib, "$who", 1), Encoding::kUtf16)["placeholder"] == "$who");
  CHECK(refusal([&] {
          prepare_rename(a, at(kLib, "precondition") + 3, Encoding::kUtf16);
        }).find("`precondition` is a keyword") != std::string::npos);
  CHECK(refusal([&] {
          prepare_rename(a, at(kLib, "exogenous-event") + 12, Encoding::kUtf16);
        }).find("`exogenous-event` is a keyword") != std::string::npos);
  CHECK(prepare_rename(a, at(kLib, "\"1\"") + 1, Encoding::kUtf16).is_null());    // a string
  CHECK(prepare_rename(a, at(kLib, "  greet") + 1, Encoding::kUtf16).is_null());  // whitespace
  CHECK(prepare_rename(a, at(kLib, "Greets"), Encoding::kUtf16).is_null());       // a comment
  CHECK(prepare_rename(a, 100000, Encoding::kUtf16).is_null());                   // past the end
}

TEST_CASE("rename: a program with syntax errors renames what resolved") {
  Workspace ws;
  WorkspaceIndex index;
  const std::string text =
      "fluent f[String];\n"
      "proc p($x)\n"
      "  f += <$x>;\n"
      "  if then\n"  // broken
      "end proc\n"
      "f = {<\"a\">;\n";  // broken
  const Document& doc = ws.open("untitled:broken", 1, text);
  const json edit = rename(ws, index, doc, at(text, "f["), "g", Encoding::kUtf16, false);
  const json& edits = edit["changes"]["untitled:broken"];
  CHECK(edits.size() >= 2);
  for (const json& e : edits) CHECK(e["newText"] == "g");
  CHECK(refusal([&] {
          rename(ws, index, doc, at(text, "then"), "g", Encoding::kUtf16, false);
        }).find("no relation") != std::string::npos);
  CHECK(refusal([&] {
          prepare_rename(ws.analysis(doc), at(text, "then"), Encoding::kUtf16);
        }).find("`then` is a keyword") != std::string::npos);
}
