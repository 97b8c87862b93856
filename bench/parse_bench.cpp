// bench_parse: how fast the YAGI tree-sitter parser is on one file.
//
//   (a) full parse: SyntaxTree::parse on the whole text, R times; throughput in MB/s
//       (1 MB = 10^6 bytes).
//   (b) incremental reparse: K one-character insertions at seeded random positions, each
//       chosen so the program stays valid; times ts_tree_edit + reparse with the old tree,
//       which is what an editor or the language server does on every keystroke.
//
// The input must parse without errors: timings of error recovery say nothing about the
// parser a user normally sees, so the benchmark refuses such input.
//
// Usage: bench_parse [--runs R] [--edits K] [--verify N] [--seed S] [--json] FILE

#include <tree_sitter/api.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <limits>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "yagi/syntax/syntax_tree.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using yagi::syntax::sexp;
using yagi::syntax::SyntaxTree;

constexpr int kOk = 0;
constexpr int kUsage = 1;
constexpr int kSyntaxErrors = 2;
constexpr int kMismatch = 3;

struct Options {
  std::string path;
  int runs = 20;
  int edits = 200;
  int verify = 5;  // edits whose incremental tree is compared with a full parse
  std::uint64_t seed = 1;
  bool json = false;
};

void usage(std::ostream& out) {
  out << "usage: bench_parse [--runs R] [--edits K] [--verify N] [--seed S] [--json] FILE\n"
         "  --runs R    full parses to time (default 20)\n"
         "  --edits K   one-character edits to time (default 200)\n"
         "  --verify N  edits whose incremental tree is checked against a full parse"
         " (default 5)\n"
         "  --seed S    seed for the edit positions (default 1)\n"
         "  --json      print the results as one JSON object\n";
}

std::optional<long long> parse_number(const char* text, long long min) {
  char* end = nullptr;
  errno = 0;
  const long long value = std::strtoll(text, &end, 10);
  if (errno != 0 || end == text || *end != '\0' || value < min ||
      value > std::numeric_limits<int>::max()) {
    return std::nullopt;
  }
  return value;
}

std::optional<Options> parse_options(int argc, char** argv) {
  Options options;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    const bool has_value = i + 1 < argc;
    std::optional<long long> number;
    if (arg == "--json") {
      options.json = true;
    } else if ((arg == "--runs" || arg == "--edits" || arg == "--verify" || arg == "--seed") &&
               has_value && (number = parse_number(argv[i + 1], arg == "--runs" ? 1 : 0))) {
      ++i;
      if (arg == "--runs") {
        options.runs = static_cast<int>(*number);
      } else if (arg == "--edits") {
        options.edits = static_cast<int>(*number);
      } else if (arg == "--verify") {
        options.verify = static_cast<int>(*number);
      } else {
        options.seed = static_cast<std::uint64_t>(*number);
      }
    } else if (arg == "-h" || arg == "--help") {
      usage(std::cout);
      std::exit(kOk);
    } else if (!arg.starts_with("-") && options.path.empty()) {
      options.path = arg;
    } else {
      return std::nullopt;
    }
  }
  if (options.path.empty()) {
    return std::nullopt;
  }
  return options;
}

bool read_file(const std::string& path, std::string& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return false;
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  out = buffer.str();
  return !in.bad();
}

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// Order statistics of a sample. p90 is the nearest-rank 90th percentile.
struct Summary {
  double min = 0;
  double median = 0;
  double p90 = 0;
  double max = 0;
};

Summary summarize(std::vector<double> values) {
  Summary s;
  if (values.empty()) {
    return s;
  }
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  s.min = values.front();
  s.max = values.back();
  s.median = n % 2 == 1 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2;
  const auto rank = static_cast<std::size_t>(std::ceil(0.9 * static_cast<double>(n)));
  s.p90 = values[std::max<std::size_t>(rank, 1) - 1];
  return s;
}

struct SyntaxError {
  TSPoint at;
  std::string what;
};

