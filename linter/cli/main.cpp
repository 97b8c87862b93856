// `yagi-lint [options] [FILE|DIR...]`: every diagnostic of `yagi check` plus the lint rules'
// findings, with fixes. Exit status: 0 when no finding reaches the --fail-on level (default
// error), 1 when one does, 2 for usage, configuration, I/O or internal errors.

#include <boost/program_options.hpp>
#include <iostream>

#include "driver.hpp"

namespace po = boost::program_options;

namespace {

constexpr int kUsage = 2;

std::vector<std::string> split_list(const std::vector<std::string>& values) {
  std::vector<std::string> out;
  for (const std::string& value : values) {
    std::string current;
    for (char c : value + ",") {
      if (c == ',') {
        if (!current.empty()) out.push_back(current);
        current.clear();
      } else if (c != ' ') {
        current += c;
      }
    }
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  po::options_description visible("usage: yagi-lint [options] [FILE|DIR...]\n\noptions");
  visible.add_options()("help,h", "show this help")("version", "print the version")(
      "format", po::value<std::string>()->default_value("text"),
      "output format: text, json, sarif or github")(
      "fix", "apply the safe fixes (and, with --unsafe-fixes, the unsafe ones)")(
      "unsafe-fixes", "include unsafe fixes in --fix and --diff")(
      "diff", "print the fixes as a unified diff instead of writing them; exit 1 if any")(
      "statistics", "print the number of findings per rule instead of the findings")(
      "exit-zero", "exit 0 even when there are findings (2 still means an error)")(
      "fail-on", po::value<std::string>()->default_value("error"),
      "lowest level that makes the exit status 1: error, warning or info")(
      "config", po::value<std::string>(),
      "use this configuration file instead of searching for yagi-lint.toml")(
      "select", po::value<std::vector<std::string>>()->composing(),
      "rules to enable instead of the configured set (codes, names, prefixes, ALL)")(
      "extend-select", po::value<std::vector<std::string>>()->composing(),
      "rules to enable in addition")("ignore", po::value<std::vector<std::string>>()->composing(),
                                     "rules to turn off")(
      "force-exclude", "apply the configuration's exclude to files named explicitly too")(
      "list-rules", "list every rule with its code, name, default level and fixes");
  po::options_description hidden;
  hidden.add_options()("path", po::value<std::vector<std::string>>()->default_value({}, ""), "");
  po::options_description all;
  all.add(visible).add(hidden);
  po::positional_options_description positional;
  positional.add("path", -1);

  po::variables_map vm;
  try {
    po::store(po::command_line_parser(argc, argv).options(all).positional(positional).run(), vm);
    po::notify(vm);
  } catch (const po::error& error) {
    std::cerr << "yagi-lint: " << error.what() << "\n" << visible;
    return kUsage;
  }
  if (vm.count("help")) {
    std::cout << visible;
    return 0;
  }
  if (vm.count("version")) {
    std::cout << "yagi-lint 0.1.0\n";
    return 0;
  }

  yagi::lint::cli::Options options;
  options.paths = vm["path"].as<std::vector<std::string>>();
  if (options.paths.empty()) options.paths.push_back(".");
  options.format = vm["format"].as<std::string>();
  if (options.format != "text" && options.format != "json" && options.format != "sarif" &&
      options.format != "github") {
    std::cerr << "yagi-lint: --format must be text, json, sarif or github, not '" << options.format
              << "'\n";
    return kUsage;
  }
  const auto fail_on = yagi::lint::parse_level(vm["fail-on"].as<std::string>());
  if (!fail_on || *fail_on == yagi::lint::Level::kOff) {
    std::cerr << "yagi-lint: --fail-on must be error, warning or info\n";
    return kUsage;
  }
  options.fail_on = *fail_on;
  options.fix = vm.count("fix") != 0;
  options.unsafe_fixes = vm.count("unsafe-fixes") != 0;
  options.diff = vm.count("diff") != 0;
  options.statistics = vm.count("statistics") != 0;
  options.exit_zero = vm.count("exit-zero") != 0;
  options.force_exclude = vm.count("force-exclude") != 0;
  if (vm.count("config")) options.config = vm["config"].as<std::string>();
  if (vm.count("select")) options.select = split_list(vm["select"].as<std::vector<std::string>>());
  if (vm.count("extend-select")) {
    options.extend_select = split_list(vm["extend-select"].as<std::vector<std::string>>());
  }
  if (vm.count("ignore")) options.ignore = split_list(vm["ignore"].as<std::vector<std::string>>());
  if (options.fix && options.diff) {
    std::cerr << "yagi-lint: --fix and --diff exclude each other\n";
    return kUsage;
  }
  if (vm.count("list-rules")) {
    yagi::lint::cli::write_rule_list(std::cout);
    return 0;
  }
  try {
    return yagi::lint::cli::run(options);
  } catch (const std::exception& error) {
    std::cerr << "yagi-lint: internal error: " << error.what() << "\n";
    return kUsage;
  }
}
