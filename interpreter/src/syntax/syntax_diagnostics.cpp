#include "yagi/syntax/syntax_diagnostics.hpp"

#include "yagi/syntax/keywords.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "yagi/diagnostics/codes.hpp"

// How the tree turns into diagnostics.
//
// One walk with a TSTreeCursor visits every node once (ts_node_parent, ts_node_prev_sibling
// and ts_node_child(i) are linear in the number of siblings in the 0.20 runtime, so using them
// per error would be quadratic on a big file with many errors). The walk keeps its own
// ancestor stack and the last real token it passed, which is all the context a message needs.
// Every error becomes a Finding with two ranges: `range` is what is reported, `region` is the
// text the finding accounts for. A final pass drops findings that start inside (or directly
// next to) an earlier region on the same line, and findings caused by an unterminated string:
// those are cascades of one mistake, and the user should see the mistake once.

namespace yagi::syntax {

namespace {

constexpr size_t kMaxQuotedChars = 20;
// An ERROR's pattern matching looks only at its first children; the rest are covered by its
// region anyway, and the bound keeps a huge garbage ERROR cheap.
constexpr size_t kMaxExaminedChildren = 64;
// A multi-line error region is reported in full only when it is this short.
constexpr uint32_t kShortRegionBytes = 16;

struct Finding {
  Code code;
  ByteRange range;
  ByteRange region;
  std::string message;
  // E003: the edit that closes the construct (reported as the diagnostic's fix).
  std::optional<Fix> fix = std::nullopt;
};

// ------------------------------------------------------------------ words and text

// Calls `visit` with each keyword.
template <typename Visit>
void for_each_keyword(Visit visit) {
  for (std::string_view keyword : keywords()) visit(keyword);
}

// Each construct closed by `end KEYWORD`, with the node type that represents it.
struct Construct {
  std::string_view type;
  std::string_view opener;
  std::string_view closer;
};

constexpr std::array<Construct, 10> kConstructs = {{
    {"action_declaration", "action", "action"},
    {"procedure_declaration", "proc", "proc"},
    {"exogenous_event_declaration", "exogenous-event", "exogenous-event"},
    {"sense_declaration", "sense", "sense"},
    {"if_statement", "if", "if"},
    {"while_statement", "while", "while"},
    {"foreach_statement", "foreach", "for"},
    {"pick_statement", "pick", "pick"},
    {"choose_statement", "choose", "choose"},
    {"search_statement", "search", "search"},
}};

// Index into kConstructs, or kConstructs.size() when `type` is no closable construct.
size_t construct_of(std::string_view type) {
  for (size_t i = 0; i < kConstructs.size(); ++i) {
    if (kConstructs[i].type == type) return i;
  }
  return kConstructs.size();
}

size_t construct_opened_by(std::string_view opener) {
  for (size_t i = 0; i < kConstructs.size(); ++i) {
    if (kConstructs[i].opener == opener) return i;
  }
  return kConstructs.size();
}

size_t construct_closed_by(std::string_view closer) {
  for (size_t i = 0; i < kConstructs.size(); ++i) {
    if (kConstructs[i].closer == closer) return i;
  }
  return kConstructs.size();
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\f' || c == '\r' || c == '\n'; }

bool is_word_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-';
}

// Skips whitespace and comments from `at`, as the external scanner does.
size_t skip_trivia(std::string_view text, size_t at) {
  while (at < text.size()) {
    if (is_space(text[at])) {
      ++at;
    } else if (text.compare(at, 2, "//") == 0) {
      at = std::min(text.find('\n', at), text.size());
    } else if (text.compare(at, 2, "/*") == 0) {
      const size_t close = text.find("*/", at + 2);
      at = close == std::string_view::npos ? text.size() : close + 2;
    } else {
      break;
    }
  }
  return at;
}

std::string_view word_at(std::string_view text, size_t at) {
  size_t end = at;
  while (end < text.size() && is_word_char(text[end])) ++end;
  return text.substr(std::min(at, text.size()), end - std::min(at, end));
}

// `end` and the word after it (across whitespace and comments), when the text at `at` starts
// with the word `end`; `found` is false otherwise.
struct EndWords {
  bool found = false;
  std::string_view keyword;  // the word after `end`, maybe empty
  size_t end_offset = 0;     // just after the last word read
};

EndWords end_words_at(std::string_view text, size_t at) {
  EndWords result;
  if (word_at(text, at) != "end") return result;
  result.found = true;
  result.end_offset = at + 3;
  const size_t next = skip_trivia(text, at + 3);
  result.keyword = word_at(text, next);
  if (!result.keyword.empty()) result.end_offset = next + result.keyword.size();
  return result;
}

size_t utf8_length(std::string_view text, size_t at) {
  const auto lead = static_cast<unsigned char>(text[at]);
  const size_t length = lead < 0xC0U ? 1 : lead < 0xE0U ? 2 : lead < 0xF0U ? 3 : 4;
  if (lead >= 0x80U && (lead < 0xC2U || lead > 0xF4U)) return 0;
  if (at + length > text.size()) return 0;
  for (size_t i = 1; i < length; ++i) {
    if ((static_cast<unsigned char>(text[at + i]) & 0xC0U) != 0x80U) return 0;
  }
  return length;
}

void append_escaped_byte(std::string& out, unsigned char byte) {
  switch (byte) {
    case '\n':
      out += "\\n";
      return;
    case '\r':
      out += "\\r";
      return;
    case '\t':
      out += "\\t";
      return;
    default:
      break;
  }
  std::array<char, 5> hex{};
  std::snprintf(hex.data(), hex.size(), "\\x%02X", byte);
  out += hex.data();
}

// Source text as it appears inside a message: at most kMaxQuotedChars characters, line breaks
// and control characters escaped, and bytes that are not UTF-8 written as \xNN so the message
// itself is always valid UTF-8 (it goes into JSON for the language server).
std::string quote(std::string_view text) {
  std::string out;
  size_t chars = 0;
  size_t at = 0;
  while (at < text.size() && chars < kMaxQuotedChars) {
    const auto byte = static_cast<unsigned char>(text[at]);
    const size_t length = utf8_length(text, at);
    if (byte < 0x20U || byte == 0x7FU || length == 0) {
      append_escaped_byte(out, byte);
      ++at;
    } else {
      out.append(text.substr(at, length));
      at += length;
    }
    ++chars;
  }
  if (at < text.size()) out += "…";
  return out;
}

// Levenshtein distance, for "did you mean" on misspelt keywords (both words are short).
size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      diagonal = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitution});
    }
  }
  return row[b.size()];
}

