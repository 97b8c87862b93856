#include <doctest/doctest.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "protocol/framing.hpp"
#include "protocol/message_loop.hpp"

using yagi::lsp::protocol::Dispatcher;
using yagi::lsp::protocol::frame;
using yagi::lsp::protocol::json;
using yagi::lsp::protocol::run_message_loop;

namespace {

std::string message(json m) {
  m["jsonrpc"] = "2.0";
  return frame(m.dump());
}

/// Runs the loop over `input` (written to a pipe and closed) and returns what it sent.
int run(const std::string& input, std::vector<json>& sent, int& runs) {
  int fds[2];
  REQUIRE(::pipe(fds) == 0);
  REQUIRE(input.size() < 65536);  // fits in the pipe's buffer, so writing cannot block
  REQUIRE(::write(fds[1], input.data(), input.size()) == static_cast<ssize_t>(input.size()));
  ::close(fds[1]);
  Dispatcher dispatcher([&sent](const std::string& text) { sent.push_back(json::parse(text)); });
  dispatcher.on_request("x/run", [&runs](const json&) { return ++runs; });
  dispatcher.on_request("x/slow", [](const json&) {
    std::this_thread::sleep_for(std::chrono::milliseconds(60));
    return nullptr;
  });
  const int code = run_message_loop(fds[0], dispatcher);
  ::close(fds[0]);
  return code;
}

}  // namespace

TEST_CASE("message loop: a cancellation right behind its request wins; exit code 0") {
  const std::string input =
      message(
          {{"id", 1}, {"method", "initialize"}, {"params", {{"capabilities", json::object()}}}}) +
      message({{"id", 2}, {"method", "x/run"}}) + "Content-Length: x\r\n\r\n" +
      message({{"method", "$/cancelRequest"}, {"params", {{"id", 2}}}}) + frame("{broken") +
      message({{"id", 3}, {"method", "x/run"}}) + message({{"id", 4}, {"method", "shutdown"}}) +
      message({{"method", "exit"}}) +
      message({{"id", 5}, {"method", "x/run"}});  // after exit: never read
  std::vector<json> sent;
  int runs = 0;
  CHECK(run(input, sent, runs) == 0);
  REQUIRE(sent.size() == 4);
  CHECK(sent[0]["id"] == 1);
  CHECK(sent[1]["id"] == 2);
  CHECK(sent[1]["error"]["code"] == -32800);
  CHECK(sent[2]["result"] == 1);
  CHECK(sent[3]["id"] == 4);
  CHECK(runs == 1);
}

TEST_CASE("message loop: end of input without exit returns 1") {
  std::vector<json> sent;
  int runs = 0;
  CHECK(run(message({{"id", 1}, {"method", "x/run"}}), sent, runs) == 1);
  REQUIRE(sent.size() == 1);
  CHECK(sent[0]["error"]["code"] == -32002);
  CHECK(runs == 0);
}

TEST_CASE("message loop: a turn over 50 ms is logged on stderr") {
  std::FILE* log = std::tmpfile();
  REQUIRE(log != nullptr);
  std::fflush(stderr);
  const int saved = ::dup(2);
  ::dup2(::fileno(log), 2);
  std::vector<json> sent;
  int runs = 0;
  const std::string input =
      message(
          {{"id", 1}, {"method", "initialize"}, {"params", {{"capabilities", json::object()}}}}) +
      message({{"id", 2}, {"method", "x/slow"}}) + message({{"id", 3}, {"method", "x/run"}});
  const int code = run(input, sent, runs);
  std::fflush(stderr);
  ::dup2(saved, 2);
  ::close(saved);
  std::rewind(log);
  std::string text;
  char buffer[512];
  while (std::fgets(buffer, sizeof buffer, log) != nullptr) text += buffer;
  std::fclose(log);
  CHECK(code == 1);
  CHECK(sent.size() == 3);
  CHECK(text.find("slow turn: x/slow took") != std::string::npos);
  CHECK(text.find("x/run took") == std::string::npos);
}
