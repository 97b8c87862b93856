// Semantic tokens (classification, UTF-16 lengths, relative encoding, delta edits), signature
// help and selection ranges of the server layer.

#include <doctest/doctest.h>

#include <random>

#include "selection_range.hpp"
#include "semantic_tokens.hpp"
#include "signature_help.hpp"
#include "workspace.hpp"

using namespace yagi::lsp;
using yagi::ByteRange;
using yagi::Encoding;

namespace {

const char* kProgram =
    "fluent at[{\"a\", \"b\"}];\n"
    "fact road[{\"a\", \"b\"}][{\"a\", \"b\"}];\n"
    "// Drives to $to.\n"
    "action goto($to)\n"
    "precondition: exists <$from> in at such <$from, $to> in road;\n"
    "effect: at = {<$to>};\n"
    "signal: \"goto \" + $to;\n"
    "end action\n"
    "action look() external ($seen)\n"
    "signal: \"look\";\n"
    "end action\n"
    "exogenous-event arrived($where)\n"
    "  at = {<$where>};\n"
    "end exogenous-event\n"
    "proc tour($x)\n"
    "  goto($x);\n"
    "  look();\n"
    "end proc\n"
    "$g = \"a\";\n"
    "tour($g);\n";

struct Seen {
  std::string text;
  TokenType type;
  uint32_t modifiers;
  friend bool operator==(const Seen&, const Seen&) = default;
};

[[maybe_unused]] std::ostream& operator<<(std::ostream& os, const Seen& s) {
  return os << s.text << ":" << static_cast<uint32_t>(s.type) << ":" << s.modifiers;
}

/// The tokens with the text they cover (for ASCII lines, where columns are bytes).
std::vector<Seen> seen(const std::string& text, const std::vector<SemanticToken>& tokens) {
  yagi::LineIndex lines(text);
  std::vector<Seen> out;
  for (const SemanticToken& t : tokens) {
    out.push_back(
        {text.substr(lines.line_start(t.line) + t.column, t.length), t.type, t.modifiers});
  }
  return out;
}

constexpr uint32_t kDecl = kModDeclaration;
constexpr uint32_t kRo = kModReadonly;

uint32_t at(const std::string& text, const std::string& needle, int n = 0) {
  size_t pos = text.find(needle);
  while (n-- > 0) pos = text.find(needle, pos + 1);
  REQUIRE(pos != std::string::npos);
  return static_cast<uint32_t>(pos);
}

/// Applies LSP semantic token edits to `data`.
std::vector<uint32_t> apply_edits(std::vector<uint32_t> data, const std::vector<TokenEdit>& edits) {
  for (auto it = edits.rbegin(); it != edits.rend(); ++it) {
    const auto begin = data.begin() + it->start;
    data.erase(begin, begin + it->delete_count);
    data.insert(data.begin() + it->start, it->data.begin(), it->data.end());
  }
  return data;
}

}  // namespace

TEST_CASE("semantic tokens: every resolved occurrence, classified") {
  Workspace ws;
  const Document& doc = ws.open("untitled:tokens", 1, kProgram);
  const Analysis& a = ws.analysis(doc);
  using T = TokenType;
  const std::vector<Seen> expected{
      {"at", T::kFluent, kDecl},
      {"road", T::kFact, kDecl | kRo},
      {"goto", T::kAction, kDecl},
      {"$to", T::kParameter, kDecl},
      {"$from", T::kVariable, kDecl},
      {"at", T::kFluent, 0},
      {"$from", T::kVariable, 0},
      {"$to", T::kParameter, 0},
      {"road", T::kFact, kRo},
      {"at", T::kFluent, 0},
      {"$to", T::kParameter, 0},
      {"$to", T::kParameter, 0},
      {"look", T::kSettingAction, kDecl},
      {"$seen", T::kParameter, kDecl},
      {"arrived", T::kEvent, kDecl},
      {"$where", T::kParameter, kDecl},
      {"at", T::kFluent, 0},
      {"$where", T::kParameter, 0},
      {"tour", T::kProcedure, kDecl},
      {"$x", T::kParameter, kDecl},
      {"goto", T::kAction, 0},
      {"$x", T::kParameter, 0},
      {"look", T::kSettingAction, 0},
      {"$g", T::kVariable, kDecl},
      {"tour", T::kProcedure, 0},
      {"$g", T::kVariable, 0},
  };
  CHECK(seen(kProgram, semantic_tokens(a, Encoding::kUtf16)) == expected);

  // A range: only the tokens overlapping it.
  const uint32_t begin = at(kProgram, "proc tour");
  const std::vector<SemanticToken> part =
      semantic_tokens(a, Encoding::kUtf16, ByteRange{begin, at(kProgram, "end proc")});
  CHECK(seen(kProgram, part) == std::vector<Seen>(expected.begin() + 18, expected.begin() + 23));
}

