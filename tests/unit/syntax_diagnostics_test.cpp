// Syntax diagnostics: one understandable diagnostic per error region, in document order.

#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "yagi/diagnostics/diagnostic.hpp"
#include "yagi/source/source.hpp"
#include "yagi/syntax/syntax_diagnostics.hpp"
#include "yagi/syntax/syntax_tree.hpp"

namespace fs = std::filesystem;

namespace {

struct Reported {
  std::string code;
  uint32_t line = 0;    // 1-based
  uint32_t column = 0;  // 1-based, bytes
  uint32_t end_line = 0;
  uint32_t end_column = 0;
  std::string message;
  yagi::ByteRange bytes;
};

std::vector<Reported> diagnose(const std::string& text) {
  yagi::SourceManager sources;
  const yagi::FileId id = sources.add("test.y", text);
  const auto tree = yagi::syntax::SyntaxTree::parse(text);
  yagi::DiagnosticList list;
  yagi::syntax::syntax_diagnostics(tree, sources.file(id), list);
  std::vector<Reported> out;
  for (const yagi::Diagnostic& d : list.all()) {
    CHECK(d.range.file == id);
    CHECK(d.severity == yagi::Severity::kError);
    const yagi::Position start = sources.start_of(d.range);
    const yagi::Position end = sources.end_of(d.range);
    out.push_back(
        {d.code, start.line, start.column, end.line, end.column, d.message, d.range.bytes});
  }
  return out;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::string describe(const std::vector<Reported>& all) {
  std::string out;
  for (const Reported& r : all) {
    out += std::to_string(r.line) + ":" + std::to_string(r.column) + " " + r.code + " " +
           r.message + "\n";
  }
  return out;
}

// The first (only) diagnostic of `text`, which must have exactly one.
Reported only(const std::string& text) {
  const auto all = diagnose(text);
  INFO(describe(all));
  REQUIRE(all.size() == 1);
  return all[0];
}

bool is_valid_utf8(const std::string& s) {
  for (size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    const size_t n = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
    if (n == 0 || i + n > s.size()) return false;
    for (size_t k = 1; k < n; ++k) {
      if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return false;
    }
    i += n;
  }
  return true;
}

// What every result must satisfy, whatever the input: ranges inside the text, document
// order, and non-empty valid UTF-8 messages.
void check_well_formed(const std::string& text, const std::vector<Reported>& all) {
  uint32_t previous = 0;
  for (const Reported& r : all) {
    CHECK(r.bytes.begin <= r.bytes.end);
    CHECK(r.bytes.end <= text.size());
    CHECK(r.bytes.begin >= previous);
    previous = r.bytes.begin;
    CHECK_FALSE(r.message.empty());
    CHECK(is_valid_utf8(r.message));
  }
}

const char* const kTenErrors =
    "fluent f[String];\n"
    "fluent g[{\"a\", \"b\"}]\n"
    "proc p1() f += {\"a\"} end proc\n"
    "proc p2() while f == {} do f; end proc\n"
    "proc p3() test f == ; end proc\n"
    "proc p4() f += {\"a\",}; end proc\n"
    "proc p5() if f == {} then f end if end proc\n"
    "proc p6() pick <$x> from f such f; end proc\n"
    "proc p7() x(\"a\" \"b\"); end proc\n"
    "proc p8() $v = ; end proc\n"
    "proc p9() foreach <$x> in f do f; end proc\n"
    "proc ok() f; end proc\n";

}  // namespace

TEST_CASE("a text without syntax errors has no diagnostics") {
  CHECK(diagnose("").empty());
  CHECK(diagnose("// only a comment\n/* and a block comment */").empty());
  CHECK(diagnose("fluent f[String];\nf += {\"ä漢😀\"}; // ä漢😀\n").empty());
}

TEST_CASE("valid samples have no syntax diagnostics") {
  size_t files = 0;
  for (const auto& entry :
       fs::recursive_directory_iterator(fs::path(YAGI_SOURCE_DIR) / "samples")) {
    const auto ext = entry.path().extension();
    if (!entry.is_regular_file() || (ext != ".y" && ext != ".yagi")) continue;
    ++files;
    CAPTURE(entry.path().string());
    const auto all = diagnose(slurp(entry.path()));
    INFO(describe(all));
    CHECK(all.empty());
  }
  CHECK(files >= 6);
}

TEST_CASE("a missing `end while` gives exactly one diagnostic, at the `while`") {
  const Reported d = only(
      "fluent f[String];\n"
      "proc p()\n"
      "  while f == {} do\n"
      "    f += {\"a\"};\n"
      "end proc\n"
      "proc q()\n"
      "  f;\n"
      "end proc\n");
  CHECK(d.code == "E003");
  CHECK(d.message == "`while` at 3:3 is not closed: expected `end while`");
  CHECK(d.line == 3);
  CHECK(d.column == 3);
  CHECK(d.end_column == 8);  // the keyword
}

TEST_CASE("every closable construct names its closer") {
  struct Case {
    const char* text;
    const char* message;
  };
  const Case cases[] = {
      {"fluent f[String];\nif f == {} then f;\n", "`if` at 2:1 is not closed: expected `end if`"},
      {"fluent f[String];\nforeach <$x> in f do f;\n",
       "`foreach` at 2:1 is not closed: expected `end for`"},
      {"fluent f[String];\nproc p() pick <$x> from f such f; end proc\n",
       "`pick` at 2:10 is not closed: expected `end pick`"},
      {"fluent f[String];\nchoose f; or f;\n",
       "`choose` at 2:1 is not closed: expected `end choose`"},
      {"fluent f[String];\nsearch f;\n", "`search` at 2:1 is not closed: expected `end search`"},
      {"fluent f[String];\naction a()\neffect:\n  f += {\"a\"};\nfluent g[String];\n",
       "`action` at 2:1 is not closed: expected `end action`"},
      {"fluent f[String];\nproc p()\n  f += {\"a\"};\nproc q() f; end proc\n",
       "`proc` at 2:1 is not closed: expected `end proc`"},
      {"fluent f[String];\nexogenous-event e() f += {\"a\"};\n",
       "`exogenous-event` at 2:1 is not closed: expected `end exogenous-event`"},
      {"fluent f[String];\nsense s() f == {}\n",
       "`sense` at 2:1 is not closed: expected `end sense`"},
  };
  for (const Case& c : cases) {
    const std::string text = c.text;
    CAPTURE(text);
    const Reported d = only(c.text);
    CHECK(d.code == "E003");
    CHECK(d.message == c.message);
  }
}

namespace {

/// The syntax diagnostics of `text` (with their fixes).
yagi::DiagnosticList syntax_of(const std::string& text) {
  yagi::SourceManager sources;
  const yagi::FileId id = sources.add("test.y", text);
  yagi::DiagnosticList list;
  yagi::syntax::syntax_diagnostics(yagi::syntax::SyntaxTree::parse(text), sources.file(id), list);
  return list;
}

/// `text` with the fix of its first E003 applied; nullopt when it has no E003.
std::optional<std::string> close_first(const std::string& text, std::string* title = nullptr) {
  const yagi::DiagnosticList list = syntax_of(text);
  for (const yagi::Diagnostic& d : list.all()) {
    if (d.code != "E003") continue;
    REQUIRE(d.fix);
    REQUIRE(d.fix->edits.size() == 1);
    if (title != nullptr) *title = d.fix->title;
    const yagi::TextEdit& e = d.fix->edits[0];
    std::string out = text;
    out.replace(e.range.bytes.begin, e.range.bytes.end - e.range.bytes.begin, e.new_text);
    return out;
  }
  return std::nullopt;
}

}  // namespace

TEST_CASE("an unclosed construct's diagnostic carries the fix that closes it") {
  const char* texts[] = {
      "fluent f[String];\nif f == {} then f;\n",
      "fluent f[String];\nforeach <$x> in f do f;\n",
      "fluent f[String];\nproc p() pick <$x> from f such f; end proc\n",
      "fluent f[String];\nchoose f; or f;\n",
      "fluent f[String];\nsearch f;\n",
      "fluent f[String];\naction a()\neffect:\n  f += {\"a\"};\nfluent g[String];\n",
      "fluent f[String];\nproc p()\n  f += {\"a\"};\nproc q() f; end proc\n",
      "fluent f[String];\nexogenous-event e() f += {\"a\"};\n",
      "fluent f[String];\nsense s() f == {}\n",
      "fluent f[String];\nproc p()\n  if f == {} then\n    f;\n  else\n    f;\nproc q()\n  f;\nend "
      "proc\n",
      "fluent f[String];\r\nproc p()\r\n  while f == {} do\r\n    f; // c\r\nend proc\r\n",
      "fluent f[String];\nproc p() f; end whil\nproc q() f; end proc\n",
      "proc p()\n  if true then\n    test true;",
  };
  for (const char* t : texts) {
    std::string text = t;
    CAPTURE(text);
    int closed = 0;
    while (std::optional<std::string> next = close_first(text)) {
      text = *next;
      REQUIRE(++closed < 5);
    }
    CHECK(closed > 0);
    CHECK(syntax_of(text).empty());
  }

  std::string title;
  CHECK(close_first("fluent f[String];\nproc p()\n  while f == {} do\n    f; // c\nend proc\n",
                    &title) ==
        "fluent f[String];\nproc p()\n  while f == {} do\n    f; // c\n  end while\nend proc\n");
  CHECK(title == "add the missing `end while`");
  CHECK(close_first(
            "fluent f[String];\r\nproc p()\r\n  while f == {} do\r\n    f;\r\nend proc\r\n") ==
        "fluent f[String];\r\nproc p()\r\n  while f == {} do\r\n    f;\r\n  end while\r\nend "
        "proc\r\n");
  CHECK(close_first("fluent f[String];\nproc p() f; end whil\nproc q() f; end proc\n", &title) ==
        "fluent f[String];\nproc p() f; end proc\nproc q() f; end proc\n");
  CHECK(title == "replace `end whil` with `end proc`");
}

TEST_CASE("two constructs unclosed at one point are both reported") {
  const auto all = diagnose(
      "fluent f[String];\nproc p()\n  if f == {} then\n    f;\n  else\n    f;\n"
      "proc q()\n  f;\nend proc\n");
  INFO(describe(all));
  REQUIRE(all.size() == 2);
  CHECK(all[0].message == "`proc` at 2:1 is not closed: expected `end proc`");
  CHECK(all[1].message == "`if` at 3:3 is not closed: expected `end if`");
}

TEST_CASE("a missing `;` is named by what it ends and placed after the previous token") {
  struct Case {
    const char* text;
    const char* message;
    uint32_t line;
    uint32_t column;
  };
  const Case cases[] = {
      {"fluent f[String];\nf += {\"a\"}\nf;\n", "expected `;` after the statement", 2, 11},
      {"fluent f[String]\nfluent g;\n", "expected `;` after the declaration", 1, 17},
      {"fact f[String]\nf;\n", "expected `;` after the declaration", 1, 15},
      {"fluent f[String];\naction a() precondition: f == {}\neffect: f += {\"a\"}; end action\n",
       "expected `;` after the precondition", 2, 33},
      {"action a()\nsignal: \"go\"\nend action\n", "expected `;` after the signal", 2, 13},
      {"@include \"x.y\"\nfluent g;\n", "expected `;` after the include", 1, 15},
      // The statement runs on into the next line: the `;` is missing at the end of the first.
      {"fluent f[String];\nproc p()\n  f += {\"a\"}\n  f -= {\"b\"};\nend proc\n",
       "expected `;` after the statement", 3, 13},
  };
  for (const Case& c : cases) {
    const std::string text = c.text;
    CAPTURE(text);
    const Reported d = only(c.text);
    CHECK(d.code == "E002");
    CHECK(d.message == c.message);
    CHECK(d.line == c.line);
    CHECK(d.column == c.column);
  }
}

TEST_CASE("other missing tokens say what is expected and after what") {
  struct Case {
    const char* text;
    const char* message;
  };
  const Case cases[] = {
      {"fluent f[String];\ntest f == ;\n", "expected an operand after `==`"},
      {"$v = ;\n", "expected a value after `=`"},
      {"$v = \"a\" + ;\n", "expected a value after `+`"},
      {"x(\"a\";\nf;\n", "expected `)` to close the `(` at 1:2"},
      {"fluent f[String];\ntest (f == {};\n", "expected `)` to close the `(` at 2:6"},
      {"fluent f[String];\nf += {\"a\";\n", "expected `}` to close the `{` at 2:6"},
      {"fluent f[String;\n", "expected `]` to close the `[` at 1:9"},
  };
  for (const Case& c : cases) {
    const std::string text = c.text;
    CAPTURE(text);
    const Reported d = only(c.text);
    CHECK(d.code == "E002");
    CHECK(d.message == c.message);
  }
}

TEST_CASE("a construct header without its keyword: `then`, `do`, `such`") {
  struct Case {
    const char* text;
    const char* message;
    uint32_t line;
    uint32_t column;
  };
  const Case cases[] = {
      {"fluent f[String];\nif f == {} f; end if\n", "expected `then` after the condition of `if`",
       2, 11},
      {"fluent f[String];\nproc p()\n  if f == {}\n    f;\n  end if\nend proc\n",
       "expected `then` after the condition of `if`", 3, 13},
      {"fluent f[String];\nwhile f == {} f; end while\n",
       "expected `do` after the condition of `while`", 2, 14},
      {"fluent f[String];\nforeach <$x> in f f; end for\n",
       "expected `do` after the set of `foreach`", 2, 18},
  };
  for (const Case& c : cases) {
    const std::string text = c.text;
    CAPTURE(text);
    const Reported d = only(c.text);
    CHECK(d.code == "E002");
    CHECK(d.message == c.message);
    CHECK(d.line == c.line);
    CHECK(d.column == c.column);
  }
}

TEST_CASE("missing commas and empty blocks") {
  CHECK(only("fluent f[{\"a\" \"b\"}];\n").message == "expected `,` before `\"b\"`");
  CHECK(only("proc p($x $y) f; end proc\n").message == "expected `,` before `$y`");
  CHECK(only("x(\"a\" \"b\");\n").message == "expected `,` after `\"a\"`");
  CHECK(only("fluent f[String];\nif f == {} then end if\nf;\n").message ==
        "expected a statement after `then`: a block cannot be empty");
  CHECK(only("fluent f[String];\nwhile f == {} do end while\n").message ==
        "expected a statement after `do`: a block cannot be empty");
  CHECK(only("fluent f[String];\nproc p()\n  if f == {} then f; else end if\nend proc\n").message ==
        "expected a statement after `else`: a block cannot be empty");
}

TEST_CASE("unexpected tokens are quoted") {
  const Reported paren = only("fluent f[String];\ntest f == {}) and f == {};\nf;\n");
  CHECK(paren.code == "E001");
  CHECK(paren.message == "unexpected `)`");
  CHECK(paren.line == 2);
  CHECK(paren.column == 13);
  CHECK(only(")\nfluent g;\n").message == "unexpected `)`");
  CHECK(only("fluent f[String];\nf += {\"a\",};\n").message == "unexpected `,`");
  CHECK(only("fluent f[String];\nf += ;\n").message == "expected a set after `+=`");
}

TEST_CASE("a garbage line is one diagnostic covering the line's garbage") {
  const Reported d = only(
      "fluent f[String];\nproc p()\n  f += {\"a\"};\n  ) this is $$ garbage ++ ;\n"
      "  f -= {\"b\"};\nend proc\n");
  CHECK(d.code == "E001");
  CHECK(d.message == "unexpected `)`");
  CHECK(d.line == 4);
  CHECK(d.column == 3);
  CHECK(d.end_line == 4);
  CHECK(d.end_column == 26);
}

TEST_CASE("an error region over several lines is trimmed to its first line") {
  const std::string text =
      "fluent f[String];\nproc p( f; end proc\nproc q() f; end proc\nproc r() f; end proc\n";
  const Reported d = only(text);
  CHECK(d.code == "E001");
  CHECK(d.message == "unexpected `f`");
  CHECK(d.line == 2);
  CHECK(d.end_line == 2);
}

TEST_CASE("stray, misplaced and misspelt `end`s and keywords") {
  const Reported stray = only("fluent f[String];\nf;\nend while\nf;\n");
  CHECK(stray.code == "E001");
  CHECK(stray.message == "unexpected `end while`");
  CHECK(stray.line == 3);
  CHECK(only("fluent f[String];\nproc p()\n  f;\n  end while\n  f;\nend proc\nf;\n").message ==
        "unexpected `end while`: `proc` at 2:1 expects `end proc`");
  CHECK(only("fluent f[String];\nproc p()\n  if f == {} then\n    f;\n  end while\nend proc\n")
            .message == "unexpected `end while`: `if` at 3:3 expects `end if`");
  // A misspelt keyword: the stray `end while` it leaves behind is not reported again.
  const Reported typo =
      only("fluent f[String];\nproc p()\n  whille f == {} do\n    f;\n  end while\nend proc\n");
  CHECK(typo.message == "`whille` is not a keyword: did you mean `while`?");
  CHECK(typo.line == 3);
  CHECK(only("fluen f[String];\nf;\n").message ==
        "`fluen` is not a keyword: did you mean `fluent`?");
  // A misspelt closer leaves its construct unclosed; what it breaks after is not reported.
  const Reported closer = only("fluent f[String];\nproc p() f; end whil\nproc q() f; end proc\n");
  CHECK(closer.message == "`proc` at 2:1 is not closed: expected `end proc`");
}

TEST_CASE("an ERROR running into the end of the file") {
  const Reported d = only("proc p1() f += {\"a\"}");
  CHECK(d.code == "E001");
  CHECK(d.message == "unexpected end of file: `proc` at 1:1 is incomplete");
}

TEST_CASE("unterminated strings and what follows them on their line") {
  const char* const kSignal =
      "fluent f[String];\naction a()\nsignal: \"go;\nend action\nproc q()\n  f;\nend proc\n";
  const Reported d = only(kSignal);  // the MISSING ";" after it is not reported
  CHECK(d.code == "E004");
  CHECK(d.message == "unterminated string: a closing `\"` is missing");
  CHECK(d.line == 3);
  CHECK(d.column == 9);
  CHECK(d.end_column == 13);
  // The ERROR starting before the string on its line is its consequence too.
  CHECK(only("fluent f[String];\nf += {\"a};\nf;\n").code == "E004");
  CHECK(only("\"").code == "E004");
  CHECK(only("$v = \"abc").code == "E004");
}

TEST_CASE("unterminated block comments") {
  const Reported d = only(
      "fluent f[String];\nproc p()\n  f += {\"a\"};\nend proc\n/* unclosed comment\n"
      "proc q()\n  f;\nend proc\n");
  CHECK(d.code == "E005");
  CHECK(d.message == "unterminated comment: `*/` is missing");
  CHECK(d.line == 5);
  CHECK(only("/*").code == "E005");
  CHECK(only("/*/").code == "E005");
  CHECK(only("fluent f[String];\n/* a */ /* b\nf;\n").column == 9);
  CHECK(diagnose("/**/ /* x */ // /*\n").empty());
}

TEST_CASE("ten unrelated syntax errors give about ten diagnostics, each on its line") {
  const auto all = diagnose(kTenErrors);
  INFO(describe(all));
  CHECK(all.size() >= 9);
  CHECK(all.size() <= 12);
  std::map<uint32_t, int> per_line;
  for (const Reported& r : all) ++per_line[r.line];
  for (uint32_t line = 2; line <= 11; ++line) {
    CAPTURE(line);
    CHECK(per_line[line] == 1);
  }
  CHECK(per_line.count(1) == 0);
  CHECK(per_line.count(12) == 0);
  check_well_formed(kTenErrors, all);
}

TEST_CASE("diagnostics are appended in document order after what the list holds") {
  yagi::SourceManager sources;
  const yagi::FileId id = sources.add("a.y", kTenErrors);
  const auto tree = yagi::syntax::SyntaxTree::parse(kTenErrors);
  yagi::DiagnosticList list;
  list.error("E999", {id, {0, 1}}, "already there");
  yagi::syntax::syntax_diagnostics(tree, sources.file(id), list);
  REQUIRE(list.size() >= 10);
  CHECK(list.all()[0].code == "E999");
  for (size_t i = 2; i < list.size(); ++i) {
    CHECK(list.all()[i - 1].range.bytes.begin <= list.all()[i].range.bytes.begin);
  }
}

TEST_CASE("quoted text is escaped, truncated and valid UTF-8") {
  const auto garbage = diagnose(")\x01\xFF abc\n");
  REQUIRE_FALSE(garbage.empty());
  check_well_formed(")\x01\xFF abc\n", garbage);
  const Reported long_string =
      only("fluent f[String];\n\"a very long string literal that goes on\";\nf;\n");
  CHECK(long_string.message == "unexpected `\"a very long string …`");
  // A string may span lines; its line break is written as \n inside the message.
  CHECK(only("fluent f[String];\nf += {\"a\"} \"multi\nline\" ;\n").message ==
        "unexpected `\"multi\\nline\"`");
}

TEST_CASE("garbage input never crashes") {
  const std::string empty;
  CHECK(diagnose(empty).empty());
  std::mt19937 rng(12345);
  for (int round = 0; round < 20; ++round) {
    std::string bytes(1 + rng() % 4000, '\0');
    for (char& c : bytes) c = static_cast<char>(rng() % 256);
    check_well_formed(bytes, diagnose(bytes));
  }
  // Something that looks like a binary file: an ELF-like header, NULs and a symbol table.
  std::string binary =
      "\x7F"
      "ELF\x02\x01\x01";
  binary += std::string(64, '\0');
  for (int i = 0; i < 200; ++i) binary += "_ZN4yagi6syntax" + std::to_string(i) + '\0' + "\x90\xC3";
  check_well_formed(binary, diagnose(binary));
  // Mutations of a valid sample, so the trees have realistic ERROR shapes.
  const std::string sample = slurp(fs::path(YAGI_SOURCE_DIR) / "samples" / "hello.y");
  const char* const junk[] = {";", ")", "end", "end while", "\"", "/*", "{", "then", "\xFF", "😀"};
  for (int round = 0; round < 200; ++round) {
    std::string text = sample;
    for (int edit = 0; edit < 3; ++edit) {
      const size_t at = rng() % (text.size() + 1);
      if (rng() % 2 == 0) {
        text.erase(at, rng() % 8);
      } else {
        text.insert(at, junk[rng() % std::size(junk)]);
      }
    }
    const auto all = diagnose(text);
    check_well_formed(text, all);
    if (yagi::syntax::SyntaxTree::parse(text).has_errors()) CHECK_FALSE(all.empty());
  }
}

TEST_CASE("a 10 MB file with 10,000 errors: one diagnostic each, in bounded time") {
  // Six kinds of error, each in its own procedure among valid statements.
  const char* const errors[] = {"f += {\"a\"}\n",    "test f == ;\n",          "f += {\"a\",};\n",
                                "x(\"a\" \"b\");\n", "if f == {} f; end if\n", ") garbage ++ ;\n"};
  std::string body;
  for (int i = 0; i < 40; ++i) body += "  f += {\"v" + std::to_string(i) + "\"};\n";
  std::string text = "fluent f[String];\n";
  std::set<uint32_t> error_lines;
  uint32_t line = 2;
  for (int i = 0; text.size() < 10'000'000; ++i) {
    const bool with_error = i < 10000;
    text += "proc p" + std::to_string(i) + "()\n" + body + "  ";
    if (with_error) {
      text += errors[i % std::size(errors)];
      error_lines.insert(line + 41);
    }
    text += "  f;\nend proc\n";
    line += 43 + (with_error ? 1 : 0);
  }
  REQUIRE(text.size() >= 10'000'000);
  const auto started = std::chrono::steady_clock::now();
  yagi::SourceManager sources;
  const yagi::FileId id = sources.add("big.y", text);
  const auto tree = yagi::syntax::SyntaxTree::parse(text);
  yagi::DiagnosticList list;
  yagi::syntax::syntax_diagnostics(tree, sources.file(id), list);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  MESSAGE("10 MB, 10,000 errors: parse and diagnose in " << seconds << " s");
  CHECK(list.size() == 10000);
  std::set<uint32_t> reported_lines;
  for (const yagi::Diagnostic& d : list.all())
    reported_lines.insert(sources.start_of(d.range).line);
  CHECK(reported_lines == error_lines);
  CHECK(seconds < 60);  // generous: a quadratic walk would take hours
}

// Data-driven cases: tests/fixtures/syntax/NAME.y and NAME.expected, one diagnostic a line as
// `LINE:COLUMN CODE MESSAGE` (1-based, byte columns), in document order.
TEST_CASE("fixtures under tests/fixtures/syntax") {
  const fs::path dir = fs::path(YAGI_SOURCE_DIR) / "tests" / "fixtures" / "syntax";
  std::vector<fs::path> inputs;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".y") inputs.push_back(entry.path());
  }
  std::sort(inputs.begin(), inputs.end());
  REQUIRE(inputs.size() >= 10);
  for (const fs::path& input : inputs) {
    CAPTURE(input.filename().string());
    fs::path expected_path = input;
    expected_path.replace_extension(".expected");
    REQUIRE(fs::exists(expected_path));
    CHECK(describe(diagnose(slurp(input))) == slurp(expected_path));
  }
}