// A keyword that `word` is probably a misspelling of, or empty.
std::string_view likely_keyword(std::string_view word) {
  if (word.size() < 3 || word.size() > 20 || is_keyword(word)) return {};
  const size_t allowed = word.size() < 5 ? 1 : 2;
  std::string_view best;
  size_t best_distance = allowed + 1;
  for_each_keyword([&](std::string_view keyword) {
    if (keyword.size() < 3 || keyword == "String") return;
    const size_t distance = edit_distance(word, keyword);
    if (distance < best_distance) {
      best = keyword;
      best_distance = distance;
    }
  });
  return best;
}

// ------------------------------------------------------------------ node classification

std::string_view type_of(TSNode node) { return ts_node_type(node); }

bool is_one_of(std::string_view value, std::initializer_list<std::string_view> options) {
  return std::find(options.begin(), options.end(), value) != options.end();
}

bool is_formula(TSNode node) {
  return ts_node_is_named(node) &&
         is_one_of(type_of(node),
                   {"quantified_formula", "implication", "disjunction", "conjunction", "negation",
                    "parenthesized_formula", "boolean", "membership", "comparison"});
}

bool is_set_expression(TSNode node) {
  return ts_node_is_named(node) &&
         is_one_of(type_of(node), {"relation_reference", "set_literal", "tuple", "set_operation"});
}

bool is_complete(TSNode node) {
  return ts_node_is_named(node) && !is_error(node) && !ts_node_is_missing(node) &&
         !ts_node_has_error(node);
}

bool is_leaf_error(TSNode node) { return is_error(node) && ts_node_child_count(node) == 0; }

// The statement or declaration kind a missing `;` ends, named as in "after the statement".
std::string_view terminated_kind(std::string_view type) {
  if (is_one_of(type, {"call_statement", "fluent_assignment", "variable_assignment", "fluent_query",
                       "test_statement", "block", "program"})) {
    return "statement";
  }
  if (is_one_of(type, {"fluent_declaration", "fact_declaration"})) return "declaration";
  if (type == "precondition_section") return "precondition";
  if (type == "signal_section") return "signal";
  if (type == "include_directive") return "include";
  return {};
}

char matching_opener(std::string_view closer) {
  if (closer == ")") return '(';
  if (closer == "]") return '[';
  if (closer == "}") return '{';
  if (closer == ">") return '<';
  return '\0';
}

// ------------------------------------------------------------------ the walk

class Collector {
 public:
  Collector(const SyntaxTree& tree, const SourceFile& source,
            const SyntaxDiagnosticsCache::Items* previous, SyntaxDiagnosticsCache::Items* next)
      : tree_(tree), source_(source), text_(tree.text()), previous_(previous), next_(next) {}

  std::vector<Finding> run();
  size_t reused() const { return reused_; }

 private:
  struct Frame {
    TSNode node;
    const char* field;  // this node's field in its parent, or nullptr
    bool error;
    bool closer_swallowed = false;  // an ERROR inside holds this construct's `end KEYWORD`
  };

  // What the walk has seen just before the current node.
  struct Token {
    bool valid = false;
    ByteRange range;
    uint32_t end_row = 0;
  };

  void walk(TSNode node, const char* field);
  /// Walks a top-level item, or takes its findings from the previous walk.
  void walk_item(TSNode item, const char* field);
  bool reuse_item(TSNode item);
  void visit(TSNode node, const char* field);
  void push(TSNode node, const char* field);
  void pop();
  void note_leaf(TSNode node);

  void check_string(TSNode node);
  void check_comment(TSNode node);
  void on_unclosed(TSNode node);
  Fix closer_fix(uint32_t keyword, uint32_t at, std::string_view closer,
                 std::optional<ByteRange> misspelt) const;
  void on_missing(TSNode node, const char* field);
  void check_blocks(TSNode node);
  void on_error(TSNode node);

  bool report_stray_keyword();
  std::string describe_missing(TSNode node, const char* field) const;
  std::optional<Finding> match_error_pattern(const std::vector<TSNode>& children,
                                             ByteRange region) const;
  std::optional<Finding> match_construct_header(const std::vector<TSNode>& children, size_t at,
                                                ByteRange region) const;
  bool ends_operand(const Token& token) const;
  std::string_view enclosing_terminated_kind() const;
  std::optional<Finding> match_missing_semicolon(const std::vector<TSNode>& children,
                                                 ByteRange region) const;
  std::optional<Finding> match_missing_comma(const std::vector<TSNode>& children,
                                             ByteRange region) const;
  std::optional<Finding> match_empty_block(const std::vector<TSNode>& children,
                                           ByteRange region) const;
  std::optional<Finding> match_misspelt_keyword(ByteRange region);
  std::optional<Finding> match_stray_end(const std::vector<TSNode>& children, ByteRange region);
  Finding unexpected(TSNode error, const std::vector<TSNode>& children) const;
  bool starts_something(TSNode node) const;
  void account_openers_and_closers(TSNode error);
  void mark_closer_swallowed(size_t kind);
  std::string_view single_word(TSNode node) const;
  bool stray_end_is_cascade(std::string_view closer);

  std::string_view text(ByteRange range) const;
  std::string_view text(TSNode node) const { return text(range_of(node)); }
  static ByteRange range_of(TSNode node) {
    return {ts_node_start_byte(node), ts_node_end_byte(node)};
  }
  std::string at_position(uint32_t offset) const;
  std::string first_token_text(TSNode node) const;
  ByteRange first_line_part(ByteRange range) const;
  std::string_view parent_type() const;
  void add(Code code, ByteRange range, ByteRange region, std::string message);