TEST_CASE("semantic tokens: lengths and columns in the negotiated encoding") {
  // ä is 2 bytes, 1 UTF-16 unit; 😀 is 4 bytes, 2 UTF-16 units, 1 code point.
  const std::string text = "fluent f[String];\nf = {<\"ä😀\">}; f += <\"😀\">;\n";
  Workspace ws;
  const Analysis& a = ws.analysis(ws.open("untitled:utf16", 1, text));
  const std::vector<SemanticToken> utf16 = semantic_tokens(a, Encoding::kUtf16);
  REQUIRE(utf16.size() == 3);
  CHECK(utf16[2].line == 1);
  CHECK(utf16[2].column == 15);  // `f = {<"ä😀">}; ` is 15 UTF-16 units
  CHECK(utf16[2].length == 1);
  const std::vector<SemanticToken> utf8 = semantic_tokens(a, Encoding::kUtf8);
  CHECK(utf8[2].column == 18);
  const std::vector<SemanticToken> utf32 = semantic_tokens(a, Encoding::kUtf32);
  CHECK(utf32[2].column == 14);
}

TEST_CASE("semantic tokens: relative encoding") {
  const std::vector<SemanticToken> tokens{
      {0, 7, 2, TokenType::kFluent, kDecl},   {2, 0, 4, TokenType::kAction, 0},
      {2, 5, 3, TokenType::kParameter, 0},    {2, 12, 3, TokenType::kParameter, 0},
      {5, 3, 1, TokenType::kVariable, kDecl},
  };
  CHECK(encode_tokens(tokens) == std::vector<uint32_t>{0, 7, 2, 0, 1,  //
                                                       2, 0, 4, 2, 0,  //
                                                       0, 5, 3, 6, 0,  //
                                                       0, 7, 3, 6, 0,  //
                                                       3, 3, 1, 7, 1});
  CHECK(encode_tokens({}).empty());
}

TEST_CASE("semantic tokens: delta edits turn the old array into the new one") {
  CHECK(token_edits({1, 2, 3}, {1, 2, 3}).empty());
  std::vector<TokenEdit> e = token_edits({1, 2, 3, 4, 5}, {1, 2, 9, 4, 5});
  REQUIRE(e.size() == 1);
  CHECK(e[0].start == 2);
  CHECK(e[0].delete_count == 1);
  CHECK(e[0].data == std::vector<uint32_t>{9});
  e = token_edits({1, 1, 1}, {1, 1, 1, 1});  // prefix and suffix may not overlap
  REQUIRE(e.size() == 1);
  CHECK(e[0].delete_count == 0);
  CHECK(e[0].data == std::vector<uint32_t>{1});
  e = token_edits({}, {4, 5});
  REQUIRE(e.size() == 1);
  CHECK(e[0].start == 0);
  CHECK(e[0].data == std::vector<uint32_t>{4, 5});

  std::mt19937 random(7);
  for (int round = 0; round < 2000; ++round) {
    std::vector<uint32_t> before(random() % 12), after(random() % 12);
    for (uint32_t& v : before) v = static_cast<uint32_t>(random() % 3);
    for (uint32_t& v : after) v = static_cast<uint32_t>(random() % 3);
    const std::vector<TokenEdit> edits = token_edits(before, after);
    CHECK(edits.size() <= 1);
    for (const TokenEdit& edit : edits) CHECK(edit.start + edit.delete_count <= before.size());
    CHECK(apply_edits(before, edits) == after);
  }
}

TEST_CASE("semantic tokens: the cache answers edits against its last result, else full") {
  Workspace ws;
  Document& doc = ws.open("untitled:delta", 1, "fluent f[String];\nf;\n");
  SemanticTokensCache cache;
  const json first = cache.full(doc.uri(), ws.analysis(doc), Encoding::kUtf16);
  REQUIRE(first["data"].size() == 10);
  const std::string id = first["resultId"];

  doc.apply_change(TextRange{{1, 0}, {1, 0}}, "fluent g[String];\ng;\n", Encoding::kUtf16);
  ws.changed();
  const json delta = cache.delta(doc.uri(), id, ws.analysis(doc), Encoding::kUtf16);
  REQUIRE(delta.contains("edits"));
  CHECK(delta["resultId"] != id);
  std::vector<TokenEdit> edits;
  for (const json& e : delta["edits"]) {
    edits.push_back(TokenEdit{e["start"].get<uint32_t>(), e["deleteCount"].get<uint32_t>(),
                              e["data"].get<std::vector<uint32_t>>()});
  }
  const json full =
      SemanticTokensCache::range(ws.analysis(doc), ByteRange{0, 1000}, Encoding::kUtf16);
  CHECK(apply_edits(first["data"].get<std::vector<uint32_t>>(), edits) ==
        full["data"].get<std::vector<uint32_t>>());

  // Unchanged: no edits. A stale or unknown id: the full result.
  const json same = cache.delta(doc.uri(), delta["resultId"], ws.analysis(doc), Encoding::kUtf16);
  CHECK(same["edits"].empty());
  const json stale = cache.delta(doc.uri(), id, ws.analysis(doc), Encoding::kUtf16);
  CHECK(stale["data"] == full["data"]);
  CHECK_FALSE(stale.contains("edits"));
  cache.forget(doc.uri());
  CHECK(cache.delta(doc.uri(), stale["resultId"], ws.analysis(doc), Encoding::kUtf16)
            .contains("data"));
}

