#pragma once

// Helpers shared by the backend and store tests: a scratch directory removed afterwards, and
// the paths of the helper robots under tests/runtime/data/.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace yagi::runtime::test {

class ScratchDir {
 public:
  ScratchDir() {
    static int counter = 0;
    path_ = std::filesystem::temp_directory_path() /
            ("yagi-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  /// Writes `text` to `name` inside the directory; returns its path.
  std::string write(const std::string& name, const std::string& text) const {
    const std::filesystem::path file = path_ / name;
    std::ofstream(file, std::ios::binary) << text;
    return file.string();
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

/// A helper script under tests/runtime/data/.
inline std::string test_data(const std::string& name) {
  return std::string(YAGI_SOURCE_DIR) + "/tests/runtime/data/" + name;
}

}  // namespace yagi::runtime::test
