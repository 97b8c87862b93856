#pragma once

// The work of one `yagi-lint` run, after the command line is parsed.

#include <optional>
#include <string>
#include <vector>

#include "formats.hpp"
#include "yagi/lint/config.hpp"

namespace yagi::lint::cli {

struct Options {
  std::vector<std::string> paths;
  std::string format = "text";
  Level fail_on = Level::kError;
  bool fix = false;
  bool unsafe_fixes = false;
  bool diff = false;
  bool statistics = false;
  bool exit_zero = false;
  bool force_exclude = false;
  std::optional<std::string> config;
  std::optional<std::vector<std::string>> select;
  std::vector<std::string> extend_select;
  std::vector<std::string> ignore;
};

/// Returns the exit status.
int run(const Options& options);

}  // namespace yagi::lint::cli
