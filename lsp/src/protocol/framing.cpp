#include "protocol/framing.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>

#include "protocol/log.hpp"

namespace yagi::lsp::protocol {
namespace {

constexpr size_t kMaxHeaderBytes = 8192;

std::string lower(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

std::string_view trim(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\r')) {
    text.remove_suffix(1);
  }
  return text;
}

/// The Content-Length of a header block, or nullopt (logged) when it has none or a bad one.
std::optional<size_t> content_length(std::string_view headers) {
  std::optional<size_t> length;
  while (!headers.empty()) {
    const size_t eol = headers.find("\r\n");
    const std::string_view line = headers.substr(0, eol);
    headers = eol == std::string_view::npos ? std::string_view{} : headers.substr(eol + 2);
    const size_t colon = line.find(':');
    if (colon == std::string_view::npos) {
      log_line("malformed header line skipped: " + std::string(line));
      continue;
    }
    if (lower(trim(line.substr(0, colon))) != "content-length") continue;
    const std::string_view value = trim(line.substr(colon + 1));
    size_t parsed = 0;
    const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), parsed);
    if (ec != std::errc{} || end != value.data() + value.size()) {
      log_line("malformed Content-Length: " + std::string(value));
      return std::nullopt;
    }
    length = parsed;
  }
  if (!length) log_line("message without Content-Length skipped");
  return length;
}

}  // namespace

std::optional<std::string> FrameReader::next() {
  while (true) {
    const size_t end = buffer_.find("\r\n\r\n");
    if (end == std::string::npos) {
      if (buffer_.size() > kMaxHeaderBytes) {
        log_line("header longer than 8192 bytes discarded");
        buffer_.clear();
      }
      return std::nullopt;
    }
    const std::optional<size_t> length = content_length(std::string_view(buffer_).substr(0, end));
    if (!length) {
      buffer_.erase(0, end + 4);
      continue;
    }
    if (buffer_.size() < end + 4 + *length) return std::nullopt;
    std::string body = buffer_.substr(end + 4, *length);
    buffer_.erase(0, end + 4 + *length);
    return body;
  }
}

std::string frame(std::string_view body) {
  std::string out = "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n";
  out.append(body);
  return out;
}

}  // namespace yagi::lsp::protocol
