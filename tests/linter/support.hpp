#pragma once

// Shared by the linter's tests: lint a file or a text with a configuration, and read the
// `// expect:` comments of fixtures.

#include <filesystem>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "yagi/frontend/overlay_loader.hpp"
#include "yagi/lint/config.hpp"
#include "yagi/lint/lint.hpp"

namespace yagi::lint::test {

namespace fs = std::filesystem;

inline const fs::path kSource(YAGI_SOURCE_DIR);

/// (file name, 1-based line, code)
using Expected = std::tuple<std::string, uint32_t, std::string>;

LintedProgram lint_path(const fs::path& path, const LintConfig& config = {});

/// Lints `text` as if it were the file `name` in a scratch directory.
LintedProgram lint_text(const std::string& text, const LintConfig& config = {},
                        const std::string& name = "test.y");

std::multiset<Expected> expectations(const frontend::Program& program);
std::multiset<Expected> findings(const LintedProgram& linted);
std::string describe(const std::multiset<Expected>& set);
std::string messages(const LintedProgram& linted);
std::vector<std::string> codes(const LintResult& result);

std::string read_file(const fs::path& path);

/// A fresh empty directory under the system's temporary directory.
fs::path scratch_directory(const std::string& name);

}  // namespace yagi::lint::test