  const SyntaxTree& tree_;
  const SourceFile& source_;
  std::string_view text_;
  std::vector<Frame> stack_;
  std::array<uint32_t, kConstructs.size()> open_{};  // open constructs per kind, for O(1) checks
  // Openers (`while`, or a misspelt `whille`) that an ERROR swallowed without their `end X`:
  // a later stray `end X` is their consequence, not a mistake of its own.
  std::array<uint32_t, kConstructs.size()> lost_openers_{};
  uint32_t error_depth_ = 0;
  size_t claimed_stray_end_ = SIZE_MAX;  // where the last stray `end X` reported by a closer is
  Token last_token_;
  std::vector<Finding> findings_;
  const SyntaxDiagnosticsCache::Items* previous_;
  SyntaxDiagnosticsCache::Items* next_;
  // Set by the findings that depend on more than the node they are found at (recovery,
  // unclosed constructs): an item with one of them is not cached.
  bool contextual_ = false;
  size_t reused_ = 0;
};

std::vector<Finding> Collector::run() {
  const TSNode root = tree_.root();
  visit(root, nullptr);
  TSTreeCursor cursor = ts_tree_cursor_new(root);
  if (!ts_tree_cursor_goto_first_child(&cursor)) {
    note_leaf(root);
  } else {
    push(root, nullptr);
    do {
      walk_item(ts_tree_cursor_current_node(&cursor), ts_tree_cursor_current_field_name(&cursor));
    } while (ts_tree_cursor_goto_next_sibling(&cursor));
    pop();
  }
  ts_tree_cursor_delete(&cursor);
  return std::move(findings_);
}

void Collector::walk_item(TSNode item, const char* field) {
  const bool cacheable = next_ != nullptr && error_depth_ == 0 && !ts_node_has_error(item);
  if (cacheable && reuse_item(item)) return;
  const size_t first = findings_.size();
  contextual_ = false;
  walk(item, field);
  if (!cacheable || contextual_) return;
  std::vector<SyntaxDiagnosticsCache::LocalFinding>& local = (*next_)[item.id];
  const uint32_t start = ts_node_start_byte(item);
  for (size_t i = first; i < findings_.size(); ++i) {
    const Finding& f = findings_[i];
    local.push_back({f.code,
                     {f.range.begin - start, f.range.end - start},
                     {f.region.begin - start, f.region.end - start},
                     f.message});
  }
}

bool Collector::reuse_item(TSNode item) {
  if (previous_ == nullptr) return false;
  const auto found = previous_->find(item.id);
  if (found == previous_->end()) return false;
  const uint32_t start = ts_node_start_byte(item);
  for (const SyntaxDiagnosticsCache::LocalFinding& f : found->second) {
    add(f.code, {f.range.begin + start, f.range.end + start},
        {f.region.begin + start, f.region.end + start}, f.message);
  }
  (*next_)[item.id] = found->second;
  // The walk would have ended on the item's last token; later findings may point behind it.
  TSNode node = item;
  while (ts_node_child_count(node) > 0) {
    uint32_t i = ts_node_child_count(node);
    TSNode child = ts_node_child(node, --i);
    while (i > 0 &&
           (type_of(child) == "comment" || ts_node_start_byte(child) == ts_node_end_byte(child))) {
      child = ts_node_child(node, --i);
    }
    node = child;
  }
  note_leaf(node);
  ++reused_;
  return true;
}

void Collector::walk(TSNode start, const char* start_field) {
  TSTreeCursor cursor = ts_tree_cursor_new(start);
  for (;;) {
    const TSNode node = ts_tree_cursor_current_node(&cursor);
    const char* field =
        ts_node_eq(node, start) ? start_field : ts_tree_cursor_current_field_name(&cursor);
    visit(node, field);
    if (ts_tree_cursor_goto_first_child(&cursor)) {
      push(node, field);
      continue;
    }
    note_leaf(node);
    bool done = false;
    while (!ts_tree_cursor_goto_next_sibling(&cursor)) {
      if (!ts_tree_cursor_goto_parent(&cursor)) {
        done = true;
        break;
      }
      pop();
    }
    if (done) break;
  }
  ts_tree_cursor_delete(&cursor);
}

void Collector::push(TSNode node, const char* field) {
  const bool error = is_error(node);
  stack_.push_back({node, field, error});
  if (error) ++error_depth_;
  const size_t kind = construct_of(type_of(node));
  if (kind < kConstructs.size()) ++open_[kind];
}

void Collector::pop() {
  const Frame& frame = stack_.back();
  if (frame.error) --error_depth_;
  const size_t kind = construct_of(type_of(frame.node));
  if (kind < kConstructs.size()) --open_[kind];
  stack_.pop_back();
}

void Collector::note_leaf(TSNode node) {
  // Zero-width nodes (MISSING, missing_closer) and comments are not where a user would look
  // for "the end of the previous token".
  const ByteRange range = range_of(node);
  if (range.end > range.begin && type_of(node) != "comment") {
    last_token_ = {true, range, ts_node_end_point(node).row};
  }
}

void Collector::visit(TSNode node, const char* field) {
  if (ts_node_child_count(node) == 0 && !ts_node_is_missing(node)) {
    const std::string_view type = type_of(node);
    if (type == "string") check_string(node);
    if (type == "comment") check_comment(node);
  }
  if (error_depth_ > 0) return;  // inside an ERROR: already reported as one region
  if (is_error(node)) {
    on_error(node);
  } else if (ts_node_is_missing(node)) {
    on_missing(node, field);
  } else if (type_of(node) == "missing_closer") {
    on_unclosed(node);
  } else if (type_of(node) == "missing_operand") {
    on_missing(node, field);  // the scanner's zero-width stand-in for a missing operand
  } else {
    check_blocks(node);
  }
}