/// Every syntax error of a tree: ERROR and MISSING nodes, and the zero-width `missing_closer`
/// nodes the grammar's external scanner inserts where a construct is never closed (a
/// forgotten `end while`). The latter are not errors to tree-sitter (ts_node_has_error does
/// not see them), so they need a walk over the whole tree.
std::vector<SyntaxError> syntax_errors(TSNode root) {
  const std::vector<TSNode> nodes = yagi::syntax::error_nodes(root);
  std::vector<SyntaxError> errors;
  for (const TSNode node : nodes) {
    const char* what = yagi::syntax::is_error(node) ? "unexpected " : "missing ";
    errors.push_back({ts_node_start_point(node), what + std::string(ts_node_type(node))});
  }
  // The cursor walk keeps its own ancestor stack: the 0.20 runtime's ts_node_parent can
  // return the wrong node for a zero-width node at the end of its parent.
  std::vector<TSNode> ancestors;
  TSTreeCursor cursor = ts_tree_cursor_new(root);
  for (bool more = true; more;) {
    const TSNode node = ts_tree_cursor_current_node(&cursor);
    const bool listed =
        std::any_of(nodes.begin(), nodes.end(), [&](TSNode n) { return ts_node_eq(n, node); });
    if (std::strcmp(ts_node_type(node), "missing_closer") == 0 && !listed) {
      const std::string construct = ancestors.empty() ? "?" : ts_node_type(ancestors.back());
      errors.push_back({ts_node_start_point(node), construct + " is never closed"});
    }
    if (ts_tree_cursor_goto_first_child(&cursor)) {
      ancestors.push_back(node);
      continue;
    }
    while (!ts_tree_cursor_goto_next_sibling(&cursor)) {
      if (!ts_tree_cursor_goto_parent(&cursor)) {
        more = false;
        break;
      }
      ancestors.pop_back();
    }
  }
  ts_tree_cursor_delete(&cursor);
  return errors;
}

/// Prints the first few syntax errors; true if there were any.
bool report_syntax_errors(const std::string& path, TSNode root) {
  const std::vector<SyntaxError> errors = syntax_errors(root);
  constexpr std::size_t kShown = 5;
  for (std::size_t i = 0; i < errors.size() && i < kShown; ++i) {
    std::cerr << path << ":" << errors[i].at.row + 1 << ":" << errors[i].at.column + 1
              << ": syntax error (" << errors[i].what << ")\n";
  }
  if (errors.size() > kShown) {
    std::cerr << path << ": " << errors.size() - kShown << " more syntax errors\n";
  }
  return !errors.empty();
}

// ------------------------------------------------------------------ full parse

std::vector<double> time_full_parses(const std::string& text, int runs) {
  // One untimed parse first, so the first sample does not pay for cold caches and page faults.
  (void)SyntaxTree::parse(text);
  std::vector<double> seconds;
  for (int i = 0; i < runs; ++i) {
    std::string copy = text;  // parse() takes ownership; copying is not part of parsing
    const Clock::time_point start = Clock::now();
    const SyntaxTree tree = SyntaxTree::parse(std::move(copy));
    seconds.push_back(seconds_since(start));
  }
  return seconds;
}

// ------------------------------------------------------------------ incremental reparse

/// One inserted character, and where it went (reported, so a reader can judge the mix).
enum class Where { kName, kText, kBetweenTokens };

struct Insertion {
  std::uint32_t at = 0;
  char ch = ' ';
  Where where = Where::kBetweenTokens;
};

/// Byte offset -> (row, byte column), as tree-sitter counts them.
class LineIndex {
 public:
  explicit LineIndex(const std::string& text) {
    starts_.push_back(0);
    for (std::size_t i = 0; i < text.size(); ++i) {
      if (text[i] == '\n') {
        starts_.push_back(static_cast<std::uint32_t>(i + 1));
      }
    }
  }

  TSPoint point(std::uint32_t byte) const {
    const auto after = std::upper_bound(starts_.begin(), starts_.end(), byte);
    const auto row = static_cast<std::uint32_t>(after - starts_.begin() - 1);
    return TSPoint{row, byte - starts_[row]};
  }

  std::size_t lines() const { return starts_.size(); }

 private:
  std::vector<std::uint32_t> starts_;
};

/// Turns a random byte offset into an insertion that keeps the program valid.
///
/// Inside an identifier or variable (after its first letter) we insert a letter: `x` becomes
/// `xq`. The letters used occur in no keyword, so the result can never turn into one. Inside a
/// string or a comment (between its delimiters) a letter is just more text. Anywhere else, i.e.
/// between tokens, a space is inserted; an offset inside any other token (`+=`, `...`,
/// keywords, `exogenous-event`) moves to that token's end first, since splitting it would be
/// a syntax error.
Insertion plan_insertion(TSNode root, const std::string& text, std::uint32_t offset,
                         std::mt19937_64& rng) {
  static constexpr std::string_view kLetters = "jqyz";
  const char letter = kLetters[rng() % kLetters.size()];
  const TSNode leaf = ts_node_descendant_for_byte_range(root, offset, offset);
  if (ts_node_child_count(leaf) != 0) {
    return {offset, ' ', Where::kBetweenTokens};  // whitespace or a token boundary
  }
  const std::uint32_t start = ts_node_start_byte(leaf);
  const std::uint32_t end = ts_node_end_byte(leaf);
  const std::string_view type = ts_node_type(leaf);
  // [lo, hi]: where a letter may go.
  std::uint32_t lo = 1;
  std::uint32_t hi = 0;
  if (type == "identifier") {
    lo = start + 1;
    hi = end;
  } else if (type == "variable") {
    lo = start + 2;  // after `$` and the first letter
    hi = end;
  } else if (type == "string") {
    lo = start + 1;
    hi = end - 1;  // before the closing quote
  } else if (type == "comment") {
    const bool block = text.compare(start, 2, "/*") == 0;
    lo = start + 2;
    hi = block ? end - 2 : end;
  }
  if (lo <= offset && offset <= hi) {
    const bool name = type == "identifier" || type == "variable";
    return {offset, letter, name ? Where::kName : Where::kText};
  }
  if (offset == start || offset == end) {
    return {offset, ' ', Where::kBetweenTokens};
  }
  return {end, ' ', Where::kBetweenTokens};
}

