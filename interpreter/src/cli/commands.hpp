#pragma once

#include <boost/program_options.hpp>
#include <optional>
#include <string>
#include <vector>

namespace yagi::cli {

/// Exit codes shared by every subcommand.
enum ExitCode : int { kOk = 0, kFindings = 1, kUsageOrIo = 2 };

/// Parses a subcommand's arguments into `vm`, with FILE arguments bound to the option "file"
/// (at most `max_files`, -1 for any number). Returns an exit code when the command should stop
/// now: a usage error (printed with the options) or `--help` (printed).
std::optional<int> parse_options(const std::string& command,
                                 const boost::program_options::options_description& options,
                                 int max_files, const std::vector<std::string>& args,
                                 boost::program_options::variables_map& vm);

int run_parse(const std::vector<std::string>& args);
int run_check(const std::vector<std::string>& args);
int run_run(const std::vector<std::string>& args);
int run_console(const std::vector<std::string>& args);

}  // namespace yagi::cli
