#include "support.hpp"

#include "targets.hpp"

namespace yagi::fuzz {

void require(bool condition, const std::string& what) {
  if (!condition) throw Violation(what);
}

uint8_t ByteReader::u8() { return pos_ < size_ ? data_[pos_++] : 0; }

uint16_t ByteReader::u16() {
  const uint16_t high = u8();
  return static_cast<uint16_t>((high << 8) | u8());
}

std::string ByteReader::bytes(size_t count) {
  const size_t n = pos_ < size_ ? std::min(count, size_ - pos_) : 0;
  std::string out(reinterpret_cast<const char*>(data_ + pos_), n);
  pos_ += n;
  return out;
}

std::string ByteReader::rest() { return bytes(size_); }

uint64_t hash_of(std::string_view text) {
  uint64_t hash = 14695981039346656037ull;
  for (const char c : text) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ull;
  }
  return hash;
}

std::optional<std::string> MemoryLoader::read(const std::string& path, std::string& error) {
  const auto it = files_.find(path);
  if (it == files_.end()) {
    error = "no such file";
    return std::nullopt;
  }
  return it->second;
}

std::string excerpt(std::string_view text, size_t limit) {
  std::string out;
  for (const char c : text.substr(0, limit)) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u < 0x7f) {
      out += c;
    } else {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[u >> 4];
      out += hex[u & 15];
    }
  }
  if (text.size() > limit) out += "...";
  return out;
}

}  // namespace yagi::fuzz
