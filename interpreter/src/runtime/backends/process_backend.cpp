#include "process_backend.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <utility>

#include "process_protocol.hpp"

namespace yagi::runtime::backends {

namespace {

// A line longer than this is garbage, not a message worth buffering forever.
constexpr size_t kMaxLine = 16 * 1024 * 1024;
/// How often execute() looks at the cancel flag while it waits for a reply.
constexpr std::chrono::milliseconds kCancelSlice{100};

std::chrono::milliseconds parse_seconds(const std::string& text, const std::string& what) {
  char* end = nullptr;
  const double seconds = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(seconds) ||
      seconds <= 0 || seconds > 1e6) {
    throw std::runtime_error(what + " '" + text + "' is not a positive number of seconds");
  }
  return std::chrono::milliseconds(static_cast<int64_t>(std::ceil(seconds * 1000)));
}

std::string seconds_text(std::chrono::milliseconds ms) {
  std::string text = std::to_string(static_cast<double>(ms.count()) / 1000.0);
  text.erase(text.find_last_not_of('0') + 1);
  if (text.back() == '.') text.pop_back();
  return text + " s";
}

std::string shorten(const std::string& line) {
  return line.size() <= 200 ? line : line.substr(0, 200) + "...";
}

}  // namespace

ProcessOptions parse_process_spec(const std::string& after_kind) {
  ProcessOptions options;
  bool timeout_given = false;
  std::string rest = after_kind;
  if (rest.starts_with('[')) {
    const size_t close = rest.find(']');
    if (close == std::string::npos) throw std::runtime_error("process: missing ']' in options");
    const std::string list = rest.substr(1, close - 1);
    rest = rest.substr(close + 1);
    size_t start = 0;
    while (start <= list.size()) {
      const size_t comma = std::min(list.find(',', start), list.size());
      const std::string item = list.substr(start, comma - start);
      start = comma + 1;
      if (item.empty()) continue;
      const size_t equals = item.find('=');
      const std::string key = item.substr(0, equals);
      const std::string value = equals == std::string::npos ? "" : item.substr(equals + 1);
      if (key == "timeout") {
        options.timeout = parse_seconds(value, "process timeout");
        timeout_given = true;
      } else if (key == "grace") {
        options.grace = parse_seconds(value, "process grace");
      } else {
        throw std::runtime_error("process: unknown option '" + key +
                                 "' (expected timeout=SECONDS or grace=SECONDS)");
      }
    }
  }
  if (!rest.starts_with(':') || rest.size() == 1) {
    throw std::runtime_error("process: expected process:COMMAND or process[OPTIONS]:COMMAND");
  }
  options.command = rest.substr(1);
  const char* env = std::getenv("YAGI_PROCESS_TIMEOUT");
  if (!timeout_given && env != nullptr && *env != '\0') {
    options.timeout = parse_seconds(env, "YAGI_PROCESS_TIMEOUT");
  }
  return options;
}

ProcessSystemInterface::ProcessSystemInterface(ProcessOptions options)
    : options_(std::move(options)), child_(options_.command) {}

ProcessSystemInterface::~ProcessSystemInterface() { child_.stop(options_.grace); }

void ProcessSystemInterface::warn(const std::string& message) {
  std::ostream& out = options_.warnings != nullptr ? *options_.warnings : std::cerr;
  out << "yagi: process backend: " << message << '\n' << std::flush;
}

std::string ProcessSystemInterface::exited_message() {
  // The child closes its output just before it exits: give the exit status a moment to appear.
  return "process: robot '" + options_.command + "' exited (" +
         child_.status(std::chrono::milliseconds(200)) + ")";
}

bool ProcessSystemInterface::next_line(std::string& line,
                                       ChildProcess::Clock::time_point deadline) {
  while (true) {
    if (const size_t newline = buffer_.find('\n'); newline != std::string::npos) {
      line = buffer_.substr(0, newline);
      buffer_.erase(0, newline + 1);
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line.find_first_not_of(" \t") == std::string::npos) continue;  // blank lines
      return true;
    }
    if (buffer_.size() > kMaxLine) {
      line = std::move(buffer_);  // decode_message reports it as a bad line
      buffer_.clear();
      return true;
    }
    if (output_closed_) {
      if (buffer_.empty()) return false;
      line = std::move(buffer_);  // a last line without its newline still counts
      buffer_.clear();
      return true;
    }
    const ChildProcess::Io io = child_.read(buffer_, deadline);
    if (io == ChildProcess::Io::kTimeout) return false;
    // kClosed: note it and let the loop hand out what is left in the buffer.
    if (io == ChildProcess::Io::kClosed) output_closed_ = true;
  }
}

SignalResult ProcessSystemInterface::execute(const SignalRequest& request) {
  const uint64_t id = next_id_++;
  const std::string what = "signal #" + std::to_string(id) + " ('" + request.signal + "')";
  const auto deadline = ChildProcess::Clock::now() + options_.timeout;
  const auto failure = [](std::string message) {
    return SignalResult{false, std::move(message), {}};
  };
  if (output_closed_) return failure(exited_message() + " before " + what);
  switch (child_.write(encode_request(id, request), deadline)) {
    case ChildProcess::Io::kOk:
      break;
    case ChildProcess::Io::kClosed:
      return failure(exited_message() + " before " + what);
    case ChildProcess::Io::kTimeout:
      return failure("process: robot did not read " + what + " within " +
                     seconds_text(options_.timeout));
  }
  std::string line;
  while (true) {
    // With a cancel flag, wait in slices of 100 ms and look at it between them (it is set by
    // a signal handler or another thread; neither is sure to interrupt poll()).
    const auto slice = options_.cancel == nullptr
                           ? deadline
                           : std::min(deadline, ChildProcess::Clock::now() + kCancelSlice);
    if (!next_line(line, slice)) {
      if (output_closed_ || ChildProcess::Clock::now() >= deadline) break;
      if (options_.cancel->load()) {
        return failure("process: cancelled while waiting for the reply to " + what);
      }
      continue;
    }
    RobotMessage message = decode_message(line);
    switch (message.kind) {
      case RobotMessage::Kind::kEvent:
        events_.push_back(std::move(message.event));
        break;
      case RobotMessage::Kind::kReply:
        // Another id is a late reply to a signal that timed out: it no longer matters.
        if (message.id == id) return message.result;
        break;
      case RobotMessage::Kind::kBad:
        return failure("process: bad line from robot while waiting for the reply to " + what +
                       ": '" + shorten(line) + "': " + message.problem);
    }
  }
  if (output_closed_) return failure(exited_message() + " before replying to " + what);
  return failure("process: no reply to " + what + " within " + seconds_text(options_.timeout));
}

std::vector<ExogenousEvent> ProcessSystemInterface::poll_events(uint64_t /*step*/) {
  std::string line;
  // A deadline in the past: take only what has already arrived, never block.
  while (next_line(line, ChildProcess::Clock::time_point{})) {
    RobotMessage message = decode_message(line);
    if (message.kind == RobotMessage::Kind::kEvent) {
      events_.push_back(std::move(message.event));
    } else if (message.kind == RobotMessage::Kind::kBad) {
      warn("ignoring bad line '" + shorten(line) + "': " + message.problem);
    }
  }
  return std::exchange(events_, {});
}

}  // namespace yagi::runtime::backends
