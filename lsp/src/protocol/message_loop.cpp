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

/// Reads what is available, waiting up to `timeout_ms` for it (-1: until input comes); false
/// at end of input.
bool read_some(int fd, FrameReader& reader, int timeout_ms) {
  if (timeout_ms >= 0) {
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, timeout_ms) <= 0 || (p.revents & (POLLIN | POLLHUP)) == 0) return true;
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

/// How long the loop may sleep waiting for input before a timer is due (-1: no timer).
int wait_ms(const Timers& timers) {
  const auto deadline = timers.next_deadline();
  if (!deadline) return -1;
  const auto left =
      std::chrono::duration_cast<std::chrono::milliseconds>(*deadline - Timers::Clock::now());
  return left.count() <= 0 ? 0 : static_cast<int>(left.count()) + 1;
}

void log_if_slow(const std::string& what, Timers::Clock::time_point start) {
  const auto ms =
      std::chrono::duration_cast<std::chrono::milliseconds>(Timers::Clock::now() - start).count();
  if (ms > 50) log_line("slow turn: " + what + " took " + std::to_string(ms) + " ms");
}

/// Runs the timers that are due; a failing task is logged and the others still run.
void run_timers(Dispatcher& dispatcher) {
  const auto start = Timers::Clock::now();
  try {
    dispatcher.timers().run_due(start);
  } catch (const std::exception& e) {
    log_line(std::string("deferred task failed: ") + e.what());
  }
  log_if_slow("deferred work", start);
}

}  // namespace

int run_message_loop(int input_fd, Dispatcher& dispatcher) {
  FrameReader reader;
  std::deque<json> queue;
  bool open = true;
  while (!dispatcher.exited()) {
    while (open && queue.empty()) {
      const int timeout = wait_ms(dispatcher.timers());
      if (timeout == 0) {
        run_timers(dispatcher);
        continue;
      }
      open = read_some(input_fd, reader, timeout);
      take_messages(reader, queue);
      if (queue.empty() && open) run_timers(dispatcher);
    }
    if (queue.empty()) break;  // end of input
    if (open) {
      open = read_some(input_fd, reader, 0);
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
    const auto start = Timers::Clock::now();
    dispatcher.handle(message);
    log_if_slow(method_of(message), start);
  }
  return dispatcher.exited() ? dispatcher.exit_code() : 1;
}

}  // namespace yagi::lsp::protocol
