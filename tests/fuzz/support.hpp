#pragma once

// Helpers the fuzz targets share: reading an input as a stream of small numbers, an
// in-memory source loader (no target touches the file system).

#include <cstdint>
#include <map>
#include <string>
#include <string_view>

#include "yagi/ast/ast.hpp"
#include "yagi/frontend/program.hpp"

namespace yagi::fuzz {

/// Consumes an input from the front; past the end every number is 0 and every string empty.
class ByteReader {
 public:
  ByteReader(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  bool empty() const { return pos_ >= size_; }
  uint8_t u8();
  uint16_t u16();
  /// Up to `count` bytes.
  std::string bytes(size_t count);
  /// Everything left.
  std::string rest();

 private:
  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
};

/// FNV-1a: a stable seed from an input, so that a plain source file drives a target
/// deterministically.
uint64_t hash_of(std::string_view text);

/// Serves the given texts and nothing else ("no such file"), so `@include` in a fuzz input
/// never reads the disk.
class MemoryLoader : public frontend::SourceLoader {
 public:
  void set(const std::string& path, std::string text) { files_[path] = std::move(text); }
  std::optional<std::string> read(const std::string& path, std::string& error) override;

 private:
  std::map<std::string, std::string> files_;
};

/// The file the targets load a fuzz input as.
inline constexpr const char* kRootPath = "/fuzz/main.y";

/// A short, printable excerpt of an input for a violation message.
std::string excerpt(std::string_view text, size_t limit = 120);

}  // namespace yagi::fuzz
