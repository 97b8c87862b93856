// `yagi run FILE`: check the program, then execute it online against a system interface.

#include <unistd.h>

#include <atomic>
#include <boost/program_options.hpp>
#include <csignal>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>

#include "commands.hpp"
#include "diagnostic_output.hpp"
#include "yagi/frontend/program.hpp"
#include "yagi/runtime/interpreter.hpp"
#include "yagi/sema/model.hpp"

namespace po = boost::program_options;

namespace yagi::cli {

namespace {

std::atomic<bool> g_interrupted{false};

extern "C" void on_interrupt(int) { g_interrupted.store(true); }

/// SIGINT/SIGTERM stop the run at the next step, so the database keeps its last completed
/// step and the state can still be printed.
class InterruptGuard {
 public:
  InterruptGuard() {
    previous_int_ = std::signal(SIGINT, on_interrupt);
    previous_term_ = std::signal(SIGTERM, on_interrupt);
  }
  ~InterruptGuard() {
    std::signal(SIGINT, previous_int_);
    std::signal(SIGTERM, previous_term_);
  }

 private:
  void (*previous_int_)(int);
  void (*previous_term_)(int);
};

std::string where(const SourceManager& sources, const SourceRange& range) {
  if (!range.valid()) return "?";
  const Position p = sources.start_of(range);
  return sources.file(range.file).path + ":" + std::to_string(p.line) + ":" +
         std::to_string(p.column);
}

void report_failure(const SourceManager& sources, const runtime::Failure& failure) {
  std::cerr << where(sources, failure.range) << ": run failed: " << failure.message << "\n";
  for (const runtime::StackFrame& frame : failure.stack) {
    std::cerr << "  in " << frame.description;
    if (frame.call_site.valid()) std::cerr << ", called at " << where(sources, frame.call_site);
    std::cerr << "\n";
  }
}

nlohmann::json trace_json(const runtime::TraceEntry& entry) {
  nlohmann::json line = {{"step", entry.step}, {"action", entry.action}, {"args", entry.arguments}};
  line["signal"] = entry.signal ? nlohmann::json(*entry.signal) : nlohmann::json(nullptr);
  if (!entry.bindings.empty()) line["bindings"] = entry.bindings;
  return line;
}

void print_progress(const runtime::SearchProgress& progress) {
  const double rate =
      progress.seconds > 0 ? static_cast<double>(progress.expanded) / progress.seconds : 0;
  std::cerr << "\rsearch: " << progress.expanded << " states expanded, depth " << progress.depth
            << ", " << std::fixed << std::setprecision(0) << rate << " states/s   " << std::flush;
}

struct RunArguments {
  std::string file;
  std::string procedure;
  std::string backend = "console";
  std::string db;
  std::string trace;
  bool print_state = false;
  runtime::RunOptions options;
};

/// Parses the options; returns an exit code when the command should stop now.
std::optional<int> parse_arguments(const std::vector<std::string>& args, RunArguments& out) {
  po::options_description options("yagi run [options] FILE");
  std::string choice;
  uint64_t seed = 0;
  options.add_options()("help,h", "show this help")(
      "proc", po::value(&out.procedure), "call this procedure after the top-level items")(
      "backend", po::value(&out.backend)->default_value("console"),
      "system interface: console, sim:FILE.json, process:COMMAND, plugin:PATH.so[:CONFIG]")(
      "seed", po::value(&seed), "seed for pick/choose (default: random, printed)")(
      "choice", po::value(&choice)->default_value("random"),
      "how pick/choose choose online: random or first")("db", po::value(&out.db),
                                                        "persist the state to this SQLite file")(
      "max-steps", po::value(&out.options.max_steps)->default_value(0),
      "stop after this many online steps (0: no limit)")(
      "search-max-states", po::value(&out.options.search_max_states)->default_value(1000000),
      "give up a search after expanding this many states")(
      "timeout", po::value(&out.options.timeout_seconds)->default_value(0),
      "stop after this many seconds (0: no limit)")(
      "trace", po::value(&out.trace), "write every executed action as a JSON line to this file")(
      "print-state", po::bool_switch(&out.print_state),
      "print every relation after the run, also after a failure")("file", po::value(&out.file),
                                                                  "the program");
  po::variables_map vm;
  if (auto exit = parse_options("run", options, 1, args, vm)) return *exit;
  if (out.file.empty()) {
    std::cerr << "yagi run: no program given\n" << options;
    return kUsageOrIo;
  }
  if (choice != "random" && choice != "first") {
    std::cerr << "yagi run: --choice must be random or first, not '" << choice << "'\n";
    return kUsageOrIo;
  }
  out.options.choice =
      choice == "first" ? runtime::ChoiceMode::kFirst : runtime::ChoiceMode::kRandom;
  out.options.seed = vm.count("seed") != 0U ? seed : std::random_device{}();
  if (out.options.timeout_seconds < 0) {
    std::cerr << "yagi run: --timeout must not be negative\n";
    return kUsageOrIo;
  }
  return std::nullopt;
}

}  // namespace

int run_run(const std::vector<std::string>& args) {
  RunArguments run;
  if (auto exit = parse_arguments(args, run)) return *exit;

  frontend::FileSystemLoader loader;
  frontend::Program program = frontend::load_program(run.file, loader);
  if (!program.loaded) {
    std::cerr << "yagi run: " << program.load_error << "\n";
    return kUsageOrIo;
  }
  DiagnosticList diagnostics = program.diagnostics;
  const sema::SemanticModel model = sema::analyze(program, diagnostics);
  diagnostics.sort();
  for (const LocatedDiagnostic& d : locate(program.sources, diagnostics)) print_text(std::cerr, d);
  if (diagnostics.has_errors()) {
    std::cerr << "yagi run: " << run.file << " has errors; nothing was run\n";
    return kUsageOrIo;
  }

  if (!run.procedure.empty() && model.procedure(run.procedure) == nullptr &&
      model.action(run.procedure) == nullptr) {
    std::cerr << "yagi run: --proc " << run.procedure << ": " << run.file
              << " declares no procedure or action of that name\n";
    return kUsageOrIo;
  }

  std::unique_ptr<runtime::SystemInterface> system;
  std::unique_ptr<runtime::SqliteStore> store;
  std::ofstream trace;
  try {
    system = runtime::make_system_interface(run.backend);
    if (!run.db.empty()) store = std::make_unique<runtime::SqliteStore>(run.db);
  } catch (const std::exception& error) {
    std::cerr << "yagi run: " << error.what() << "\n";
    return kUsageOrIo;
  }
  if (!run.trace.empty()) {
    trace.open(run.trace, std::ios::trunc);
    if (!trace) {
      std::cerr << "yagi run: cannot write trace file " << run.trace << "\n";
      return kUsageOrIo;
    }
    run.options.trace = [&trace](const runtime::TraceEntry& entry) {
      trace << trace_json(entry).dump() << "\n" << std::flush;
    };
  }
  if (isatty(STDERR_FILENO) != 0) run.options.progress = print_progress;
  run.options.output = &std::cout;
  run.options.warning = [](const std::string& message) {
    std::cerr << "yagi run: warning: " << message << "\n";
  };
  run.options.store = store.get();
  g_interrupted.store(false);
  run.options.cancel = &g_interrupted;

  std::cerr << "yagi run " << run.file << " (seed " << run.options.seed << ", choice "
            << (run.options.choice == runtime::ChoiceMode::kFirst ? "first" : "random")
            << ", backend " << run.backend << ")\n";
  runtime::Outcome outcome;
  std::optional<runtime::Interpreter> interpreter;
  {
    InterruptGuard guard;
    interpreter.emplace(program, model, *system, run.options);
    outcome = interpreter->run();
    if (outcome.ok && !run.procedure.empty()) outcome = interpreter->call(run.procedure, {});
  }
  if (!outcome.ok && outcome.failure) report_failure(program.sources, *outcome.failure);
  if (run.print_state) std::cout << interpreter->format_state() << std::flush;
  return outcome.ok ? kOk : kFindings;
}

}  // namespace yagi::cli
