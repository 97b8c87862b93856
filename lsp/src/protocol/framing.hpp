#pragma once

// Content-Length framing (the LSP base protocol): a byte stream <-> message bodies.
// Malformed headers are logged and skipped; nothing a client sends can stop the reader.

#include <optional>
#include <string>
#include <string_view>

namespace yagi::lsp::protocol {

class FrameReader {
 public:
  /// Appends bytes read from the stream.
  void feed(std::string_view bytes) { buffer_.append(bytes); }

  /// The next complete message body, or nullopt when more bytes are needed.
  std::optional<std::string> next();

 private:
  std::string buffer_;
};

/// `body` with its `Content-Length` header.
std::string frame(std::string_view body);

}  // namespace yagi::lsp::protocol
