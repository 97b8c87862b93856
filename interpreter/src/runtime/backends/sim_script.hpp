#pragma once

// The script of `--backend sim:FILE.json` (docs/system-interface.md): which answers the
// scripted robot gives to which signals, and which events it reports when. Loading validates
// everything up front, so a typo fails at start-up with the file and the JSON path.

#include <cstdint>
#include <optional>
#include <regex>
#include <string>
#include <utility>
#include <vector>

#include "signal_template.hpp"
#include "yagi/runtime/system_interface.hpp"

namespace yagi::runtime::backends {

/// A regular expression with its source text (for messages).
struct SimPattern {
  std::string source;
  std::regex regex;
};

struct SimAnswer {
  SimPattern match;
  // variable (with `$`) → value template; `$0`…`$9` are capture groups, `$$` is `$`
  std::vector<std::pair<std::string, std::string>> bind;
  std::optional<uint64_t> times;     // absent: any number of times
  std::optional<std::string> error;  // present: the answer is a failure with this message
};

struct SimEvent {
  std::optional<uint64_t> after_step;  // exactly one of after_step and on_signal
  std::optional<SimPattern> on_signal;
  std::optional<uint64_t> times;  // on_signal only; absent: every matching signal
  ExogenousEvent event;           // for on_signal, values are templates like bind's
};

struct SimScript {
  std::vector<SimAnswer> answers;
  std::vector<SimEvent> events;
};

/// Parses and validates a script; `origin` (the file name) starts every error message.
/// Throws std::runtime_error.
SimScript parse_sim_script(const std::string& text, const std::string& origin);
SimScript load_sim_script(const std::string& path);

}  // namespace yagi::runtime::backends
