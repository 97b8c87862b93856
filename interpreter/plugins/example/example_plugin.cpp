// A tiny robot as a plug-in: `--backend plugin:libyagi_example_plugin.so[:CONFIG]`.
//
// CONFIG is `key=value,...`:
//   $var=VALUE        answer the external variable $var with VALUE (others get `default`)
//   default=VALUE     the answer for every other external variable ("ok" when absent)
//   event_on=SIGNAL   when a signal equal to SIGNAL executes, report an event ...
//   event=NAME        ... with this name ("signal_seen" when absent) ...
//   event_args=A|B    ... and these values by position (none when absent)
// An unknown key makes the factory fail, which shows how a plug-in reports start-up errors.

#include <cstdio>
#include <exception>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "yagi/runtime/system_interface.hpp"

namespace {

using yagi::runtime::ExogenousEvent;
using yagi::runtime::SignalRequest;
using yagi::runtime::SignalResult;

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  size_t start = 0;
  while (true) {
    const size_t end = text.find(separator, start);
    parts.push_back(text.substr(start, end - start));
    if (end == std::string::npos) return parts;
    start = end + 1;
  }
}

class ExampleRobot : public yagi::runtime::SystemInterface {
 public:
  /// Throws std::invalid_argument on a bad CONFIG.
  explicit ExampleRobot(const std::string& config) {
    if (config.empty()) return;
    for (const std::string& item : split(config, ',')) {
      const size_t equals = item.find('=');
      if (equals == std::string::npos) throw std::invalid_argument("expected key=value: " + item);
      const std::string key = item.substr(0, equals);
      const std::string value = item.substr(equals + 1);
      if (key.starts_with('$')) {
        answers_[key] = value;
      } else if (key == "default") {
        default_answer_ = value;
      } else if (key == "event_on") {
        event_on_ = value;
      } else if (key == "event") {
        event_name_ = value;
      } else if (key == "event_args") {
        event_args_ = split(value, '|');
      } else {
        throw std::invalid_argument("unknown key '" + key + "'");
      }
    }
  }

  SignalResult execute(const SignalRequest& request) override {
    if (event_on_ && request.signal == *event_on_) {
      ExogenousEvent event;
      event.name = event_name_;
      event.positional = true;
      event.by_position = event_args_;
      pending_.push_back(std::move(event));
    }
    SignalResult result;
    for (const std::string& variable : request.externals) {
      const auto answer = answers_.find(variable);
      result.bindings[variable] = answer != answers_.end() ? answer->second : default_answer_;
    }
    return result;
  }

  std::vector<ExogenousEvent> poll_events(uint64_t /*step*/) override {
    return std::exchange(pending_, {});
  }

 private:
  std::map<std::string, std::string> answers_;
  std::string default_answer_ = "ok";
  std::optional<std::string> event_on_;
  std::string event_name_ = "signal_seen";
  std::vector<std::string> event_args_;
  std::vector<ExogenousEvent> pending_;
};

}  // namespace

// The one exported symbol. No exception may cross the C boundary: report it in `error`.
extern "C" __attribute__((visibility("default"))) yagi::runtime::SystemInterface*
yagi_create_system_interface(const char* config, char* error, unsigned error_size) {
  try {
    return new ExampleRobot(config != nullptr ? config : "");
  } catch (const std::exception& exception) {
    if (error != nullptr && error_size > 0) {
      std::snprintf(error, error_size, "example plugin: %s", exception.what());
    }
    return nullptr;
  }
}

// Checked at compile time: the factory has exactly the type the interpreter looks up.
static_assert(
    std::is_same_v<decltype(&yagi_create_system_interface), yagi_create_system_interface_fn>);
