#pragma once

// What `yagi run` and `yagi console` share: the options that say where actions go and how a
// run is bounded (--backend, --seed, --choice, --db, --max-steps, --search-max-states,
// --timeout, --trace), and the backend, store and trace file they open.

#include <boost/program_options.hpp>
#include <fstream>
#include <memory>
#include <optional>
#include <string>

#include "yagi/runtime/interpreter.hpp"
#include "yagi/runtime/store.hpp"
#include "yagi/runtime/system_interface.hpp"

namespace yagi::cli {

struct ExecutionSettings {
  std::string backend = "console";
  std::string db;
  std::string trace;
  std::string choice = "random";
  uint64_t seed = 0;
  runtime::RunOptions options;
};

/// Adds the shared options to `options`, bound to `settings`.
void add_execution_options(boost::program_options::options_description& options,
                           ExecutionSettings& settings);

/// After parsing: checks the values and fills options.choice and options.seed (random and
/// reported when --seed is absent). Returns an exit code when a value is wrong (printed).
std::optional<int> finish_execution_options(const std::string& command,
                                            const boost::program_options::variables_map& vm,
                                            ExecutionSettings& settings);

/// "seed 42, choice random, backend console", as the commands report it.
std::string describe(const ExecutionSettings& settings);

/// The backend, the store and the trace file of `settings`, opened, and settings.options
/// wired to them: `F;` to stdout, warnings and search progress (on a terminal) to stderr.
class ExecutionEnvironment {
 public:
  /// Throws std::runtime_error with a message for a backend that cannot start, a database
  /// that cannot be opened or a trace file that cannot be written. `command` prefixes the
  /// warnings ("yagi run: warning: ...").
  ExecutionEnvironment(const std::string& command, ExecutionSettings& settings);
  ExecutionEnvironment(const ExecutionEnvironment&) = delete;
  ExecutionEnvironment& operator=(const ExecutionEnvironment&) = delete;

  runtime::SystemInterface& system() { return *system_; }

 private:
  std::unique_ptr<runtime::SystemInterface> system_;
  std::unique_ptr<runtime::SqliteStore> store_;
  std::ofstream trace_;
};

}  // namespace yagi::cli
