#include "protocol/message_loop.hpp"

#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <deque>

#include "protocol/framing.hpp"
#include "protocol/log.hpp"

namespace yagi::lsp::protocol {
namespace {

/// Reads what is available (blocking when `wait`); false at end of input.
bool read_some(int fd, FrameReader& reader, bool wait) {
  if (!wait) {
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, 0) <= 0 || (p.revents & (POLLIN | POLLHUP)) == 0) return true;
  }
  char buffer[65536];
  while (true) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    reader.feed(std::string_view(buffer, static_cast<size_t>(n)));
    return true;
  }
}

void take_messages(FrameReader& reader, std::deque<json>& queue) {
  while (std::optional<std::string> body = reader.next()) {
    json value = json::parse(*body, nullptr, false);
    if (value.is_discarded()) {
      log_line("malformed JSON skipped: " + body->substr(0, 200));
      continue;
    }
    queue.push_back(std::move(value));
  }
}

std::string method_of(const json& value) {
  if (!value.is_object()) return "invalid message";
  const auto method = value.find("method");
  return method != value.end() && method->is_string() ? method->get<std::string>() : "response";
}

bool is_cancel(const json& value) {
  return value.is_object() && value.value("method", json()) == "$/cancelRequest";
}

}  // namespace

int run_message_loop(int input_fd, Dispatcher& dispatcher) {
  FrameReader reader;
  std::deque<json> queue;
  bool open = true;
  while (!dispatcher.exited()) {
    while (open && queue.empty()) {
      open = read_some(input_fd, reader, true);
      take_messages(reader, queue);
    }
    if (queue.empty()) break;  // end of input
    if (open) {
      open = read_some(input_fd, reader, false);
      take_messages(reader, queue);
    }
    // Cancellations take effect before the requests waiting ahead of them run.
    for (auto it = queue.begin(); it != queue.end();) {
      if (is_cancel(*it)) {
        dispatcher.handle(*it);
        it = queue.erase(it);
      } else {
        ++it;
      }
    }
    if (queue.empty()) continue;
    const json message = std::move(queue.front());
    queue.pop_front();
    const auto start = std::chrono::steady_clock::now();
    dispatcher.handle(message);
    const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(
                        std::chrono::steady_clock::now() - start)
                        .count();
    if (ms > 50) {
      log_line("slow turn: " + method_of(message) + " took " + std::to_string(ms) + " ms");
    }
  }
  return dispatcher.exited() ? dispatcher.exit_code() : 1;
}

}  // namespace yagi::lsp::protocol
