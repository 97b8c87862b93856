// bench_format: how fast yagi-fmt formats one file, compared with parsing it.
//
//   parse    SyntaxTree::parse of the input (what every tool pays first)
//   print    the formatting pass alone: concrete tree -> formatted text (Writer + Printer)
//   format   format_document(tree): analysing the input (syntax diagnostics, lowering,
//            comments), the formatting pass, and the safety checks on the output (parse it
//            again, its syntax diagnostics, lowering, AST and comment comparison)
//
// Each is run R times after one untimed warm-up; the median is reported, with min and max.
// The input must be free of syntax errors (exit 2), and must format successfully to a text
// that formats to itself (exit 3 otherwise), so a broken formatter cannot report a good time.
//
// Usage: bench_format [--runs R] [--json] FILE

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "pipeline.hpp"
#include "yagi/format/format.hpp"
#include "yagi/syntax/syntax_tree.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using yagi::syntax::SyntaxTree;
namespace fmt = yagi::format;

constexpr int kOk = 0;
constexpr int kUsage = 1;
constexpr int kSyntaxErrors = 2;
constexpr int kNotFormatted = 3;

struct Stats {
  double median = 0;
  double min = 0;
  double max = 0;
};

/// Milliseconds of `work`, `runs` times after one warm-up.
Stats measure(int runs, const std::function<void()>& work) {
  work();
  std::vector<double> times;
  for (int i = 0; i < runs; ++i) {
    const auto start = Clock::now();
    work();
    times.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
  }
  std::sort(times.begin(), times.end());
  return {times[times.size() / 2], times.front(), times.back()};
}

void usage(std::ostream& out) {
  out << "usage: bench_format [--runs R] [--json] FILE\n"
         "  --runs R  timed runs of each measurement (default 5)\n"
         "  --json    print the results as one JSON object\n";
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 5;
  bool json = false;
  std::string path;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--runs" && i + 1 < argc) {
      runs = std::atoi(argv[++i]);
    } else if (arg == "--json") {
      json = true;
    } else if (arg == "--help" || arg == "-h") {
      usage(std::cout);
      return kOk;
    } else if (!arg.empty() && arg[0] != '-' && path.empty()) {
      path = arg;
    } else {
      usage(std::cerr);
      return kUsage;
    }
  }
  if (path.empty() || runs < 1) {
    usage(std::cerr);
    return kUsage;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::cerr << "bench_format: cannot read " << path << "\n";
    return kUsage;
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  const size_t lines = static_cast<size_t>(std::count(text.begin(), text.end(), '\n'));

  const SyntaxTree tree = SyntaxTree::parse(text);
  fmt::FormatResult result = fmt::format_document(tree, {});
  if (result.status == fmt::Status::kSyntaxErrors) {
    std::cerr << "bench_format: " << path << " has syntax errors\n";
    return kSyntaxErrors;
  }
  if (result.status != fmt::Status::kFormatted) {
    std::cerr << "bench_format: not formatted: " << result.diagnostics.all().front().message
              << "\n";
    return kNotFormatted;
  }
  const fmt::FormatResult again = fmt::format_text(result.text, {});
  if (again.status != fmt::Status::kFormatted || again.changed()) {
    std::cerr << "bench_format: the formatted text is not a fixed point\n";
    return kNotFormatted;
  }
  const size_t changed_bytes = result.edits.empty() ? 0 : result.edits.front().new_text.size();

  const Stats parse = measure(runs, [&] { SyntaxTree::parse(text); });
  fmt::FormatResult scratch;
  const std::optional<fmt::Prepared> prepared = fmt::prepare(tree, {}, scratch);
  const Stats print = measure(runs, [&] { fmt::print(*prepared, false, scratch); });
  const Stats format = measure(runs, [&] { fmt::format_document(tree, {}); });

  const auto per_second = [&](const Stats& s) {
    return static_cast<double>(lines) / s.median * 1000;
  };
  if (json) {
    std::cout << "{\"file\": \"" << path << "\", \"lines\": " << lines
              << ", \"bytes\": " << text.size() << ", \"runs\": " << runs
              << ", \"parse_ms\": " << parse.median << ", \"print_ms\": " << print.median
              << ", \"format_ms\": " << format.median
              << ", \"print_lines_per_s\": " << per_second(print)
              << ", \"format_lines_per_s\": " << per_second(format)
              << ", \"print_over_parse\": " << print.median / parse.median
              << ", \"format_over_parse\": " << format.median / parse.median << "}\n";
    return kOk;
  }
  std::cout << "input: " << path << ": " << lines << " lines, " << text.size() << " bytes; "
            << "formatting changes " << (result.edits.empty() ? "nothing" : "it") << " (edit of "
            << changed_bytes << " bytes); " << runs << " runs\n";
  const auto row = [&](const char* name, const Stats& s) {
    std::cout << "  " << name << ": median " << s.median << " ms (min " << s.min << ", max "
              << s.max << "), " << static_cast<long>(per_second(s)) << " lines/s, "
              << s.median / parse.median << " x parse\n";
  };
  row("parse ", parse);
  row("print ", print);
  row("format", format);
  return kOk;
}