TEST_CASE("semantic tokens: a document with syntax errors keeps what resolved") {
  Workspace ws;
  const std::string text = "fluent f[String];\nproc p($a)\n  f += <$a>\nend proc\nf;\n";
  const Analysis& a = ws.analysis(ws.open("untitled:broken", 1, text));
  const std::vector<Seen> got = seen(text, semantic_tokens(a, Encoding::kUtf16));
  CHECK(std::find(got.begin(), got.end(), Seen{"p", TokenType::kProcedure, kDecl}) != got.end());
  CHECK(std::find(got.begin(), got.end(), Seen{"f", TokenType::kFluent, 0}) != got.end());
}

TEST_CASE("signature help: parameters, doc comment and the active parameter") {
  const std::string text = std::string(kProgram) + "tour(\"a\");\ngoto(\"b\", \n";
  Workspace ws;
  const Document& doc = ws.open("untitled:sig", 1, text);
  const Analysis& a = ws.analysis(doc);
  json help = signature_help(a, doc, at(text, "goto(\"b\"") + 5);
  REQUIRE(help.is_object());
  CHECK(help["activeParameter"] == 0);
  const json& sig = help["signatures"][0];
  CHECK(sig["label"] == "goto($to)");
  CHECK(sig["documentation"]["value"] == "Drives to $to.");
  CHECK(sig["parameters"] == json::parse(R"([{"label": [5, 8]}])"));
  // After the comma of the incomplete call at the end: the second (absent) parameter.
  help = signature_help(a, doc, static_cast<uint32_t>(text.size() - 1));
  REQUIRE(help.is_object());
  CHECK(help["activeParameter"] == 1);

  help = signature_help(a, doc, at(text, "$g);") + 1);
  REQUIRE(help.is_object());
  CHECK(help["signatures"][0]["label"] == "tour($x)");
  CHECK_FALSE(help["signatures"][0].contains("documentation"));

  // A setting action shows its external variables too.
  const std::string look = "action look() external ($seen)\nsignal: \"l\";\nend action\nlook(";
  const Document& ldoc = ws.open("untitled:look", 1, look);
  help = signature_help(ws.analysis(ldoc), ldoc, static_cast<uint32_t>(look.size()));
  REQUIRE(help.is_object());
  CHECK(help["signatures"][0]["label"] == "look() external ($seen)");
  CHECK(help["signatures"][0]["parameters"].empty());

  // Not in a call, or an unknown name: null.
  CHECK(signature_help(a, doc, 0).is_null());
  const std::string unknown = "nothing(\"a\", ";
  const Document& udoc = ws.open("untitled:unknown", 1, unknown);
  CHECK(signature_help(ws.analysis(udoc), udoc, static_cast<uint32_t>(unknown.size())).is_null());
}

TEST_CASE("selection ranges: nested objects, innermost first, in UTF-16") {
  const std::string text = "fluent f[String];\nf = {<\"😀\", $x>};\n";
  Workspace ws;
  const Document& doc = ws.open("untitled:sel", 1, text);
  // `$x` starts at UTF-16 column 12 of line 1 (😀 counts 2).
  const json out =
      selection_ranges(doc, json::parse(R"([{"line": 1, "character": 13}])"), Encoding::kUtf16);
  REQUIRE(out.size() == 1);
  const json& inner = out[0];
  CHECK(inner["range"] == json::parse(R"({"start": {"line": 1, "character": 12},
                                          "end": {"line": 1, "character": 14}})"));
  CHECK(inner["parent"]["range"]["start"]["character"] == 5);  // the tuple `<"😀", $x>`
  json last = inner;
  int depth = 1;
  while (last.contains("parent")) {
    last = json(last["parent"]);
    ++depth;
  }
  CHECK(depth >= 5);
  CHECK(last["range"] == json::parse(R"({"start": {"line": 0, "character": 0},
                                         "end": {"line": 2, "character": 0}})"));
}

TEST_CASE("semantic tokens and signature help: broken texts keep the invariants") {
  const std::string program = kProgram;
  for (size_t cut = 0; cut < program.size(); cut += 23) {
    const std::string text = program.substr(0, cut) + program.substr(cut + 3);
    Workspace ws;
    const Document& doc = ws.open("untitled:cut", 1, text);
    const Analysis& a = ws.analysis(doc);
    const std::vector<SemanticToken> tokens = semantic_tokens(a, Encoding::kUtf16);
    for (size_t i = 0; i < tokens.size(); ++i) {
      CHECK(tokens[i].length > 0);
      if (i > 0) {
        const SemanticToken& p = tokens[i - 1];
        CHECK((p.line < tokens[i].line ||
               (p.line == tokens[i].line && p.column + p.length <= tokens[i].column)));
      }
    }
    for (uint32_t offset = 0; offset <= text.size(); offset += 11) {
      const json help = signature_help(a, doc, offset);
      CHECK((help.is_null() || help["signatures"].size() == 1));
    }
  }
}