// The grammar lets a construct's block be absent, so that recovery can resume at its `end`;
// in a valid program a block is never empty (spec 2).
void Collector::check_blocks(TSNode node) {
  struct Intro {
    std::string_view construct;
    std::array<std::string_view, 2> tokens;  // the tokens a block follows ("" = none)
  };
  static constexpr Intro kIntros[] = {
      {"procedure_declaration", {"parameter_list"}},
      {"exogenous_event_declaration", {"parameter_list"}},
      {"effect_section", {":"}},
      {"if_statement", {"then", "else"}},
      {"while_statement", {"do"}},
      {"foreach_statement", {"do"}},
      {"pick_statement", {"such"}},
      {"choose_statement", {"choose", "or"}},
      {"search_statement", {"search"}},
  };
  const std::string_view type = type_of(node);
  const Intro* intro_of = nullptr;
  for (const Intro& candidate : kIntros) {
    if (candidate.construct == type) intro_of = &candidate;
  }
  if (intro_of == nullptr) return;
  const uint32_t count = ts_node_child_count(node);
  for (uint32_t i = 0; i < count; ++i) {
    const TSNode intro = ts_node_child(node, i);
    const std::string_view intro_type = type_of(intro);
    if (intro_type.empty() ||
        (intro_type != intro_of->tokens[0] && intro_type != intro_of->tokens[1])) {
      continue;
    }
    // Within an effect section the block follows the section; elsewhere the next child.
    uint32_t j = i + 1;  // the next child that is not a comment
    while (j < count && type_of(ts_node_child(node, j)) == "comment") ++j;
    if (j < count) {
      const std::string_view next = type_of(ts_node_child(node, j));
      if (next == "block" || next == "ERROR" || next == "missing_closer") continue;
      if (ts_node_is_missing(ts_node_child(node, j))) continue;
    } else if (type == "effect_section") {
      // `effect:` followed directly by `signal:` or `end action`.
    } else {
      continue;
    }
    const uint32_t at = ts_node_end_byte(intro);
    const std::string_view shown =
        type_of(intro) == "parameter_list"
            ? std::string_view(type == "procedure_declaration" ? "the parameters of `proc`"
                                                               : "the parameters of the event")
            : std::string_view();
    add(Code::kMissingToken, {at, at}, {at, at},
        "expected a statement after " +
            (shown.empty() ? "`" + std::string(intro_type == ":" ? "effect:" : intro_type) + "`"
                           : std::string(shown)) +
            ": a block cannot be empty");
  }
}

void Collector::add(Code code, ByteRange range, ByteRange region, std::string message) {
  findings_.push_back({code, range, region, std::move(message)});
}

std::string_view Collector::text(ByteRange range) const {
  const size_t begin = std::min<size_t>(range.begin, text_.size());
  const size_t end = std::min<size_t>(std::max(range.begin, range.end), text_.size());
  return text_.substr(begin, end - begin);
}

std::string Collector::at_position(uint32_t offset) const {
  const Position p = source_.position(offset, Encoding::kUtf8);
  return std::to_string(p.line + 1) + ":" + std::to_string(p.column + 1);
}

std::string_view Collector::parent_type() const {
  return stack_.empty() ? std::string_view() : type_of(stack_.back().node);
}

// The part of `range` on its first line, unless the whole range is short: an editor should
// not underline half the file for one error.
ByteRange Collector::first_line_part(ByteRange range) const {
  const std::string_view covered = text(range);
  const size_t newline = covered.find('\n');
  if (newline == std::string_view::npos) return range;
  if (covered.size() <= kShortRegionBytes && covered.find('\n', newline + 1) == covered.npos) {
    return range;
  }
  size_t end = newline;
  while (end > 0 && is_space(covered[end - 1])) --end;
  return {range.begin, range.begin + static_cast<uint32_t>(std::max<size_t>(end, 1))};
}

// The text of the first token of `node`. A lexical ERROR leaf can cover several words
// ("this is $$ garbage"); only its first word is quoted.
std::string Collector::first_token_text(TSNode node) const {
  while (ts_node_child_count(node) > 0) node = ts_node_child(node, 0);
  std::string_view token = text(node);
  if (is_error(node)) {
    size_t end = 0;
    while (end < token.size() && !is_space(token[end])) ++end;
    token = token.substr(0, std::max<size_t>(end, 1));
  }
  return quote(token);
}

// ------------------------------------------------------------------ strings and comments

void Collector::check_string(TSNode node) {
  const std::string_view s = text(node);
  if (s.size() >= 2 && s.back() == '"') return;
  const ByteRange range = range_of(node);
  add(Code::kUnterminatedString, range, range, "unterminated string: a closing `\"` is missing");
}

void Collector::check_comment(TSNode node) {
  const std::string_view c = text(node);
  if (c.substr(0, 2) != "/*") return;
  if (c.size() >= 4 && c.substr(c.size() - 2) == "*/") return;
  const ByteRange range = range_of(node);
  add(Code::kUnterminatedComment, range, range, "unterminated comment: `*/` is missing");
}

// ------------------------------------------------------------------ missing `end X`

void Collector::on_unclosed(TSNode node) {
  contextual_ = true;
  if (stack_.empty()) return;
  const Frame& construct = stack_.back();
  const size_t kind = construct_of(type_of(construct.node));
  if (kind >= kConstructs.size()) return;
  // The closer is in an ERROR inside the construct: that ERROR was reported, and it is why
  // the construct looks unclosed.
  if (construct.closer_swallowed) return;
  const uint32_t at = ts_node_start_byte(node);
  ByteRange region{at, at};
  const size_t next_at = skip_trivia(text_, at);
  const EndWords next = end_words_at(text_, next_at);
  const ByteRange keyword_range = range_of(ts_node_child(construct.node, 0));
  const std::string opened =
      "`" + std::string(text(keyword_range)) + "` at " + at_position(keyword_range.begin);
  const std::string expected = "`end " + std::string(kConstructs[kind].closer) + "`";
  if (next.found) {
    const size_t closes = construct_closed_by(next.keyword);
    // `end while` where no `while` is open: the scanner closed this construct only because
    // of it, so that `end while` is the mistake. The innermost construct reports it; the
    // enclosing ones it also closed stay silent, as does the stray itself when an earlier
    // ERROR swallowed its `while`.
    if (closes < kConstructs.size() && open_[closes] == 0) {
      if (next_at == claimed_stray_end_ || lost_openers_[closes] > 0) return;
      claimed_stray_end_ = next_at;
      const ByteRange stray{static_cast<uint32_t>(next_at), static_cast<uint32_t>(next.end_offset)};
      add(Code::kSyntaxError, stray, stray,
          "unexpected `" + quote(text(stray)) + "`: " + opened + " expects " + expected);
      return;
    }
    // `end whil`: a misspelt closer. This finding explains it, so what it breaks is a cascade.
    if (closes >= kConstructs.size()) region.end = static_cast<uint32_t>(next.end_offset);
  }
  add(Code::kUnclosedConstruct, keyword_range, region,
      opened + " is not closed: expected " + expected);
  findings_.back().fix =
      closer_fix(keyword_range.begin, at, kConstructs[kind].closer,
                 next.found && construct_closed_by(next.keyword) >= kConstructs.size()
                     ? std::optional<ByteRange>(ByteRange{static_cast<uint32_t>(next_at),
                                                          static_cast<uint32_t>(next.end_offset)})
                     : std::nullopt);
}

