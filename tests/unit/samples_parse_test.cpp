// Every shipped sample must parse without a single ERROR or MISSING node.

#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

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
  }
}

TEST_CASE("a syntax error is found where it is") {
  const auto tree = yagi::syntax::SyntaxTree::parse("fluent f[String];\nwhile true do f; \n");
  const auto errors = yagi::syntax::error_nodes(tree.root());
  REQUIRE_FALSE(errors.empty());
  CHECK(tree.has_errors());
}
