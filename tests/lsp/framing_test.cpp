#include <doctest/doctest.h>

#include "protocol/framing.hpp"

using yagi::lsp::protocol::frame;
using yagi::lsp::protocol::FrameReader;

TEST_CASE("framing: a message split across reads comes out whole, once") {
  const std::string bytes = frame("{\"a\":1}") + frame("{\"b\":\"ä\"}");
  FrameReader reader;
  for (char c : bytes.substr(0, 10)) reader.feed(std::string(1, c));
  CHECK_FALSE(reader.next().has_value());
  reader.feed(bytes.substr(10));
  CHECK(reader.next() == std::optional<std::string>("{\"a\":1}"));
  CHECK(reader.next() == std::optional<std::string>("{\"b\":\"ä\"}"));
  CHECK_FALSE(reader.next().has_value());
}

TEST_CASE("framing: the body length counts bytes, not characters") {
  CHECK(frame("ä") == "Content-Length: 2\r\n\r\nä");
}

TEST_CASE("framing: header names are case-insensitive and other headers are ignored") {
  FrameReader reader;
  reader.feed("content-length: 2\r\nContent-Type: application/vscode-jsonrpc\r\n\r\n{}");
  CHECK(reader.next() == std::optional<std::string>("{}"));
}

TEST_CASE("framing: malformed headers are skipped and the next message still arrives") {
  FrameReader reader;
  reader.feed("Content-Length: abc\r\n\r\n");
  reader.feed("X-Nothing: 1\r\n\r\n");
  reader.feed("no colon here\r\nContent-Length: 2\r\n\r\n[]");
  CHECK(reader.next() == std::optional<std::string>("[]"));
  CHECK_FALSE(reader.next().has_value());
}

TEST_CASE("framing: an endless header is discarded instead of growing forever") {
  FrameReader reader;
  reader.feed(std::string(10000, 'x'));
  CHECK_FALSE(reader.next().has_value());
  reader.feed(frame("{}"));
  CHECK(reader.next() == std::optional<std::string>("{}"));
}