// The edit that closes a construct opened at `keyword` whose closer is missing at `at` (the
// missing_closer): a misspelt closer (`end whil`, `misspelt`) is replaced; otherwise
// `end KEYWORD` goes on its own line behind the construct's last token, indented like the
// line of its keyword (or, when more code follows on that line, in front of that code).
Fix Collector::closer_fix(uint32_t keyword, uint32_t at, std::string_view closer,
                          std::optional<ByteRange> misspelt) const {
  const std::string end_text = "end " + std::string(closer);
  if (misspelt) {
    return Fix{"replace `" + quote(text(*misspelt)) + "` with `" + end_text + "`",
               {{SourceRange{source_.id, *misspelt}, end_text}}};
  }
  size_t line = keyword;
  while (line > 0 && text_[line - 1] != '\n') --line;
  size_t indent_end = line;
  while (indent_end < text_.size() && (text_[indent_end] == ' ' || text_[indent_end] == '\t')) {
    ++indent_end;
  }
  const std::string indent(text_.substr(line, indent_end - line));
  // Behind the last token, its trailing blanks and comments on the same line.
  size_t o = last_token_.valid ? std::min<size_t>(last_token_.range.end, at) : at;
  while (o < text_.size()) {
    if (text_[o] == ' ' || text_[o] == '\t') {
      ++o;
    } else if (text_.compare(o, 2, "//") == 0) {
      o = std::min(text_.find('\n', o), text_.size());
    } else if (text_.compare(o, 2, "/*") == 0) {
      const size_t close = text_.find("*/", o + 2);
      o = close == std::string_view::npos ? text_.size() : close + 2;
    } else {
      break;
    }
  }
  const uint32_t insert_at = static_cast<uint32_t>(o);
  const bool line_ends = o >= text_.size() || text_[o] == '\n' || text_[o] == '\r';
  const size_t lf = text_.find('\n');
  const std::string newline =
      lf != std::string_view::npos && lf > 0 && text_[lf - 1] == '\r' ? "\r\n" : "\n";
  const std::string new_text = line_ends ? newline + indent + end_text : end_text + " ";
  return Fix{"add the missing `" + end_text + "`",
             {{SourceRange{source_.id, ByteRange{insert_at, insert_at}}, new_text}}};
}

// ------------------------------------------------------------------ MISSING tokens

void Collector::on_missing(TSNode node, const char* field) {
  contextual_ = true;
  const std::string_view token = type_of(node);
  const uint32_t at = last_token_.valid ? last_token_.range.end : ts_node_start_byte(node);
  const ByteRange range{at, at};
  const ByteRange region{at, std::max(at, ts_node_end_byte(node))};
  if (token == ";") {
    if (report_stray_keyword()) return;
    const std::string_view kind = terminated_kind(parent_type());
    add(Code::kMissingToken, range, region,
        kind.empty() ? "expected `;`" : "expected `;` after the " + std::string(kind));
    return;
  }
  std::string message = "expected " + describe_missing(node, field);
  const char opener = matching_opener(token);
  const TSNode first = stack_.empty() ? node : ts_node_child(stack_.back().node, 0);
  if (opener != '\0' && text(first) == std::string_view(&opener, 1)) {
    message += " to close the `" + std::string(1, opener) + "` at " +
               at_position(ts_node_start_byte(first));
  } else if (last_token_.valid) {
    message += " after `" + quote(text(last_token_.range)) + "`";
  }
  add(Code::kMissingToken, range, region, std::move(message));
}

// A keyword where a statement should start is lexed as an identifier (the grammar has no
// `word` token) and parses as a fluent query missing its `;`. Say what really happened:
// "unexpected `end while`" rather than "expected `;` after the statement".
bool Collector::report_stray_keyword() {
  if (parent_type() != "fluent_query" || !last_token_.valid) return false;
  const std::string_view word = text(last_token_.range);
  if (!is_keyword(word)) return false;
  ByteRange range = last_token_.range;
  const EndWords closer = end_words_at(text_, range.begin);
  if (closer.found && construct_closed_by(closer.keyword) < kConstructs.size()) {
    range.end = static_cast<uint32_t>(closer.end_offset);
    // Still claim the text, so the ERROR after `end` is not reported either.
    if (stray_end_is_cascade(closer.keyword)) {
      add(Code::kSyntaxError, range, range, "");
      return true;
    }
  }
  add(Code::kSyntaxError, range, range, "unexpected `" + quote(text(range)) + "`");
  return true;
}

// "an identifier", "a value", … for a MISSING named node, from the field it would fill.
std::string Collector::describe_missing(TSNode node, const char* field) const {
  const std::string_view type = type_of(node);
  if (!ts_node_is_named(node)) return "`" + quote(type) + "`";
  std::string_view slot = field == nullptr ? "" : field;
  std::string_view owner = parent_type();
  // A missing name inside a relation reference: what is missing is the whole operand.
  if (owner == "relation_reference" && stack_.size() >= 2) {
    const Frame& reference = stack_.back();
    slot = reference.field == nullptr ? "" : reference.field;
    owner = type_of(stack_[stack_.size() - 2].node);
    if (slot.empty() || slot == "name") return "a relation name";
  }
  if (slot == "left" || slot == "right") {
    if (owner == "comparison") return "an operand";
    if (owner == "set_operation") return "a set";
    if (owner == "concatenation") return "a value";
    return "a formula";
  }
  if (slot == "value") return owner == "fluent_assignment" ? "a set" : "a value";
  if (slot == "condition") return "a condition";
  if (slot == "source") return "a set";
  if (slot == "pattern") return "a tuple";
  if (slot == "argument") return "an argument";
  if (slot == "element") return "an element";
  if (slot == "parameter") return "a variable";
  if (slot == "path") return "a file name (a string)";
  if (slot == "name") return "a name";
  if (type == "identifier") return "an identifier";
  if (type == "variable") return "a variable";
  if (type == "string") return "a string";
  return "`" + quote(type) + "`";
}

