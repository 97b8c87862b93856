#pragma once

#include <string>
#include <vector>

namespace yagi::cli {

/// Exit codes shared by every subcommand.
enum ExitCode : int { kOk = 0, kFindings = 1, kUsageOrIo = 2 };

int run_parse(const std::vector<std::string>& args);
int run_check(const std::vector<std::string>& args);
int run_run(const std::vector<std::string>& args);

}  // namespace yagi::cli
