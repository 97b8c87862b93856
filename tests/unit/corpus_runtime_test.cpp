// Runs every tree-sitter corpus test (tree-sitter-yagi/test/corpus/*.txt) against the
// runtime our tools actually link (Debian's libtree-sitter 0.20.7). The CLI's `test` command
// checks the same files with the CLI's own, newer runtime; error recovery differs between
// runtime versions, so both must agree with the expected trees.

#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "yagi/syntax/syntax_tree.hpp"

namespace fs = std::filesystem;

namespace {

struct CorpusCase {
  std::string file;
  std::string name;
  std::string input;
  std::string expected;
};

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

bool is_rule(const std::string& line, char ch) {
  return line.size() >= 3 &&
         std::all_of(line.begin(), line.end(), [ch](char c) { return c == ch; });
}

// The corpus format: a `===` rule, the test name (and attribute lines), a `===` rule, the
// input, a `---` rule, the expected S-expression.
std::vector<CorpusCase> read_corpus(const fs::path& path) {
  std::vector<CorpusCase> cases;
  std::istringstream in(slurp(path));
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  size_t i = 0;
  while (i < lines.size()) {
    if (!is_rule(lines[i], '=')) {
      ++i;
      continue;
    }
    CorpusCase c;
    c.file = path.filename().string();
    c.name = lines[++i];
    bool skip = false;
    while (++i < lines.size() && !is_rule(lines[i], '=')) {
      skip = skip || lines[i] == ":skip";
    }
    ++i;
    std::string input;
    while (i < lines.size() && !is_rule(lines[i], '-')) input += lines[i++] + "\n";
    ++i;
    std::string expected;
    while (i < lines.size() && !is_rule(lines[i], '=')) expected += lines[i++] + "\n";
    // The CLI drops the blank line that separates the input from the `---` rule.
    while (!input.empty() && input.back() == '\n' && input.size() >= 2 &&
           input[input.size() - 2] == '\n') {
      input.pop_back();
    }
    if (!input.empty() && input.back() == '\n') input.pop_back();
    c.input = input;
    c.expected = expected;
    if (!skip) cases.push_back(c);
  }
  return cases;
}

std::string normalize(std::string sexp, bool keep_fields) {
  if (!keep_fields) sexp = std::regex_replace(sexp, std::regex(R"([a-z_]+: )"), "");
  sexp = std::regex_replace(sexp, std::regex(R"(\s+)"), " ");
  sexp = std::regex_replace(sexp, std::regex(R"(\( )"), "(");
  sexp = std::regex_replace(sexp, std::regex(R"( \))"), ")");
  const auto first = sexp.find_first_not_of(' ');
  const auto last = sexp.find_last_not_of(' ');
  return first == std::string::npos ? "" : sexp.substr(first, last - first + 1);
}

}  // namespace

TEST_CASE("corpus trees are the same under the tools' tree-sitter runtime") {
  const fs::path dir = fs::path(YAGI_SOURCE_DIR) / "tree-sitter-yagi" / "test" / "corpus";
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".txt") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  REQUIRE_FALSE(files.empty());
  size_t count = 0;
  for (const auto& file : files) {
    for (const auto& c : read_corpus(file)) {
      ++count;
      CAPTURE(c.file);
      CAPTURE(c.name);
      const bool keep_fields = std::regex_search(c.expected, std::regex(R"([a-z_]+: \()"));
      const auto tree = yagi::syntax::SyntaxTree::parse(c.input);
      const std::string actual = yagi::syntax::sexp(tree.root());
      CHECK(normalize(actual, keep_fields) == normalize(c.expected, keep_fields));
    }
  }
  CHECK(count >= 10);
}
