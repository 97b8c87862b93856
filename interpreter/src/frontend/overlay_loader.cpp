#include "yagi/frontend/overlay_loader.hpp"

#include <filesystem>

namespace yagi::frontend {

std::string OverlayLoader::key(const std::string& path) {
  std::error_code ec;
  const auto absolute = std::filesystem::absolute(path, ec);
  return (ec ? std::filesystem::path(path) : absolute).lexically_normal().string();
}

void OverlayLoader::set(const std::string& path, std::string text) {
  buffers_[key(path)] = std::move(text);
}

void OverlayLoader::remove(const std::string& path) { buffers_.erase(key(path)); }

std::optional<std::string> OverlayLoader::read(const std::string& path, std::string& error) {
  const auto it = buffers_.find(key(path));
  if (it != buffers_.end()) return it->second;
  return fallback_.read(path, error);
}

}  // namespace yagi::frontend