/// K distinct insertion points, from a seeded generator so that runs are comparable.
std::vector<Insertion> plan_insertions(TSNode root, const std::string& text, int count,
                                       std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::uint32_t> position(0, static_cast<std::uint32_t>(text.size()));
  std::vector<Insertion> out;
  std::set<std::uint32_t> used;
  // A small file may have fewer distinct insertion points than requested; give up eventually.
  for (long long attempt = 0; static_cast<int>(out.size()) < count && attempt < 100LL * count;
       ++attempt) {
    const Insertion insertion = plan_insertion(root, text, position(rng), rng);
    if (used.insert(insertion.at).second) {
      out.push_back(insertion);
    }
  }
  return out;
}

TSInputEdit edit_for(const Insertion& insertion, const LineIndex& lines) {
  const TSPoint at = lines.point(insertion.at);
  TSInputEdit edit;
  edit.start_byte = insertion.at;
  edit.old_end_byte = insertion.at;
  edit.new_end_byte = insertion.at + 1;
  edit.start_point = at;
  edit.old_end_point = at;
  edit.new_end_point = TSPoint{at.row, at.column + 1};  // the character is never a newline
  return edit;
}

struct IncrementalResult {
  std::vector<double> seconds;
  int verified = 0;
  bool ok = true;
};

IncrementalResult time_reparses(const SyntaxTree& base, const std::vector<Insertion>& insertions,
                                int verify) {
  IncrementalResult result;
  const std::string& text = base.text();
  const LineIndex lines(text);
  // One parser for all edits, as an editor keeps one per document.
  const yagi::syntax::ParserPtr parser = yagi::syntax::make_parser();
  // Spread the verified edits over the whole run rather than taking the first few.
  const std::size_t stride =
      verify > 0 ? std::max<std::size_t>(1, insertions.size() / static_cast<std::size_t>(verify))
                 : 0;
  for (std::size_t i = 0; i < insertions.size(); ++i) {
    const Insertion& insertion = insertions[i];
    std::string new_text = text;
    new_text.insert(new_text.begin() + insertion.at, insertion.ch);
    const TSInputEdit edit = edit_for(insertion, lines);
    // Each edit starts from the unedited tree; the copy is O(1) (reference counted).
    TSTree* old_tree = ts_tree_copy(base.raw());

    const Clock::time_point start = Clock::now();
    ts_tree_edit(old_tree, &edit);
    TSTree* new_tree = ts_parser_parse_string(parser.get(), old_tree, new_text.data(),
                                              static_cast<std::uint32_t>(new_text.size()));
    result.seconds.push_back(seconds_since(start));

    const yagi::syntax::TreePtr owned_old(old_tree);
    const yagi::syntax::TreePtr owned_new(new_tree);
    const TSPoint at = edit.start_point;
    if (new_tree == nullptr || !syntax_errors(ts_tree_root_node(new_tree)).empty()) {
      std::cerr << "bench_parse: inserting '" << insertion.ch << "' at " << at.row + 1 << ":"
                << at.column + 1 << " made the program invalid (edit planner bug)\n";
      result.ok = false;
      return result;
    }
    const bool check = stride != 0 && i % stride == 0 && result.verified < verify;
    if (check) {
      // The incremental tree must be exactly the tree a full parse builds, both through the
      // raw runtime (above) and through the library's own reparse entry point.
      const std::string expected = sexp(SyntaxTree::parse(new_text).root());
      SyntaxTree edited = SyntaxTree::parse(text);
      ts_tree_edit(edited.raw(), &edit);
      const std::string via_library = sexp(SyntaxTree::reparse(edited, new_text).root());
      if (sexp(ts_tree_root_node(new_tree)) != expected || via_library != expected) {
        std::cerr << "bench_parse: incremental tree differs from a full parse after inserting '"
                  << insertion.ch << "' at " << at.row + 1 << ":" << at.column + 1 << "\n";
        result.ok = false;
        return result;
      }
      ++result.verified;
    }
  }
  return result;
}

