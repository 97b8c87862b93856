// `yagi-fmt`: formats YAGI files in place, or checks / diffs them (docs/formatting.md).
//
// Exit status: 0 everything is (now) formatted; 1 with --check or --diff, some file would
// change; 2 usage, I/O or configuration errors, syntax errors, or a refusal.

#include <boost/program_options.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include "files.hpp"
#include "yagi/format/config.hpp"
#include "yagi/format/format.hpp"
#include "yagi/format/unified_diff.hpp"
#include "yagi/source/line_index.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;
using namespace yagi;
using namespace yagi::format;
using namespace yagi::format::cli;

namespace {

constexpr int kOk = 0;
constexpr int kWouldChange = 1;
constexpr int kError = 2;

const char* const kUsage =
    "usage: yagi-fmt [options] [FILE|DIR...]\n"
    "\n"
    "Formats YAGI files in place (directories: every .y and .yagi file below them).\n"
    "Without files, or with `-`, reads standard input and writes the result to standard\n"
    "output. Settings come from the nearest .yagi-fmt.toml above each file; options override\n"
    "it.\n"
    "\n"
    "exit status: 0 formatted, 1 would change (--check, --diff), 2 errors\n";

struct Settings {
  bool check = false;
  bool diff = false;
  bool tolerate = false;
  std::optional<std::string> stdin_path;
  std::optional<LineRange> range;
  std::optional<uint32_t> indent;
  std::optional<uint32_t> line_width;
};

struct Outcome {
  bool error = false;
  bool would_change = false;
};

/// `START:END`, 1-based lines, START <= END.
std::optional<LineRange> parse_range(const std::string& text) {
  const size_t colon = text.find(':');
  if (colon == std::string::npos) return std::nullopt;
  try {
    size_t used = 0;
    const unsigned long first = std::stoul(text.substr(0, colon), &used);
    if (used != colon) return std::nullopt;
    const std::string rest = text.substr(colon + 1);
    const unsigned long last = std::stoul(rest, &used);
    if (used != rest.size() || first < 1 || last < first || last > UINT32_MAX) {
      return std::nullopt;
    }
    return LineRange{static_cast<uint32_t>(first), static_cast<uint32_t>(last)};
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

void print_diagnostics(const std::string& name, const std::string& text,
                       const DiagnosticList& diagnostics) {
  const LineIndex lines(text);
  for (const Diagnostic& d : diagnostics.all()) {
    const Position p = lines.position(text, d.range.bytes.begin, Encoding::kUtf8);
    std::cerr << name << ":" << p.line + 1 << ":" << p.column + 1 << ": "
              << severity_name(d.severity) << ": " << d.message << " [" << d.code << "]\n";
  }
}

/// The options for a file in `directory`: defaults, then its configuration file, then the
/// command line.
FormatOptions options_for(const fs::path& directory, const Settings& settings) {
  FormatOptions options;
  if (const auto file = find_config(directory)) {
    const Config config = read_config(*file);
    if (config.indent) options.indent = *config.indent;
    if (config.line_width) options.line_width = *config.line_width;
  }
  if (settings.indent) options.indent = *settings.indent;
  if (settings.line_width) options.line_width = *settings.line_width;
  options.tolerate_errors = settings.tolerate;
  return options;
}

/// Formats one text; returns the new text when it is formatted, nothing after an error.
std::optional<std::string> format_one(const std::string& name, const std::string& text,
                                      const FormatOptions& options, const Settings& settings,
                                      Outcome& outcome) {
  const syntax::SyntaxTree tree = syntax::SyntaxTree::parse(text);
  const FormatResult result = settings.range ? format_range(tree, *settings.range, options)
                                             : format_document(tree, options);
  switch (result.status) {
    case Status::kSyntaxErrors:
      print_diagnostics(name, text, result.diagnostics);
      std::cerr << name << ": not formatted: it has syntax errors (--tolerate-errors formats "
                << "the error-free top-level items)\n";
      outcome.error = true;
      return std::nullopt;
    case Status::kRefused:
      print_diagnostics(name, text, result.diagnostics);
      outcome.error = true;
      return std::nullopt;
    case Status::kFormatted:
      break;
  }
  if (!result.diagnostics.empty()) {
    std::cerr << name << ": " << result.diagnostics.size()
              << " syntax error(s); only the error-free top-level items were formatted\n";
  }
  if (result.changed()) {
    outcome.would_change = true;
    if (settings.diff) {
      std::cout << unified_diff(text, result.text, name, name);
    } else if (settings.check) {
      std::cout << name << "\n";
    }
  }
  return result.text;
}

int run_stdin(const Settings& settings) {
  const std::string text((std::istreambuf_iterator<char>(std::cin)),
                         std::istreambuf_iterator<char>());
  const std::string name = settings.stdin_path.value_or("<stdin>");
  const fs::path directory =
      settings.stdin_path ? fs::path(*settings.stdin_path).parent_path() : fs::current_path();
  Outcome outcome;
  const FormatOptions options =
      options_for(directory.empty() ? fs::current_path() : directory, settings);
  const std::optional<std::string> formatted = format_one(name, text, options, settings, outcome);
  if (!formatted) {
    return kError;
  }
  if (!settings.check && !settings.diff) {
    std::cout << *formatted;
    return kOk;
  }
  return outcome.would_change ? kWouldChange : kOk;
}

int run_files(const std::vector<std::string>& arguments, const Settings& settings) {
  std::vector<fs::path> files;
  try {
    files = collect_files(arguments);
  } catch (const std::exception& error) {
    std::cerr << "yagi-fmt: " << error.what() << "\n";
    return kError;
  }
  if (settings.range && files.size() != 1) {
    std::cerr << "yagi-fmt: --range needs exactly one file\n";
    return kError;
  }
  Outcome total;
  size_t changed = 0;
  for (const fs::path& file : files) {
    const std::string name = file.string();
    try {
      const std::string text = read_file(file);
      const fs::path directory = file.has_parent_path() ? file.parent_path() : fs::path(".");
      const FormatOptions options = options_for(directory, settings);
      Outcome outcome;
      const std::optional<std::string> formatted =
          format_one(name, text, options, settings, outcome);
      total.error = total.error || outcome.error;
      if (formatted && outcome.would_change) {
        ++changed;
        if (!settings.check && !settings.diff) {
          replace_file(file, *formatted);
        }
      }
    } catch (const std::exception& error) {
      std::cerr << "yagi-fmt: " << error.what() << "\n";
      total.error = true;
    }
  }
  if (settings.check || settings.diff) {
    if (changed > 0) {
      std::cerr << "yagi-fmt: " << changed << " of " << files.size()
                << " file(s) would be reformatted\n";
    }
    if (total.error) return kError;
    return changed > 0 ? kWouldChange : kOk;
  }
  return total.error ? kError : kOk;
}

}  // namespace

int main(int argc, char** argv) {
  po::options_description visible("options");
  // clang-format off
  visible.add_options()
    ("check", "do not write; list the files that would change and exit 1 if any")
    ("diff", "do not write; print a unified diff of the changes and exit 1 if any")
    ("stdin-filepath", po::value<std::string>(),
     "the name of standard input in messages, and where to look for .yagi-fmt.toml")
    ("range", po::value<std::string>(),
     "START:END: format only lines START to END (1-based), widened to whole statements")
    ("indent", po::value<uint32_t>(), "spaces per indentation level (default 2)")
    ("line-width", po::value<uint32_t>(), "maximum line width for set literals and domains "
     "(default 100)")
    ("tolerate-errors", "format the error-free top-level items of files with syntax errors")
    ("help,h", "print this help")
    ("version", "print the version");
  // clang-format on
  po::options_description all;
  all.add(visible).add_options()("input", po::value<std::vector<std::string>>(), "");
  po::positional_options_description positional;
  positional.add("input", -1);

  po::variables_map vm;
  try {
    po::store(po::command_line_parser(argc, argv).options(all).positional(positional).run(), vm);
    po::notify(vm);
  } catch (const po::error& error) {
    std::cerr << "yagi-fmt: " << error.what() << "\n" << kUsage;
    return kError;
  }
  if (vm.count("help")) {
    std::cout << kUsage << "\n" << visible;
    return kOk;
  }
  if (vm.count("version")) {
    std::cout << "yagi-fmt 0.1.0\n";
    return kOk;
  }

  Settings settings;
  settings.check = vm.count("check") > 0;
  settings.diff = vm.count("diff") > 0;
  settings.tolerate = vm.count("tolerate-errors") > 0;
  if (vm.count("stdin-filepath")) settings.stdin_path = vm["stdin-filepath"].as<std::string>();
  if (vm.count("range")) {
    settings.range = parse_range(vm["range"].as<std::string>());
    if (!settings.range) {
      std::cerr << "yagi-fmt: --range wants START:END, line numbers with 1 <= START <= END\n";
      return kError;
    }
  }
  if (vm.count("indent")) {
    settings.indent = vm["indent"].as<uint32_t>();
    if (*settings.indent < kMinIndent || *settings.indent > kMaxIndent) {
      std::cerr << "yagi-fmt: --indent must be from " << kMinIndent << " to " << kMaxIndent << "\n";
      return kError;
    }
  }
  if (vm.count("line-width")) {
    settings.line_width = vm["line-width"].as<uint32_t>();
    if (*settings.line_width < kMinLineWidth || *settings.line_width > kMaxLineWidth) {
      std::cerr << "yagi-fmt: --line-width must be from " << kMinLineWidth << " to "
                << kMaxLineWidth << "\n";
      return kError;
    }
  }

  const std::vector<std::string> inputs =
      vm.count("input") ? vm["input"].as<std::vector<std::string>>() : std::vector<std::string>{};
  try {
    if (inputs.empty() || (inputs.size() == 1 && inputs.front() == "-")) {
      return run_stdin(settings);
    }
    for (const std::string& input : inputs) {
      if (input == "-") {
        std::cerr << "yagi-fmt: `-` (standard input) cannot be mixed with files\n";
        return kError;
      }
    }
    return run_files(inputs, settings);
  } catch (const std::exception& error) {
    std::cerr << "yagi-fmt: " << error.what() << "\n";
    return kError;
  }
}
