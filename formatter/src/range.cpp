// Range formatting: format the whole document, then take over only the lines of the
// statements the requested lines touch.
//
// The selection starts as the statements (or top-level items) the range overlaps, in the
// innermost block that holds all of the range. It is then widened until its lines hold
// nothing else, both in the input and in the output: by a neighbouring statement that shares
// a line with it, or else by the statement that contains the block. Those input lines are
// replaced by those output lines, and the result goes through the same safety checks as a
// whole document.

#include <algorithm>

#include "grammar.hpp"
#include "pipeline.hpp"

namespace yagi::format {

namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }
bool is_space(char c) { return is_blank(c) || c == '\n'; }

size_t line_begin(std::string_view text, size_t at) {
  const size_t lf = at == 0 ? std::string_view::npos : text.rfind('\n', at - 1);
  return lf == std::string_view::npos ? 0 : lf + 1;
}

size_t line_end(std::string_view text, size_t at) {
  const size_t lf = text.find('\n', at);
  return lf == std::string_view::npos ? text.size() : lf;
}

bool blank_between(std::string_view text, size_t from, size_t to) {
  return std::all_of(text.begin() + static_cast<std::ptrdiff_t>(from),
                     text.begin() + static_cast<std::ptrdiff_t>(to), is_blank);
}

/// One level of the selection: a container (program or block), its statements, and the
/// selected ones [first, last].
struct Level {
  std::vector<Child> kids;
  size_t first = 0;
  size_t last = 0;
};

class Splicer {
 public:
  Splicer(std::string_view source, const Printed& printed)
      : g_(Grammar::get()), source_(source), out_(printed.text), spans_(printed.spans) {
    by_source_ = spans_;
    std::sort(by_source_.begin(), by_source_.end(),
              [](const Span& a, const Span& b) { return a.src_begin < b.src_begin; });
  }

  /// The input with the lines of the selection for [b0, b1) replaced by their formatting;
  /// nothing if the range holds no statement.
  std::optional<std::string> splice(TSNode root, uint32_t b0, uint32_t b1) {
    uint32_t c0 = b0;
    while (c0 < b1 && is_space(source_[c0])) ++c0;
    uint32_t c1 = b1;
    while (c1 > c0 && is_space(source_[c1 - 1])) --c1;
    if (c0 >= c1 || !select(root, c0, c1)) {
      return std::nullopt;
    }
    while (true) {
      Level& level = path_.back();
      uint32_t s = ts_node_start_byte(level.kids[level.first].node);
      uint32_t e = ts_node_end_byte(level.kids[level.last].node);
      attach_comments(s, e, b0, b1);
      const bool start_ok = start_clean(s, e);
      const bool end_ok = end_clean(s, e);
      if (start_ok && end_ok) {
        const auto [lo, hi] = output_extent(s, e);
        return std::string(source_.substr(0, line_begin(source_, s))) +
               std::string(
                   out_.substr(line_begin(out_, lo), line_end(out_, hi) - line_begin(out_, lo))) +
               std::string(source_.substr(line_end(source_, e)));
      }
      bool widened = false;
      if (!start_ok && level.first > 0) {
        --level.first;
        widened = true;
      }
      if (!end_ok && level.last + 1 < level.kids.size()) {
        ++level.last;
        widened = true;
      }
      if (widened) {
        continue;
      }
      if (path_.size() > 1) {
        path_.pop_back();  // the enclosing statement, selected alone one level up
        continue;
      }
      return std::string(out_);  // the selection grew to the whole file
    }
  }

 private:
  /// The innermost container whose statements overlap [c0, c1), and those statements.
  bool select(TSNode root, uint32_t c0, uint32_t c1) {
    TSNode container = root;
    while (true) {
      Level level;
      for (const Child& kid : children(container)) {
        level.kids.push_back(kid);
      }
      size_t first = level.kids.size();
      size_t last = 0;
      for (size_t i = 0; i < level.kids.size(); ++i) {
        const TSNode n = level.kids[i].node;
        if (ts_node_start_byte(n) < c1 && ts_node_end_byte(n) > c0) {
          first = std::min(first, i);
          last = i;
        }
      }
      if (first == level.kids.size()) {
        return !path_.empty();  // only comments or blank lines: their enclosing statement
      }
      level.first = first;
      level.last = last;
      path_.push_back(level);
      if (first != last) {
        return true;
      }
      const std::optional<TSNode> inner = block_holding(level.kids[first].node, c0, c1);
      if (!inner) {
        return true;
      }
      container = *inner;
    }
  }

  /// The block of statement or declaration `node` that holds all of [c0, c1), if any.
  std::optional<TSNode> block_holding(TSNode node, uint32_t c0, uint32_t c1) const {
    for (const Child& kid : children(node)) {
      TSNode candidate = kid.node;
      if (kid.symbol == g_.effect_section) {
        for (const Child& part : children(kid.node)) {
          if (part.symbol == g_.block) candidate = part.node;
        }
      }
      if (ts_node_symbol(candidate) == g_.block && ts_node_start_byte(candidate) <= c0 &&
          c1 <= ts_node_end_byte(candidate)) {
        return candidate;
      }
    }
    return std::nullopt;
  }

