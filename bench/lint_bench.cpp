// bench_lint: how long linting a program takes, next to parsing it.
//
//   parse    SyntaxTree::parse of the root file's text (tree-sitter only), as bench_parse
//   load     frontend::load_program: parse, syntax diagnostics, lowering, includes
//   analyze  sema::analyze: the core's resolution and checks (what `yagi check` adds)
//   rules    lint::lint on the loaded and analysed program: every rule, per-file ignores,
//            suppressions (what `yagi-lint` adds on top of `yagi check`)
//   total    lint::lint_file: load + analyze + rules, i.e. `yagi-lint` without printing
//
// Each phase is timed R times after one untimed warm-up; medians are reported, with lines
// per second for the whole pipeline and the ratio of the lint phases to the parse time.
//
// Usage: bench_lint [--runs R] [--json] FILE

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "yagi/lint/lint.hpp"
#include "yagi/syntax/syntax_tree.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

template <typename F>
std::vector<double> time_runs(int runs, F&& f) {
  f();  // warm-up
  std::vector<double> ms;
  for (int i = 0; i < runs; ++i) {
    const auto start = Clock::now();
    f();
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
  }
  return ms;
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 5;
  bool json = false;
  std::string path;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--runs" && i + 1 < argc) {
      runs = std::max(1, std::atoi(argv[++i]));
    } else if (arg == "--json") {
      json = true;
    } else if (!arg.empty() && arg[0] != '-' && path.empty()) {
      path = arg;
    } else {
      std::cerr << "usage: bench_lint [--runs R] [--json] FILE\n";
      return 2;
    }
  }
  if (path.empty()) {
    std::cerr << "usage: bench_lint [--runs R] [--json] FILE\n";
    return 2;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::cerr << "bench_lint: cannot read " << path << "\n";
    return 2;
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  const size_t lines = static_cast<size_t>(std::count(text.begin(), text.end(), '\n'));

  yagi::frontend::FileSystemLoader loader;
  const yagi::lint::LintConfig config;
  size_t findings = 0;

  const auto parse = time_runs(runs, [&] {
    const auto tree = yagi::syntax::SyntaxTree::parse(text);
    if (tree.has_errors()) std::exit(3);
  });
  const auto load = time_runs(runs, [&] { (void)yagi::frontend::load_program(path, loader); });
  yagi::frontend::Program program = yagi::frontend::load_program(path, loader);
  if (!program.loaded) {
    std::cerr << "bench_lint: " << program.load_error << "\n";
    return 2;
  }
  yagi::DiagnosticList core = program.diagnostics;
  const auto analyze = time_runs(runs, [&] {
    yagi::DiagnosticList scratch;
    (void)yagi::sema::analyze(program, scratch);
  });
  const yagi::sema::SemanticModel model = yagi::sema::analyze(program, core);
  const auto rules = time_runs(
      runs, [&] { findings = yagi::lint::lint(program, model, core, config).findings.size(); });
  const auto total = time_runs(runs, [&] { (void)yagi::lint::lint_file(path, loader, config); });

  const double p = median(parse);
  const double t = median(total);
  const double r = median(rules);
  if (json) {
    std::cout << "{\"file\": \"" << path << "\", \"lines\": " << lines
              << ", \"bytes\": " << text.size() << ", \"runs\": " << runs
              << ", \"findings\": " << findings << ", \"parse_ms\": " << p
              << ", \"load_ms\": " << median(load) << ", \"analyze_ms\": " << median(analyze)
              << ", \"rules_ms\": " << r << ", \"total_ms\": " << t
              << ", \"lines_per_second\": " << static_cast<double>(lines) / (t / 1000)
              << ", \"rules_to_parse\": " << r / p << ", \"total_to_parse\": " << t / p << "}\n";
    return 0;
  }
  std::cout << "input: " << lines << " lines, " << text.size() << " bytes, " << findings
            << " findings; " << runs << " runs, medians\n"
            << "  parse    " << p << " ms\n"
            << "  load     " << median(load) << " ms (parse + lower + includes)\n"
            << "  analyze  " << median(analyze) << " ms (core checks)\n"
            << "  rules    " << r << " ms (lint rules + suppressions) = " << r / p << " x parse\n"
            << "  total    " << t << " ms (load + analyze + rules) = " << t / p << " x parse, "
            << static_cast<long>(static_cast<double>(lines) / (t / 1000)) << " lines/s\n";
  return 0;
}
