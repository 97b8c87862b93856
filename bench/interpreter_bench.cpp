// bench_interpreter: how fast the YAGI interpreter executes one program.
//
//   (a) online: primitive actions per second over Interpreter::run(), the actions counted
//       through RunOptions::trace;
//   (b) search: states expanded per second of planning. The count is
//       Interpreter::search_states() (the states expanded by the searches that found a plan);
//       the planning time is from the start of run() to the first traced action, which is
//       the plan's first action, executed right after planning. That is exact for programs
//       whose first action comes from their first (and only) search, such as the instances
//       of bench/generate_instances.py: what runs before it there is a few top-level
//       assignments;
//   (c) memory per expanded state: the growth of the peak resident set (VmHWM in
//       /proc/self/status) over one run, divided by the states it expanded. This is measured
//       on the first run, in a fresh process, before any timed run has grown the heap; the
//       peak is reset to the current resident set first (writing 5 to /proc/self/clear_refs)
//       when the kernel allows it.
//
// Every run uses `--choice first` semantics (deterministic) and a system interface that
// answers every signal with success and no bindings and never delivers an event, so a run
// measures the interpreter alone. The interpreter is constructed anew for each run; only
// run() is timed. All runs must execute the same actions and expand the same states, or the
// benchmark exits with status 3.
//
// Usage: bench_interpreter [--runs R] [--min-time S] [--search-max-states N] [--timeout S]
//                          [--json] FILE

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "yagi/frontend/program.hpp"
#include "yagi/runtime/interpreter.hpp"
#include "yagi/runtime/system_interface.hpp"
#include "yagi/sema/model.hpp"

namespace {

using Clock = std::chrono::steady_clock;
namespace runtime = yagi::runtime;

constexpr int kOk = 0;
constexpr int kUsage = 1;
constexpr int kProgramErrors = 2;
constexpr int kRunFailed = 3;

struct Options {
  std::string path;
  int runs = 5;
  double min_time = 0;  // keep timing runs until they add up to this many seconds
  uint64_t search_max_states = 10000000;
  double timeout = 0;
  bool json = false;
};

void usage(std::ostream& out) {
  out << "usage: bench_interpreter [--runs R] [--min-time S] [--search-max-states N]"
         " [--timeout S] [--json] FILE\n"
         "  --runs R               timed runs after the first (memory) run (default 5)\n"
         "  --min-time S           more timed runs until they total S seconds (default 0;"
         " at most 10000 runs)\n"
         "  --search-max-states N  give up a search after N states (default 10000000)\n"
         "  --timeout S            give up a run after S seconds (default 0: none)\n"
         "  --json                 one JSON object instead of text\n";
}

std::optional<Options> parse_options(int argc, char** argv) {
  Options options;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    const bool has_value = i + 1 < argc;
    try {
      if (arg == "--runs" && has_value) {
        options.runs = std::stoi(argv[++i]);
        if (options.runs < 1) return std::nullopt;
      } else if (arg == "--min-time" && has_value) {
        options.min_time = std::stod(argv[++i]);
        if (options.min_time < 0) return std::nullopt;
      } else if (arg == "--search-max-states" && has_value) {
        options.search_max_states = std::stoull(argv[++i]);
      } else if (arg == "--timeout" && has_value) {
        options.timeout = std::stod(argv[++i]);
        if (options.timeout < 0) return std::nullopt;
      } else if (arg == "--json") {
        options.json = true;
      } else if (!arg.empty() && arg[0] != '-' && options.path.empty()) {
        options.path = std::string(arg);
      } else {
        return std::nullopt;
      }
    } catch (const std::exception&) {
      return std::nullopt;
    }
  }
  if (options.path.empty()) return std::nullopt;
  return options;
}

/// Answers every signal with success and no bindings; never delivers an event.
class NullSystem final : public runtime::SystemInterface {
 public:
  runtime::SignalResult execute(const runtime::SignalRequest&) override { return {}; }
  std::vector<runtime::ExogenousEvent> poll_events(uint64_t) override { return {}; }
};

/// A field of /proc/self/status in kB ("VmHWM", "VmRSS"), or -1.
long status_kb(std::string_view field) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.size() > field.size() && line.compare(0, field.size(), field) == 0 &&
        line[field.size()] == ':') {
      return std::strtol(line.c_str() + field.size() + 1, nullptr, 10);
    }
  }
  return -1;
}

