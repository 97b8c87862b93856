// Every shipped sample must parse without a single ERROR or MISSING node.

#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "yagi/syntax/syntax_diagnostics.hpp"
#include "yagi/syntax/syntax_tree.hpp"

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> sample_files() {
  std::vector<fs::path> files;
  for (const auto& entry :
       fs::recursive_directory_iterator(fs::path(YAGI_SOURCE_DIR) / "samples")) {
    const auto ext = entry.path().extension();
    if (entry.is_regular_file() && (ext == ".y" || ext == ".yagi")) {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

}  // namespace

TEST_CASE("every sample parses without ERROR or MISSING nodes") {
  const auto files = sample_files();
  // The issue asks for at least these six; an empty samples/ must not pass silently.
  REQUIRE(files.size() >= 6);
  for (const auto& file : files) {
    CAPTURE(file.string());
    const auto tree = yagi::syntax::SyntaxTree::parse(slurp(file));
    for (TSNode error : yagi::syntax::error_nodes(tree.root())) {
      const TSPoint at = ts_node_start_point(error);
      FAIL_CHECK(file.string() << ":" << at.row + 1 << ":" << at.column + 1 << ": "
                               << (ts_node_is_missing(error) ? "MISSING " : "ERROR ")
                               << ts_node_type(error));
    }
    CHECK_FALSE(tree.has_errors());
    // Also what tree-sitter does not count as an error: unclosed constructs, unterminated
    // strings and comments.
    yagi::SourceManager sources;
    const auto id = sources.add(file.string(), std::string(tree.text()));
    yagi::DiagnosticList diagnostics;
    yagi::syntax::syntax_diagnostics(tree, sources.file(id), diagnostics);
    for (const auto& d : diagnostics.all()) FAIL_CHECK(file.string() << ": " << d.message);
  }
}

TEST_CASE("ERROR and MISSING nodes are found where they are") {
  const auto tree = yagi::syntax::SyntaxTree::parse("fluent f[String];\nf += {\"a\"} );\n");
  const auto errors = yagi::syntax::error_nodes(tree.root());
  REQUIRE(errors.size() == 1);
  CHECK(ts_node_start_point(errors[0]).row == 1);
  CHECK(tree.has_errors());
}