// ------------------------------------------------------------------ ERROR nodes

void Collector::on_error(TSNode node) {
  contextual_ = true;
  std::vector<TSNode> children;
  TSTreeCursor cursor = ts_tree_cursor_new(node);
  if (ts_tree_cursor_goto_first_child(&cursor)) {
    do {
      const TSNode child = ts_tree_cursor_current_node(&cursor);
      if (type_of(child) != "comment") children.push_back(child);
    } while (children.size() < kMaxExaminedChildren && ts_tree_cursor_goto_next_sibling(&cursor));
  }
  ts_tree_cursor_delete(&cursor);
  const ByteRange region = range_of(node);
  std::optional<Finding> finding = match_misspelt_keyword(region);
  if (!finding) finding = match_empty_block(children, region);
  if (!finding) finding = match_stray_end(children, region);
  if (!finding) finding = match_error_pattern(children, region);
  if (!finding) finding = unexpected(node, children);
  findings_.push_back(std::move(*finding));
  // Only now: the openers this ERROR swallows explain later stray closers, not one at its own
  // start (`end proc` `proc p() …` would otherwise pass for a consequence of itself and leave
  // the error unreported; found by the `source` fuzz target).
  account_openers_and_closers(node);
}

// Pairs the openers and `end KEYWORD` closers inside an ERROR. A closer with no opener before
// it in the ERROR belongs to the innermost open construct of its kind, which thus lost its
// closer to the ERROR: its missing_closer is a consequence, not a second mistake. An opener
// with no closer in the ERROR is remembered, so that its `end KEYWORD`, found later as a stray,
// is not reported again. Scans every child once (linear over the whole walk, as the ERRORs the
// walk visits are never nested).
void Collector::account_openers_and_closers(TSNode error) {
  std::array<uint32_t, kConstructs.size()> opened{};
  TSTreeCursor cursor = ts_tree_cursor_new(error);
  bool after_end = false;
  if (ts_tree_cursor_goto_first_child(&cursor)) {
    do {
      const TSNode child = ts_tree_cursor_current_node(&cursor);
      if (type_of(child) == "comment") continue;
      const std::string_view word = single_word(child);
      const size_t closed = after_end ? construct_closed_by(word) : kConstructs.size();
      if (closed < kConstructs.size()) {
        if (opened[closed] > 0) {
          --opened[closed];
        } else {
          mark_closer_swallowed(closed);
        }
      } else if (const size_t kind = construct_opened_by(word); kind < kConstructs.size()) {
        ++opened[kind];
      }
      after_end = word == "end";
    } while (ts_tree_cursor_goto_next_sibling(&cursor));
  }
  ts_tree_cursor_delete(&cursor);
  for (size_t kind = 0; kind < kConstructs.size(); ++kind) lost_openers_[kind] += opened[kind];
}

// The text of a node that is one token (`end` may be wrapped as relation_reference(identifier)
// inside an ERROR), or empty.
std::string_view Collector::single_word(TSNode node) const {
  while (ts_node_child_count(node) == 1) node = ts_node_child(node, 0);
  return ts_node_child_count(node) == 0 ? text(node) : std::string_view();
}

void Collector::mark_closer_swallowed(size_t kind) {
  for (size_t i = stack_.size(); i-- > 0;) {
    if (construct_of(type_of(stack_[i].node)) == kind) {
      stack_[i].closer_swallowed = true;
      return;
    }
  }
}

// True (and the lost opener consumed) when a stray `end KEYWORD` closes an opener that an
// earlier ERROR swallowed.
bool Collector::stray_end_is_cascade(std::string_view closer) {
  const size_t kind = construct_closed_by(closer);
  if (kind >= kConstructs.size() || lost_openers_[kind] == 0) return false;
  --lost_openers_[kind];
  return true;
}

// `whille f == {} do`: an identifier that is almost a keyword, followed by an ERROR, is a
// misspelt keyword. Reported at the word; the construct it meant to open counts as lost.
std::optional<Finding> Collector::match_misspelt_keyword(ByteRange region) {
  if (parent_type() != "fluent_query" || !last_token_.valid) return std::nullopt;
  const std::string_view word = text(last_token_.range);
  const std::string_view keyword = likely_keyword(word);
  if (keyword.empty()) return std::nullopt;
  if (const size_t kind = construct_opened_by(keyword); kind < kConstructs.size()) {
    ++lost_openers_[kind];
  }
  return Finding{
      Code::kSyntaxError, last_token_.range, region,
      "`" + quote(word) + "` is not a keyword: did you mean `" + std::string(keyword) + "`?"};
}

// An ERROR starting with `end KEYWORD`: a closer with nothing to close. An empty message marks
// it as a cascade of an earlier error that swallowed its opener.
std::optional<Finding> Collector::match_stray_end(const std::vector<TSNode>& children,
                                                  ByteRange region) {
  if (children.empty() || text(children[0]) != "end") return std::nullopt;
  const uint32_t begin = ts_node_start_byte(children[0]);
  const EndWords closer = end_words_at(text_, begin);
  if (construct_closed_by(closer.keyword) >= kConstructs.size()) return std::nullopt;
  if (stray_end_is_cascade(closer.keyword)) return Finding{Code::kSyntaxError, {}, region, ""};
  const ByteRange range{begin, static_cast<uint32_t>(closer.end_offset)};
  return Finding{Code::kSyntaxError, range, region, "unexpected `" + quote(text(range)) + "`"};
}

std::optional<Finding> Collector::match_error_pattern(const std::vector<TSNode>& children,
                                                      ByteRange region) const {
  if (auto f = match_missing_comma(children, region)) return f;
  if (auto f = match_missing_semicolon(children, region)) return f;
  // A construct header whose next keyword is missing: `if φ f;` lacks `then`. Only before the
  // first token the parser had to skip, because that is where the parse went wrong.
  for (size_t i = 0; i < children.size() && !is_leaf_error(children[i]); ++i) {
    if (auto f = match_construct_header(children, i, region)) return f;
  }
  return std::nullopt;
}

