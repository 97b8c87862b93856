// `yagi console [FILE]`: the interactive front-end (spec 8.4: each input is independent).
// Reads inputs line by line — more lines while an input is incomplete — and console commands
// (`:load`, `:reset`, `:state`, `:help`, `:quit`); docs/console.md describes it.

#include <unistd.h>

#include <boost/program_options.hpp>
#include <iostream>
#include <optional>
#include <string>

#include "commands.hpp"
#include "console_session.hpp"
#include "execution_options.hpp"
#include "interrupt.hpp"
#include "line_reader.hpp"
#include "yagi/syntax/incomplete_input.hpp"

namespace po = boost::program_options;

namespace yagi::cli {

namespace {

constexpr const char* kHelp =
    "Type declarations and statements; each input is checked and run on the state the\n"
    "earlier inputs left (an input that fails changes nothing after its last completed\n"
    "action). `F;` prints the relation F. An input goes on over several lines while a\n"
    "construct is open (`proc ... end proc`) or its `;` is missing.\n"
    "\n"
    "commands:\n"
    "  :load FILE   check FILE and run it into the session\n"
    "  :state       print every relation (as yagi run --print-state)\n"
    "  :reset       forget every declaration, relation and variable\n"
    "  :help        show this help\n"
    "  :quit        leave (also :q, :exit, or end of input)\n";

std::string trim(const std::string& text) {
  const size_t begin = text.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  return text.substr(begin, text.find_last_not_of(" \t\r") - begin + 1);
}

/// FILE, or "FILE" with the quotes removed.
std::string unquote(const std::string& text) {
  if (text.size() >= 2 && text.front() == '"' && text.back() == '"') {
    return text.substr(1, text.size() - 2);
  }
  return text;
}

class Console {
 public:
  Console(ConsoleSession& session, LineReader& reader) : session_(session), reader_(reader) {}

  /// Reads and handles inputs until :quit or the end of input.
  void loop() {
    std::string pending;
    while (true) {
      const ReadResult read = reader_.read(!pending.empty());
      if (read.kind == ReadResult::Kind::kInterrupted) {
        pending.clear();
        continue;
      }
      if (read.kind == ReadResult::Kind::kEnd) {
        if (!trim(pending).empty()) run(pending);
        return;
      }
      if (pending.empty() && trim(read.line).starts_with(":")) {
        if (!command(trim(read.line))) return;
        continue;
      }
      pending += read.line + "\n";
      if (trim(pending).empty()) {
        pending.clear();
      } else if (!syntax::is_incomplete_input(pending)) {
        run(pending);
        pending.clear();
      }
    }
  }

 private:
  void run(const std::string& input) {
    {
      InterruptGuard guard;
      session_.submit(input);
    }
    std::cout << std::flush;
  }

  /// Handles a `:command`; false for :quit.
  bool command(const std::string& line) {
    const size_t space = line.find_first_of(" \t");
    const std::string name = line.substr(0, space);
    const std::string argument = space == std::string::npos ? "" : trim(line.substr(space));
    if (name == ":quit" || name == ":q" || name == ":exit") return false;
    if (name == ":help" || name == ":h" || name == ":?") {
      std::cout << kHelp << std::flush;
    } else if (name == ":state") {
      std::cout << session_.format_state() << std::flush;
    } else if (name == ":reset") {
      session_.reset();
      std::cerr << "session reset\n";
    } else if (name == ":load") {
      if (argument.empty()) {
        std::cerr << "usage: :load FILE\n";
      } else {
        InterruptGuard guard;
        session_.load(unquote(argument));
        std::cout << std::flush;
      }
    } else {
      std::cerr << "unknown command " << name << "; :help lists the commands\n";
    }
    return true;
  }

  ConsoleSession& session_;
  LineReader& reader_;
};

}  // namespace

int run_console(const std::vector<std::string>& args) {
  po::options_description options("yagi console [options] [FILE]");
  ExecutionSettings execution;
  std::string file;
  options.add_options()("help,h", "show this help");
  add_execution_options(options, execution);
  options.add_options()("file", po::value(&file), "a program to load first");
  po::variables_map vm;
  if (auto exit = parse_options("console", options, 1, args, vm)) return *exit;
  if (auto exit = finish_execution_options("console", vm, execution)) return *exit;

  std::optional<ExecutionEnvironment> environment;
  try {
    environment.emplace("console", execution);
  } catch (const std::exception& error) {
    std::cerr << "yagi console: " << error.what() << "\n";
    return kUsageOrIo;
  }
  execution.options.cancel = &interrupted();
  // Like `yagi run`, say on stderr what makes the session reproducible (the seed).
  const bool terminal = isatty(STDIN_FILENO) != 0;
  std::cerr << "yagi console (" << describe(execution) << ")"
            << (terminal ? ". :help lists the commands, :quit leaves." : "") << "\n";
  ConsoleSession session(environment->system(), execution.options, std::cerr);
  if (!file.empty()) {
    InterruptGuard guard;
    if (session.load(file) == ConsoleSession::Result::kUnreadable) return kUsageOrIo;
  }
  std::cout << std::flush;
  std::unique_ptr<LineReader> reader = make_line_reader(terminal ? default_history_path() : "");
  Console(session, *reader).loop();
  return kOk;
}

}  // namespace yagi::cli
