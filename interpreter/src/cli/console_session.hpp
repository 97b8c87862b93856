#pragma once

// The program of a `yagi console` session (spec 8.4: each input is independent).
//
// The session program is a virtual root file, `<console>`, that includes one file per
// accepted entry, in order: a typed input is the virtual file `<input-N>`, `:load FILE`
// includes FILE itself. Includes inside an input are relative to the working directory, those
// inside a loaded file relative to that file (spec 2). Each new entry is checked as part of
// the whole session program; diagnostics in what it added are printed and an entry with
// errors is rejected, leaving the session as it was. A clean entry runs: the interpreter
// adopts the new program (Interpreter::run_extension) and runs only the entry's top-level
// statements on the state the earlier entries left. The texts of accepted files are kept, so
// editing a loaded file later does not change the session.
//
// Statements never run twice: only a new entry's items run. After the run, the kept text
// loses (blanked out, positions kept) every statement of the entry except those that completed
// and bind a global variable — later inputs are checked knowing that global. So a statement
// that failed, and those after it that did not run, count as never written (a global only they
// would bind stays unbound); the entry's declarations stay. When that would make the session
// program invalid (a procedure of the entry reads such a global), the text is kept as it was.
// A typed input left with nothing but blanks is dropped from the session, which keeps a long
// session quick to check again.

#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "yagi/frontend/overlay_loader.hpp"
#include "yagi/frontend/program.hpp"
#include "yagi/runtime/interpreter.hpp"

namespace yagi::cli {

class ConsoleSession {
 public:
  enum class Result {
    kOk,          // checked clean and ran to the end
    kRejected,    // had errors (printed), nothing ran
    kFailed,      // ran and failed (printed); its declarations count
    kUnreadable,  // :load of a file that cannot be read (printed)
  };

  /// `options` are used for every run of the session (also after reset()); diagnostics and
  /// failures are printed to `errors`.
  ConsoleSession(runtime::SystemInterface& system, runtime::RunOptions options,
                 std::ostream& errors);
  ~ConsoleSession();
  ConsoleSession(const ConsoleSession&) = delete;
  ConsoleSession& operator=(const ConsoleSession&) = delete;

  /// One typed input, as the next virtual file `<input-N>`.
  Result submit(const std::string& text);
  /// `:load FILE`: the file joins the session as if an input included it.
  Result load(const std::string& path);
  /// `:reset`: no declarations, empty relations, no globals, the generator seeded anew.
  void reset();
  /// Every relation, as `yagi run --print-state` prints it.
  std::string format_state() const;

 private:
  struct Checked;

  /// Checks and runs the session with one more include; `typed`: of an `<input-N>`.
  Result add(const std::string& include_path, bool typed);
  std::unique_ptr<Checked> check(const std::string& root_text);
  std::string root_text() const;
  bool print_new_diagnostics(const Checked& candidate, uint32_t root_bytes) const;
  /// After an entry's items from `first_item` on ran: blanks the statements that need not be
  /// kept (see above).
  void prune(size_t first_item, const runtime::Outcome& outcome, bool typed);

  runtime::SystemInterface& system_;
  runtime::RunOptions options_;
  std::ostream& errors_;
  frontend::FileSystemLoader files_;
  std::unique_ptr<frontend::OverlayLoader> overlay_;
  std::vector<std::string> includes_;  // the root's lines, one per accepted entry
  unsigned inputs_ = 0;                // inputs submitted so far, for their names
  FileId session_files_ = 0;           // files of the session program as it loads now
  std::unique_ptr<Checked> current_;   // the program the interpreter runs (declared first:
  std::unique_ptr<runtime::Interpreter> interpreter_;  // the interpreter refers to it)
};

}  // namespace yagi::cli
