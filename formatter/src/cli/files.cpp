#include "files.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace yagi::format::cli {

namespace fs = std::filesystem;

namespace {

bool is_yagi_file(const fs::path& path) {
  const auto ext = path.extension();
  return ext == ".y" || ext == ".yagi";
}

}  // namespace

std::vector<fs::path> collect_files(const std::vector<std::string>& arguments) {
  std::vector<fs::path> files;
  for (const std::string& argument : arguments) {
    const fs::path path(argument);
    std::error_code error;
    const fs::file_status status = fs::status(path, error);
    if (error || !fs::exists(status)) {
      throw std::runtime_error("cannot read " + argument + ": no such file or directory");
    }
    if (!fs::is_directory(status)) {
      files.push_back(path);
      continue;
    }
    std::vector<fs::path> found;
    fs::recursive_directory_iterator it(path, fs::directory_options::skip_permission_denied, error);
    if (error) {
      throw std::runtime_error("cannot read " + argument + ": " + error.message());
    }
    for (; it != fs::recursive_directory_iterator(); it.increment(error)) {
      if (error) {
        throw std::runtime_error("cannot read " + argument + ": " + error.message());
      }
      const fs::path& entry = it->path();
      const std::string name = entry.filename().string();
      if (it->is_directory() && !name.empty() && name.front() == '.') {
        it.disable_recursion_pending();  // .git and friends
        continue;
      }
      if (it->is_regular_file() && is_yagi_file(entry)) {
        found.push_back(entry);
      }
    }
    std::sort(found.begin(), found.end());
    files.insert(files.end(), found.begin(), found.end());
  }
  return files;
}

std::string read_file(const fs::path& path) {
  std::error_code error;
  if (fs::is_directory(path, error)) {
    throw std::runtime_error("cannot read " + path.string() + ": is a directory");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw std::runtime_error("cannot read " + path.string() + ": " + std::strerror(errno));
  }
  std::ostringstream content;
  content << in.rdbuf();
  if (in.bad()) {
    throw std::runtime_error("cannot read " + path.string() + ": read error");
  }
  return content.str();
}

void replace_file(const fs::path& path, const std::string& content) {
  const fs::path temporary =
      path.parent_path() / ("." + path.filename().string() + ".yagi-fmt.tmp");
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw std::runtime_error("cannot write " + temporary.string() + ": " + std::strerror(errno));
    }
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.close();
    if (!out) {
      std::error_code ignored;
      fs::remove(temporary, ignored);
      throw std::runtime_error("cannot write " + temporary.string());
    }
  }
  std::error_code error;
  fs::permissions(temporary, fs::status(path, error).permissions(), error);
  fs::rename(temporary, path, error);
  if (error) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw std::runtime_error("cannot replace " + path.string() + ": " + error.message());
  }
}

}  // namespace yagi::format::cli