std::optional<Finding> Collector::match_construct_header(const std::vector<TSNode>& children,
                                                         size_t at, ByteRange region) const {
  struct Header {
    std::string_view keyword;
    std::string_view expected;
    std::string_view after;  // what precedes the expected keyword
  };
  static constexpr std::array<Header, 4> kHeaders = {{
      {"if", "then", "the condition"},
      {"while", "do", "the condition"},
      {"foreach", "do", "the set"},
      {"pick", "such", "the set"},
  }};
  if (ts_node_is_named(children[at])) return std::nullopt;
  const std::string_view keyword = text(children[at]);
  for (const Header& header : kHeaders) {
    if (keyword != header.keyword) continue;
    // `if`/`while` take a formula; `foreach`/`pick` a tuple, `in`/`from` and a set.
    const bool loop = header.after == "the set";
    const size_t last = at + (loop ? 3 : 1);
    if (last + 1 >= children.size()) return std::nullopt;
    const bool shape =
        loop ? type_of(children[at + 1]) == "tuple" && is_set_expression(children[at + 3])
             : is_formula(children[at + 1]);
    if (!shape || !is_complete(children[last]) || text(children[last + 1]) == header.expected) {
      return std::nullopt;
    }
    const uint32_t end = ts_node_end_byte(children[last]);
    return Finding{Code::kMissingToken,
                   {end, end},
                   region,
                   "expected `" + std::string(header.expected) + "` after " +
                       std::string(header.after) + " of `" + std::string(header.keyword) + "`"};
  }
  return std::nullopt;
}

// `f += {"a"}` and the next statement on the next line. Either the ERROR starts with a
// complete expression and continues on a later line, or it starts on a later line than the
// complete statement text before it; the `;` at the line's end is what is missing.
std::optional<Finding> Collector::match_missing_semicolon(const std::vector<TSNode>& children,
                                                          ByteRange region) const {
  const std::string_view kind = enclosing_terminated_kind();
  if (kind.empty() || children.empty()) return std::nullopt;
  std::optional<uint32_t> end;
  if (children.size() >= 2 && is_complete(children[0]) &&
      ts_node_start_point(children[1]).row > ts_node_end_point(children[0]).row) {
    end = ts_node_end_byte(children[0]);
  } else if (ends_operand(last_token_) && !is_one_of(parent_type(), {"block", "program"}) &&
             (is_leaf_error(children[0]) || starts_something(children[0])) &&
             ts_node_start_point(children[0]).row > last_token_.end_row) {
    end = last_token_.range.end;
  }
  if (!end) return std::nullopt;
  return Finding{
      Code::kMissingToken, {*end, *end}, region, "expected `;` after the " + std::string(kind)};
}

// What a `;` would end at the current node: the nearest enclosing statement or declaration
// that ends in `;`, through expressions only. Empty inside a construct that does not end in
// `;` (a procedure header, an effect section, a `while`).
std::string_view Collector::enclosing_terminated_kind() const {
  for (size_t i = stack_.size(); i-- > 0;) {
    const std::string_view type = type_of(stack_[i].node);
    const std::string_view kind = terminated_kind(type);
    if (!kind.empty()) return kind;
    if (construct_of(type) < kConstructs.size() || type == "effect_section" ||
        type == "parameter_list") {
      return {};
    }
  }
  return {};
}

// True when the token can end an operand (a name, a string, a closing bracket), so a `;`
// could follow it; false for an operator, which needs more after it.
bool Collector::ends_operand(const Token& token) const {
  if (!token.valid) return false;
  const char last = text(token.range).back();
  return std::string_view(")]}>\"").find(last) != std::string_view::npos ||
         (is_word_char(last) && last != '-');
}

// `x("a" "b")`: a single complete element in a list, next to another element.
std::optional<Finding> Collector::match_missing_comma(const std::vector<TSNode>& children,
                                                      ByteRange region) const {
  if (children.size() != 1 || !is_complete(children[0])) return std::nullopt;
  if (!is_one_of(parent_type(),
                 {"argument_list", "set_literal", "tuple", "finite_domain", "parameter_list"})) {
    return std::nullopt;
  }
  const std::string_view before = last_token_.valid ? text(last_token_.range) : "";
  if (!before.empty() && !is_one_of(before, {",", "(", "{", "<", "["})) {
    return Finding{Code::kMissingToken,
                   {region.begin, region.begin},
                   region,
                   "expected `,` before `" + quote(text(children[0])) + "`"};
  }
  const size_t next = skip_trivia(text_, region.end);
  if (next >= text_.size() || std::string_view(",)]}>;").find(text_[next]) != std::string::npos) {
    return std::nullopt;
  }
  const uint32_t end = ts_node_end_byte(children[0]);
  return Finding{Code::kMissingToken,
                 {end, end},
                 region,
                 "expected `,` after `" + quote(text(children[0])) + "`"};
}

// `then end if`, `do end while`: a block is never empty.
std::optional<Finding> Collector::match_empty_block(const std::vector<TSNode>& children,
                                                    ByteRange region) const {
  static constexpr std::array<std::string_view, 6> kOpeners = {"then", "do",     "else",
                                                               "such", "choose", "search"};
  auto opens_block = [](std::string_view word) {
    return std::find(kOpeners.begin(), kOpeners.end(), word) != kOpeners.end();
  };
  auto is_end = [this](TSNode node) { return text(node) == "end"; };
  // The opener may be the token just before the ERROR (`then` ERROR(end if …)).
  if (!children.empty() && is_end(children[0]) && last_token_.valid &&
      opens_block(text(last_token_.range))) {
    const ByteRange opener = last_token_.range;
    return Finding{
        Code::kMissingToken, opener, region,
        "expected a statement after `" + std::string(text(opener)) + "`: a block cannot be empty"};
  }
  for (size_t i = 0; i + 1 < children.size() && !is_leaf_error(children[i]); ++i) {
    if (!ts_node_is_named(children[i]) && opens_block(text(children[i])) &&
        is_end(children[i + 1])) {
      const ByteRange opener = range_of(children[i]);
      return Finding{Code::kMissingToken, opener, region,
                     "expected a statement after `" + std::string(text(opener)) +
                         "`: a block cannot be empty"};
    }
  }
  return std::nullopt;
}