/// Resets VmHWM to the current resident set (Linux 4.0 and later); false if refused.
bool reset_peak_rss() {
  std::ofstream out("/proc/self/clear_refs");
  if (!out) return false;
  out << "5";
  out.flush();
  return static_cast<bool>(out);
}

struct RunResult {
  bool ok = false;
  std::string failure;
  double seconds = 0;
  double search_seconds = 0;  // start of run() to the first traced action
  uint64_t actions = 0;
  uint64_t steps = 0;
  uint64_t states = 0;
};

RunResult run_once(const yagi::frontend::Program& program, const yagi::sema::SemanticModel& model,
                   const Options& options) {
  RunResult result;
  NullSystem system;
  runtime::RunOptions run_options;
  run_options.choice = runtime::ChoiceMode::kFirst;
  run_options.seed = 1;
  run_options.search_max_states = options.search_max_states;
  run_options.timeout_seconds = options.timeout;
  run_options.warning = [](const std::string& message) {
    std::cerr << "bench_interpreter: warning: " << message << "\n";
  };
  Clock::time_point start;
  std::optional<Clock::time_point> first_action;
  run_options.trace = [&](const runtime::TraceEntry&) {
    if (!first_action) first_action = Clock::now();
    ++result.actions;
  };
  runtime::Interpreter interpreter(program, model, system, std::move(run_options));
  start = Clock::now();
  const runtime::Outcome outcome = interpreter.run();
  const Clock::time_point end = Clock::now();
  result.seconds = std::chrono::duration<double>(end - start).count();
  result.search_seconds =
      std::chrono::duration<double>((first_action ? *first_action : end) - start).count();
  result.steps = interpreter.steps();
  result.states = interpreter.search_states();
  result.ok = outcome.ok;
  if (!outcome.ok) {
    result.failure = outcome.failure ? outcome.failure->message : "failed";
  }
  return result;
}

struct Summary {
  double median = 0;
  double min = 0;
  double max = 0;
};

Summary summarize(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  const double median = n % 2 == 1 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2;
  return {median, values.front(), values.back()};
}

std::string fixed(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  return buffer;
}

std::string json_string(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", static_cast<unsigned>(c));
      out += buffer;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string json_summary(const Summary& s, int digits) {
  return "{\"median\": " + fixed(s.median, digits) + ", \"min\": " + fixed(s.min, digits) +
         ", \"max\": " + fixed(s.max, digits) + "}";
}

}  // namespace

