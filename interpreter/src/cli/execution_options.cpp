#include "execution_options.hpp"

#include <unistd.h>

#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>
#include <stdexcept>

#include "interrupt.hpp"

namespace po = boost::program_options;

namespace yagi::cli {

namespace {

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

}  // namespace

void add_execution_options(po::options_description& options, ExecutionSettings& settings) {
  runtime::RunOptions& run = settings.options;
  options.add_options()(
      "backend", po::value(&settings.backend)->default_value("console"),
      "system interface: console, sim:FILE.json, process:COMMAND, plugin:PATH.so[:CONFIG], "
      "ros:MAPPING.json")("seed", po::value(&settings.seed),
                          "seed for pick/choose (default: random, printed)")(
      "choice", po::value(&settings.choice)->default_value("random"),
      "how pick/choose choose online: random or first")("db", po::value(&settings.db),
                                                        "persist the state to this SQLite file")(
      "max-steps", po::value(&run.max_steps)->default_value(0),
      "stop after this many online steps (0: no limit)")(
      "search-max-states", po::value(&run.search_max_states)->default_value(1000000),
      "give up a search after expanding this many states")(
      "timeout", po::value(&run.timeout_seconds)->default_value(0),
      "stop after this many seconds (0: no limit)")(
      "trace", po::value(&settings.trace),
      "write every executed action as a JSON line to this file");
}

std::optional<int> finish_execution_options(const std::string& command, const po::variables_map& vm,
                                            ExecutionSettings& settings) {
  if (settings.choice != "random" && settings.choice != "first") {
    std::cerr << "yagi " << command << ": --choice must be random or first, not '"
              << settings.choice << "'\n";
    return 2;
  }
  runtime::RunOptions& run = settings.options;
  run.choice =
      settings.choice == "first" ? runtime::ChoiceMode::kFirst : runtime::ChoiceMode::kRandom;
  run.seed = vm.count("seed") != 0U ? settings.seed : std::random_device{}();
  if (run.timeout_seconds < 0) {
    std::cerr << "yagi " << command << ": --timeout must not be negative\n";
    return 2;
  }
  return std::nullopt;
}

std::string describe(const ExecutionSettings& settings) {
  return "seed " + std::to_string(settings.options.seed) + ", choice " +
         (settings.options.choice == runtime::ChoiceMode::kFirst ? "first" : "random") +
         ", backend " + settings.backend;
}

ExecutionEnvironment::ExecutionEnvironment(const std::string& command,
                                           ExecutionSettings& settings) {
  runtime::RunOptions& run = settings.options;
  system_ = runtime::make_system_interface(settings.backend, &interrupted());
  if (!settings.db.empty()) store_ = std::make_unique<runtime::SqliteStore>(settings.db);
  if (!settings.trace.empty()) {
    trace_.open(settings.trace, std::ios::trunc);
    if (!trace_) throw std::runtime_error("cannot write trace file " + settings.trace);
    run.trace = [this](const runtime::TraceEntry& entry) {
      trace_ << trace_json(entry).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)
             << "\n"
             << std::flush;
    };
  }
  if (isatty(STDERR_FILENO) != 0) run.progress = print_progress;
  run.output = &std::cout;
  run.warning = [command](const std::string& message) {
    std::cerr << "yagi " << command << ": warning: " << message << "\n";
  };
  run.store = store_.get();
}

}  // namespace yagi::cli
