#pragma once

// Where the console's input lines come from: the libedit line editor (editing keys, history,
// ~/.editrc) when stdin and stderr are a terminal, otherwise plain lines from std::cin — the
// stream the console backend reads a setting action's answers from, so a piped session can
// answer them on the lines that follow, and nothing reads ahead of the current line.

#include <memory>
#include <string>

namespace yagi::cli {

struct ReadResult {
  enum class Kind { kLine, kEnd, kInterrupted };  // kInterrupted: Ctrl-C at the prompt
  Kind kind = Kind::kEnd;
  std::string line;  // without the newline
};

class LineReader {
 public:
  virtual ~LineReader() = default;
  /// The next line. `continuation`: the current input is incomplete (another prompt).
  virtual ReadResult read(bool continuation) = 0;
};

/// The line editor on a terminal, else a reader of std::cin. `history_path` (may be empty)
/// is where the editor loads and saves its history.
std::unique_ptr<LineReader> make_line_reader(const std::string& history_path);

/// $YAGI_HISTORY if it is set (empty: no history file), else ~/.yagi_history.
std::string default_history_path();

}  // namespace yagi::cli