  /// Comments above the selection inside the requested lines, and those after it on its last
  /// line or inside the requested lines, go with it.
  void attach_comments(uint32_t& s, uint32_t& e, uint32_t b0, uint32_t b1) const {
    auto it = lower_bound(s);
    while (it != by_source_.begin()) {
      const Span& prev = *(it - 1);
      if (!prev.comment || prev.src_begin < b0) break;
      s = prev.src_begin;
      --it;
    }
    it = lower_bound(e);
    while (it != by_source_.end() && it->comment &&
           (it->src_end <= b1 || blank_between(source_, e, it->src_begin))) {
      e = it->src_end;
      ++it;
    }
  }

  std::vector<Span>::const_iterator lower_bound(uint32_t offset) const {
    return std::lower_bound(by_source_.begin(), by_source_.end(), offset,
                            [](const Span& span, uint32_t at) { return span.src_begin < at; });
  }

  /// Where the spans of source [s, e) went in the output: [lowest start, highest end).
  std::pair<uint32_t, uint32_t> output_extent(uint32_t s, uint32_t e) const {
    uint32_t lo = UINT32_MAX;
    uint32_t hi = 0;
    for (auto it = lower_bound(s); it != by_source_.end() && it->src_begin < e; ++it) {
      lo = std::min(lo, it->out_begin);
      hi = std::max(hi, it->out_end);
    }
    return {lo, hi};
  }

  /// True if [s, e) maps onto output lines that hold nothing else: no span of the input
  /// crosses its ends, and every span written inside its output extent comes from it.
  bool maps_cleanly(uint32_t s, uint32_t e) const {
    const auto first = lower_bound(s);
    if (first != by_source_.begin() && (first - 1)->src_end > s) return false;
    size_t inside = 0;
    for (auto it = first; it != by_source_.end() && it->src_begin < e; ++it) {
      if (it->src_end > e) return false;
      ++inside;
    }
    if (inside == 0) return false;
    const auto [lo, hi] = output_extent(s, e);
    size_t written = 0;
    for (const Span& span : spans_) {
      written += span.out_begin >= lo && span.out_end <= hi ? 1 : 0;
    }
    return written == inside;
  }

  bool start_clean(uint32_t s, uint32_t e) const {
    if (!blank_between(source_, line_begin(source_, s), s) || !maps_cleanly(s, e)) return false;
    const uint32_t lo = output_extent(s, e).first;
    return blank_between(out_, line_begin(out_, lo), lo);
  }

  bool end_clean(uint32_t s, uint32_t e) const {
    if (!blank_between(source_, e, line_end(source_, e)) || !maps_cleanly(s, e)) return false;
    const uint32_t hi = output_extent(s, e).second;
    return blank_between(out_, hi, line_end(out_, hi));
  }

  const Grammar& g_;
  std::string_view source_;
  std::string_view out_;
  const std::vector<Span>& spans_;  // in output order
  std::vector<Span> by_source_;     // in input order
  std::vector<Level> path_;         // from the program down to the selection
};

}  // namespace

FormatResult format_range(const syntax::SyntaxTree& tree, LineRange lines,
                          const FormatOptions& options) {
  FormatResult result;
  const std::optional<Prepared> input = prepare(tree, options, result);
  if (!input) {
    return result;
  }
  const std::string_view source = tree.text();
  const LineIndex index(source);
  const uint32_t first = std::max<uint32_t>(lines.first, 1);
  const uint32_t last = std::max(lines.last, first);
  if (first > index.line_count()) {
    return result;  // past the end: nothing to format
  }
  const uint32_t b0 = index.line_start(first - 1);
  const uint32_t b1 =
      last < index.line_count() ? index.line_start(last) : static_cast<uint32_t>(source.size());
  std::optional<Printed> printed = print(*input, true, result);
  if (!printed) {
    return result;
  }
  Splicer splicer(source, *printed);
  std::optional<std::string> text = splicer.splice(tree.root(), b0, b1);
  if (text) {
    accept(*input, std::move(*text), result);
  }
  return result;
}

FormatResult format_items(const syntax::SyntaxTree& tree, ByteRange bytes,
                          const FormatOptions& options) {
  std::optional<uint32_t> first;
  uint32_t last = 0;
  for (const Child& item : children(tree.root())) {
    const uint32_t begin = ts_node_start_byte(item.node);
    const uint32_t end = ts_node_end_byte(item.node);
    const bool touched = bytes.begin == bytes.end ? begin <= bytes.begin && bytes.begin <= end
                                                  : begin < bytes.end && bytes.begin < end;
    if (!touched) continue;
    if (!first) first = ts_node_start_point(item.node).row + 1;
    last = ts_node_end_point(item.node).row + 1;
  }
  if (first) return format_range(tree, LineRange{*first, last}, options);
  FormatResult result;  // no item touched: nothing to format, but the same refusals
  prepare(tree, options, result);
  return result;
}

}  // namespace yagi::format
