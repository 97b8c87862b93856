#include "test_support.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "yagi/syntax/syntax_diagnostics.hpp"
#include "yagi/syntax/syntax_tree.hpp"

namespace fs = std::filesystem;

namespace yagi::format::test {

namespace {

std::string trim_right(std::string text) {
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\r')) {
    text.pop_back();
  }
  return text;
}

}  // namespace

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  REQUIRE_MESSAGE(in.good(), "cannot read " << path.string());
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::vector<fs::path> corpus() {
  std::vector<fs::path> files;
  const fs::path root(YAGI_SOURCE_DIR);
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator();
       ++it) {
    const std::string name = it->path().filename().string();
    if (it->is_directory() &&
        (name.starts_with(".") || name.starts_with("build") || name == "node_modules")) {
      it.disable_recursion_pending();
      continue;
    }
    const auto ext = it->path().extension();
    if (it->is_regular_file() && (ext == ".y" || ext == ".yagi")) {
      files.push_back(it->path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

bool parses_cleanly(const std::string& text) {
  const auto tree = syntax::SyntaxTree::parse(text);
  SourceFile source{0, "", text, LineIndex(text)};
  DiagnosticList diagnostics;
  syntax::syntax_diagnostics(tree, source, diagnostics);
  return diagnostics.empty();
}

std::vector<std::string> comments_of(const std::string& text) {
  const auto tree = syntax::SyntaxTree::parse(text);
  std::vector<std::string> out;
  TSTreeCursor cursor = ts_tree_cursor_new(tree.root());
  bool more = true;
  while (more) {
    const TSNode node = ts_tree_cursor_current_node(&cursor);
    if (std::string_view(ts_node_type(node)) == "comment") {
      std::string comment(tree.text_of(node));
      out.push_back(comment.starts_with("//") ? trim_right(comment) : comment);
    }
    if (ts_tree_cursor_goto_first_child(&cursor)) continue;
    while (!ts_tree_cursor_goto_next_sibling(&cursor)) {
      if (!ts_tree_cursor_goto_parent(&cursor)) {
        more = false;
        break;
      }
    }
  }
  ts_tree_cursor_delete(&cursor);
  std::sort(out.begin(), out.end());
  return out;
}

std::string formatted(const std::string& text, const FormatOptions& options) {
  const FormatResult result = format_text(text, options);
  std::string messages;
  for (const Diagnostic& d : result.diagnostics.all()) {
    messages += d.code + ": " + d.message + "\n";
  }
  INFO("input:\n" << text);
  REQUIRE_MESSAGE(result.status == Status::kFormatted, messages);
  return result.text;
}

}  // namespace yagi::format::test
