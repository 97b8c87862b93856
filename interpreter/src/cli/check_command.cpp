// `yagi check FILE...`: every syntax and semantic diagnostic of each program.

#include <boost/program_options.hpp>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>
#include <tuple>

#include "commands.hpp"
#include "diagnostic_output.hpp"
#include "yagi/frontend/program.hpp"
#include "yagi/sema/model.hpp"

namespace po = boost::program_options;

namespace yagi::cli {

int run_check(const std::vector<std::string>& args) {
  po::options_description options("yagi check [options] FILE...");
  options.add_options()("help,h", "show this help")(
      "format", po::value<std::string>()->default_value("text"), "output format: text or json")(
      "max-per-file", po::value<size_t>()->default_value(200),
      "print at most this many diagnostics per file (0: no limit)")(
      "file", po::value<std::vector<std::string>>()->default_value({}, ""), "input files");
  po::variables_map vm;
  if (auto exit = parse_options("check", options, -1, args, vm)) return *exit;
  const std::string format = vm["format"].as<std::string>();
  if (format != "text" && format != "json") {
    std::cerr << "yagi check: --format must be text or json, not '" << format << "'\n";
    return kUsageOrIo;
  }
  const auto& files = vm["file"].as<std::vector<std::string>>();
  if (files.empty()) {
    std::cerr << "yagi check: no input files\n" << options;
    return kUsageOrIo;
  }
  const size_t max_per_file = vm["max-per-file"].as<size_t>();

  bool io_error = false;
  bool errors = false;
  nlohmann::json json = nlohmann::json::array();
  // An included file checked through several roots is reported once.
  std::set<std::tuple<std::string, uint32_t, uint32_t, std::string, std::string>> seen;
  frontend::FileSystemLoader loader;
  for (const std::string& path : files) {
    frontend::Program program = frontend::load_program(path, loader);
    if (!program.loaded) {
      std::cerr << "yagi check: " << program.load_error << "\n";
      io_error = true;
      continue;
    }
    DiagnosticList diagnostics = program.diagnostics;
    sema::analyze(program, diagnostics);
    diagnostics.sort();
    std::unordered_map<std::string, size_t> per_file;
    size_t suppressed = 0;
    for (const LocatedDiagnostic& p : locate(program.sources, diagnostics)) {
      const Diagnostic& d = *p.diagnostic;
      if (!seen.emplace(p.file, d.range.bytes.begin, d.range.bytes.end, d.code, d.message).second) {
        continue;
      }
      errors = errors || d.severity == Severity::kError;
      if (max_per_file != 0 && ++per_file[p.file] > max_per_file) {
        ++suppressed;
        continue;
      }
      if (format == "json") {
        json.push_back(to_json(p));
      } else {
        print_text(std::cout, p);
      }
    }
    if (suppressed != 0) {
      std::cerr << "yagi check: " << suppressed << " more diagnostics not shown (--max-per-file)\n";
    }
  }
  if (format == "json")
    std::cout << json.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  if (io_error) return kUsageOrIo;
  return errors ? kFindings : kOk;
}

}  // namespace yagi::cli