// ------------------------------------------------------------------ output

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

std::string fixed(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  return buffer;
}

}  // namespace

int main(int argc, char** argv) {
  const std::optional<Options> parsed = parse_options(argc, argv);
  if (!parsed) {
    usage(std::cerr);
    return kUsage;
  }
  const Options& options = *parsed;
  std::string text;
  if (!read_file(options.path, text)) {
    std::cerr << options.path << ": cannot read file\n";
    return kUsage;
  }
  if (text.empty() || text.size() >= std::numeric_limits<std::uint32_t>::max()) {
    std::cerr << options.path << ": need a non-empty file smaller than 4 GiB\n";
    return kUsage;
  }

  const SyntaxTree base = SyntaxTree::parse(text);
  if (report_syntax_errors(options.path, base.root())) {
    std::cerr << "bench_parse: refusing to benchmark a file with syntax errors\n";
    return kSyntaxErrors;
  }
  const auto bytes = static_cast<double>(text.size());
  const std::size_t lines = LineIndex(text).lines() - (text.back() == '\n' ? 1 : 0);

  std::vector<double> mb_per_s;
  std::vector<double> parse_ms;
  for (const double s : time_full_parses(text, options.runs)) {
    mb_per_s.push_back(bytes / 1e6 / s);
    parse_ms.push_back(s * 1e3);
  }
  const Summary full = summarize(mb_per_s);
  const Summary full_ms = summarize(parse_ms);

  const std::vector<Insertion> insertions =
      plan_insertions(base.root(), text, options.edits, options.seed);
  const IncrementalResult incremental = time_reparses(base, insertions, options.verify);
  if (!incremental.ok) {
    return kMismatch;
  }
  std::vector<double> micros;
  for (const double s : incremental.seconds) {
    micros.push_back(s * 1e6);
  }
  const Summary edit = summarize(micros);
  const auto count_where = [&](Where where) {
    return std::count_if(insertions.begin(), insertions.end(),
                         [&](const Insertion& i) { return i.where == where; });
  };
  const auto in_names = count_where(Where::kName);
  const auto in_text = count_where(Where::kText);
  const auto between = count_where(Where::kBetweenTokens);

  if (options.json) {
    std::cout << "{\"file\": " << json_string(options.path) << ", \"bytes\": " << text.size()
              << ", \"lines\": " << lines << ",\n \"full_parse\": {\"runs\": " << options.runs
              << ", \"mb_per_s\": {\"median\": " << fixed(full.median, 3)
              << ", \"min\": " << fixed(full.min, 3) << ", \"max\": " << fixed(full.max, 3)
              << "}, \"ms\": {\"median\": " << fixed(full_ms.median, 3)
              << ", \"min\": " << fixed(full_ms.min, 3) << ", \"max\": " << fixed(full_ms.max, 3)
              << "}},\n \"incremental\": {\"edits\": " << micros.size()
              << ", \"seed\": " << options.seed
              << ", \"us\": {\"median\": " << fixed(edit.median, 1)
              << ", \"p90\": " << fixed(edit.p90, 1) << ", \"min\": " << fixed(edit.min, 1)
              << ", \"max\": " << fixed(edit.max, 1) << "}, \"letter_in_name\": " << in_names
              << ", \"letter_in_string_or_comment\": " << in_text
              << ", \"space_between_tokens\": " << between
              << ", \"verified\": " << incremental.verified << "}}\n";
    return kOk;
  }
  std::cout << "input: " << options.path << " (" << lines << " lines, " << text.size()
            << " bytes)\n"
            << "full parse, " << options.runs << " runs: median " << fixed(full.median, 2)
            << " MB/s (" << fixed(full_ms.median, 2) << " ms), min " << fixed(full.min, 2)
            << " MB/s, max " << fixed(full.max, 2) << " MB/s\n"
            << "incremental reparse after a 1-character insertion, " << micros.size()
            << " edits (seed " << options.seed << "): median " << fixed(edit.median, 1)
            << " us, p90 " << fixed(edit.p90, 1) << " us, max " << fixed(edit.max, 1) << " us\n"
            << "  edits: " << in_names << " letters in identifiers/variables, " << in_text
            << " letters in strings/comments, " << between << " spaces between tokens\n"
            << "verified: " << incremental.verified
            << " incremental trees equal a full parse of the same text\n";
  return kOk;
}
