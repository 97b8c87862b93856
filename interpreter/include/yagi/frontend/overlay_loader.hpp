#pragma once

// A SourceLoader that serves in-memory texts (an editor's unsaved buffers) first and falls
// back to another loader (usually the file system) for everything else.

#include <map>
#include <string>

#include "yagi/frontend/program.hpp"

namespace yagi::frontend {

class OverlayLoader : public SourceLoader {
 public:
  explicit OverlayLoader(SourceLoader& fallback) : fallback_(fallback) {}

  /// Serves `text` for `path` (compared after lexical normalisation) until removed.
  void set(const std::string& path, std::string text);
  void remove(const std::string& path);

  std::optional<std::string> read(const std::string& path, std::string& error) override;
  std::string resolve(const std::string& including_file, const std::string& relative) override {
    return fallback_.resolve(including_file, relative);
  }

 private:
  static std::string key(const std::string& path);

  SourceLoader& fallback_;
  std::map<std::string, std::string> buffers_;
};

}  // namespace yagi::frontend