// The generic message: the first token that cannot be where it is. That is the first child
// when it cannot start anything (`)`, `end`, an operator), else the first token the parser
// skipped (a lexical ERROR leaf), else the first child. When nothing was skipped and the
// ERROR runs to the end of the file, what is wrong is that the file ends there.
Finding Collector::unexpected(TSNode error, const std::vector<TSNode>& children) const {
  const ByteRange region = range_of(error);
  TSNode culprit = children.empty() ? error : children[0];
  if (starts_something(culprit)) {
    const auto skipped = std::find_if(children.begin(), children.end(), is_leaf_error);
    if (skipped != children.end()) {
      culprit = *skipped;
    } else if (skip_trivia(text_, region.end) >= text_.size()) {
      const ByteRange first = range_of(culprit);
      return Finding{Code::kSyntaxError, first_line_part(first), region,
                     "unexpected end of file: `" + first_token_text(culprit) + "` at " +
                         at_position(first.begin) + " is incomplete"};
    }
  }
  const ByteRange range = first_line_part({ts_node_start_byte(culprit), region.end});
  std::string token = first_token_text(culprit);
  if (token.empty()) token = quote(text(range));
  return Finding{Code::kSyntaxError, range, region, "unexpected `" + token + "`"};
}

// A complete construct or a token that can begin one: not itself the unexpected part.
bool Collector::starts_something(TSNode node) const {
  if (is_error(node)) return false;
  return ts_node_is_named(node) ||
         is_one_of(text(node),
                   {"(",      "{",      "<",    "[",        "proc",  "action",  "exogenous-event",
                    "sense",  "fluent", "fact", "if",       "while", "foreach", "pick",
                    "choose", "search", "test", "@include", "not",   "exists",  "all"});
}

// ------------------------------------------------------------------ cascades

bool is_consequence_code(Code code) {
  return code == Code::kSyntaxError || code == Code::kMissingToken;
}

// Drops E001/E002 findings that start on the line of an unterminated string and touch it
// (the string swallowed the rest of its line, so they are its consequence). An ERROR that
// merely contains such a string further down keeps its own diagnostic.
std::vector<Finding> drop_string_fallout(std::vector<Finding> findings, const SourceFile& source) {
  std::vector<ByteRange> strings;
  for (const Finding& f : findings) {
    if (f.code == Code::kUnterminatedString) strings.push_back(f.region);
  }
  if (strings.empty()) return findings;
  std::sort(strings.begin(), strings.end(),
            [](const ByteRange& a, const ByteRange& b) { return a.end < b.end; });
  auto line_of = [&source](uint32_t offset) {
    return source.position(offset, Encoding::kUtf8).line;
  };
  std::vector<Finding> kept;
  for (Finding& f : findings) {
    const auto s = std::lower_bound(
        strings.begin(), strings.end(), f.region.begin,
        [](const ByteRange& range, uint32_t offset) { return range.end < offset; });
    const bool fallout = is_consequence_code(f.code) && s != strings.end() &&
                         s->begin <= f.region.end && line_of(f.region.begin) == line_of(s->begin);
    if (!fallout) kept.push_back(std::move(f));
  }
  return kept;
}

// Only spaces and tabs between `from` and `to`: the two findings touch on one line.
bool same_line_gap(std::string_view text, uint32_t from, uint32_t to) {
  for (size_t i = from; i < to && i < text.size(); ++i) {
    if (text[i] != ' ' && text[i] != '\t') return false;
  }
  return true;
}

std::vector<Finding> drop_cascades(std::vector<Finding> findings, std::string_view text) {
  std::stable_sort(findings.begin(), findings.end(), [](const Finding& a, const Finding& b) {
    return a.region.begin < b.region.begin;
  });
  std::vector<Finding> kept;
  bool covering = false;
  uint32_t covered_end = 0;
  for (Finding& f : findings) {
    const bool lexical =
        f.code == Code::kUnterminatedString || f.code == Code::kUnterminatedComment;
    // Several constructs can be unclosed at one point (`end if` and `end proc` both
    // forgotten): a zero-width E003 neither hides nor is hidden by a neighbour.
    const bool point = f.code == Code::kUnclosedConstruct && f.region.begin == f.region.end;
    const bool inside = f.region.begin < covered_end;
    const bool touching = !point && same_line_gap(text, covered_end, f.region.begin);
    if (covering && !lexical && (inside || touching)) continue;
    if (!lexical && !point) {
      covering = true;
      covered_end = std::max(covered_end, f.region.end);
    }
    kept.push_back(std::move(f));
  }
  return kept;
}

}  // namespace

SyntaxDiagnosticsCache::~SyntaxDiagnosticsCache() {
  if (tree_ != nullptr) ts_tree_delete(tree_);
}

void SyntaxDiagnosticsCache::replace(Items items, const TSTree* tree) {
  TSTree* copy = ts_tree_copy(tree);  // before the old copy goes: it may hold the same subtrees
  if (tree_ != nullptr) ts_tree_delete(tree_);
  tree_ = copy;
  items_ = std::move(items);
}

void syntax_diagnostics(const SyntaxTree& tree, const SourceFile& source, DiagnosticList& out,
                        SyntaxDiagnosticsCache* cache) {
  SyntaxDiagnosticsCache::Items next;
  Collector collector(tree, source, cache != nullptr ? &cache->items() : nullptr,
                      cache != nullptr ? &next : nullptr);
  std::vector<Finding> findings = collector.run();
  if (cache != nullptr) {
    cache->replace(std::move(next), tree.raw());
    cache->reused = collector.reused();
  }
  findings = drop_cascades(drop_string_fallout(std::move(findings), source), tree.text());
  std::stable_sort(findings.begin(), findings.end(), [](const Finding& a, const Finding& b) {
    return a.range.begin < b.range.begin;
  });
  for (Finding& f : findings) {
    if (f.message.empty()) continue;  // only claimed its region as a cascade
    Diagnostic& d = report(out, f.code, SourceRange{source.id, f.range}, std::move(f.message));
    d.fix = std::move(f.fix);
  }
}

}  // namespace yagi::syntax