int main(int argc, char** argv) {
  const std::optional<Options> parsed = parse_options(argc, argv);
  if (!parsed) {
    usage(std::cerr);
    return kUsage;
  }
  const Options& options = *parsed;

  // `yagi check`: load and analyse; refuse a program with errors.
  const Clock::time_point check_start = Clock::now();
  yagi::frontend::FileSystemLoader loader;
  const yagi::frontend::Program program = yagi::frontend::load_program(options.path, loader);
  if (!program.loaded) {
    std::cerr << "bench_interpreter: " << program.load_error << "\n";
    return kUsage;
  }
  yagi::DiagnosticList diagnostics = program.diagnostics;
  const yagi::sema::SemanticModel model = yagi::sema::analyze(program, diagnostics);
  const double check_ms =
      std::chrono::duration<double, std::milli>(Clock::now() - check_start).count();
  if (diagnostics.has_errors()) {
    diagnostics.sort();
    for (const yagi::Diagnostic& d : diagnostics.all()) {
      if (d.severity != yagi::Severity::kError) continue;
      const yagi::Position p = program.sources.start_of(d.range);
      std::cerr << program.sources.file(d.range.file).path << ":" << p.line << ":" << p.column
                << ": error[" << d.code << "]: " << d.message << "\n";
    }
    std::cerr << "bench_interpreter: refusing to benchmark a program with errors\n";
    return kProgramErrors;
  }

  // Run 0: memory, in a process whose heap no run has grown yet.
  const bool peak_reset = reset_peak_rss();
  const long rss_before_kb = peak_reset ? status_kb("VmRSS") : status_kb("VmHWM");
  const RunResult first = run_once(program, model, options);
  const long peak_after_kb = status_kb("VmHWM");
  if (!first.ok) {
    std::cerr << "bench_interpreter: the run failed: " << first.failure << "\n";
    return kRunFailed;
  }
  const long growth_kb = std::max(0L, peak_after_kb - rss_before_kb);

  std::vector<double> seconds;
  std::vector<double> search_seconds;
  double total_seconds = 0;
  constexpr int kMaxRuns = 10000;
  for (int i = 0; i < kMaxRuns && (i < options.runs || total_seconds < options.min_time); ++i) {
    const RunResult r = run_once(program, model, options);
    if (!r.ok) {
      std::cerr << "bench_interpreter: run " << i + 1 << " failed: " << r.failure << "\n";
      return kRunFailed;
    }
    if (r.actions != first.actions || r.states != first.states || r.steps != first.steps) {
      std::cerr << "bench_interpreter: run " << i + 1 << " differs from the first (actions "
                << r.actions << " vs " << first.actions << ", states " << r.states << " vs "
                << first.states << ")\n";
      return kRunFailed;
    }
    seconds.push_back(r.seconds);
    search_seconds.push_back(r.search_seconds);
    total_seconds += r.seconds;
  }

  const int runs = static_cast<int>(seconds.size());
  const Summary run_s = summarize(seconds);
  std::vector<double> actions_per_s;
  for (const double s : seconds) actions_per_s.push_back(static_cast<double>(first.actions) / s);
  const Summary aps = summarize(actions_per_s);
  const bool searched = first.states > 0;
  Summary search_s;
  Summary sps;
  double bytes_per_state = 0;
  if (searched) {
    search_s = summarize(search_seconds);
    std::vector<double> states_per_s;
    for (const double s : search_seconds) {
      states_per_s.push_back(static_cast<double>(first.states) / s);
    }
    sps = summarize(states_per_s);
    bytes_per_state = static_cast<double>(growth_kb) * 1024.0 / static_cast<double>(first.states);
  }

  if (options.json) {
    std::cout << "{\"file\": " << json_string(options.path) << ", \"runs\": " << runs
              << ", \"check_ms\": " << fixed(check_ms, 3) << ", \"actions\": " << first.actions
              << ", \"steps\": " << first.steps << ", \"states\": " << first.states
              << ",\n \"run_ms\": "
              << json_summary({run_s.median * 1e3, run_s.min * 1e3, run_s.max * 1e3}, 3)
              << ",\n \"actions_per_s\": " << json_summary(aps, 0);
    if (searched) {
      std::cout << ",\n \"search_ms\": "
                << json_summary({search_s.median * 1e3, search_s.min * 1e3, search_s.max * 1e3},
                                3)
                << ",\n \"states_per_s\": " << json_summary(sps, 0);
    }
    std::cout << ",\n \"memory\": {\"peak_reset\": " << (peak_reset ? "true" : "false")
              << ", \"rss_before_kb\": " << rss_before_kb
              << ", \"peak_after_kb\": " << peak_after_kb << ", \"growth_kb\": " << growth_kb;
    if (searched) std::cout << ", \"bytes_per_state\": " << fixed(bytes_per_state, 1);
    std::cout << "}}\n";
    return kOk;
  }
  std::cout << "input: " << options.path << " (checked in " << fixed(check_ms, 2) << " ms)\n"
            << "run, " << runs << " timed runs after 1 memory run: median "
            << fixed(run_s.median * 1e3, 3) << " ms (min " << fixed(run_s.min * 1e3, 3)
            << ", max " << fixed(run_s.max * 1e3, 3) << "), " << first.actions << " actions, "
            << first.steps << " steps\n"
            << "online: median " << fixed(aps.median, 0) << " actions/s\n";
  if (searched) {
    std::cout << "search: " << first.states << " states expanded, planning median "
              << fixed(search_s.median * 1e3, 3) << " ms, " << fixed(sps.median, 0)
              << " states/s (min " << fixed(sps.min, 0) << ", max " << fixed(sps.max, 0)
              << ")\n";
  }
  std::cout << "memory (first run): peak RSS " << rss_before_kb << " kB -> " << peak_after_kb
            << " kB (" << (peak_reset ? "peak reset before the run" : "peak not resettable")
            << "), growth " << growth_kb << " kB";
  if (searched) std::cout << " = " << fixed(bytes_per_state, 1) << " bytes/state";
  std::cout << "\n";
  return kOk;
}
