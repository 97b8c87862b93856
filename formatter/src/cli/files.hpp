#pragma once

// File handling of the `yagi-fmt` command: which files a list of arguments names, reading
// them, and replacing them safely.

#include <filesystem>
#include <string>
#include <vector>

namespace yagi::format::cli {

/// The files that arguments name: a file as given, a directory by the `.y` and `.yagi` files
/// below it (hidden directories skipped), sorted. Throws std::runtime_error for an argument
/// that does not exist.
std::vector<std::filesystem::path> collect_files(const std::vector<std::string>& arguments);

/// The whole content of a file. Throws std::runtime_error ("cannot read PATH: reason").
std::string read_file(const std::filesystem::path& path);

/// Replaces a file's content: writes a temporary file beside it with the same permissions,
/// then renames it over the original, so that a failure never leaves half a file.
void replace_file(const std::filesystem::path& path, const std::string& content);

}  // namespace yagi::format::cli
