#pragma once

// Helpers shared by the formatter tests: reading files, finding every YAGI file of the
// repository, and an independent view of what a text means (its comments here, its AST in
// tests/common/comparable_ast.hpp), so that the tests do not only trust the formatter's own
// safety checks.

#include <filesystem>
#include <string>
#include <vector>

#include "yagi/ast/ast.hpp"
#include "yagi/format/format.hpp"

namespace yagi::format::test {

std::string slurp(const std::filesystem::path& path);

/// Every `.y` and `.yagi` file of the repository (samples, fixtures, grammar tests, ...),
/// skipping build directories and hidden ones, sorted.
std::vector<std::filesystem::path> corpus();

/// True if the text parses without any syntax diagnostic.
bool parses_cleanly(const std::string& text);

/// Every comment of a text, `//` comments without trailing whitespace, sorted.
std::vector<std::string> comments_of(const std::string& text);

/// Formats with default options (or `options`), requiring success; returns the text.
std::string formatted(const std::string& text, const FormatOptions& options = {});

}  // namespace yagi::format::test
