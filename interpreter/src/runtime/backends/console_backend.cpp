#include "console_backend.hpp"

#include <string>
#include <utility>

namespace yagi::runtime::backends {

namespace {

constexpr std::string_view kEventCommand = ":event";

bool is_blank(char c) { return c == ' ' || c == '\t'; }

}  // namespace

std::string parse_console_event(const std::string& text, ExogenousEvent& event) {
  std::vector<std::string> words;
  size_t i = 0;
  while (true) {
    while (i < text.size() && is_blank(text[i])) ++i;
    if (i == text.size()) break;
    std::string word;
    if (text[i] == '"') {
      const size_t close = text.find('"', i + 1);
      if (close == std::string::npos) return "unterminated \" in event";
      word = text.substr(i + 1, close - i - 1);
      i = close + 1;
    } else {
      while (i < text.size() && !is_blank(text[i])) word += text[i++];
    }
    words.push_back(std::move(word));
  }
  if (words.empty()) return "usage: :event NAME value...";
  event = ExogenousEvent{};
  event.name = words.front();
  event.positional = true;
  event.by_position.assign(words.begin() + 1, words.end());
  return "";
}

ConsoleSystemInterface::ConsoleSystemInterface(std::istream& input, std::ostream& signals,
                                               std::ostream& prompts)
    : input_(input), signals_(signals), prompts_(prompts) {}

SignalResult ConsoleSystemInterface::execute(const SignalRequest& request) {
  signals_ << request.signal << '\n' << std::flush;
  SignalResult result;
  for (const std::string& variable : request.externals) {
    while (true) {
      prompts_ << variable << "? " << std::flush;
      std::string line;
      if (!std::getline(input_, line)) {
        return SignalResult{false, "no answer for " + variable + " (end of input)", {}};
      }
      if (!line.empty() && line.back() == '\r') line.pop_back();  // answers typed on Windows
      const bool is_event =
          line.starts_with(kEventCommand) &&
          (line.size() == kEventCommand.size() || is_blank(line[kEventCommand.size()]));
      if (!is_event) {
        result.bindings[variable] = line;
        break;
      }
      ExogenousEvent event;
      const std::string error = parse_console_event(line.substr(kEventCommand.size()), event);
      if (error.empty()) {
        events_.push_back(std::move(event));
        prompts_ << "(event " << events_.back().name << " queued)\n";
      } else {
        prompts_ << error << '\n';
      }
    }
  }
  return result;
}

std::vector<ExogenousEvent> ConsoleSystemInterface::poll_events(uint64_t /*step*/) {
  return std::exchange(events_, {});
}

}  // namespace yagi::runtime::backends
