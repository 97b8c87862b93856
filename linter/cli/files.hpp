#pragma once

// Which files to lint: the paths named on the command line, with directories searched for
// `*.y` and `*.yagi` files. The search skips `.git`, whatever the `.gitignore` files (from the
// repository's top down to each directory) ignore, and what the configuration excludes.

#include <functional>
#include <string>
#include <vector>

namespace yagi::lint::cli {

/// Whether the configuration that applies to `path` excludes it.
using Excluded = std::function<bool(const std::string& path)>;

struct FileList {
  std::vector<std::string> files;   // absolute, normalised, sorted, unique
  std::vector<std::string> errors;  // "PATH: no such file or directory"
};

/// `force_exclude`: apply `excluded` to explicitly named files too.
FileList collect_files(const std::vector<std::string>& paths, const Excluded& excluded,
                       bool force_exclude);

}  // namespace yagi::lint::cli
