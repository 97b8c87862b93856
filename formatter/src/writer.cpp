#include "writer.hpp"

#include <algorithm>

namespace yagi::format {

namespace {

bool opens(char c) { return c == '(' || c == '[' || c == '{' || c == '<'; }
bool closes(char c) {
  return c == ')' || c == ']' || c == '}' || c == '>' || c == ',' || c == ';' || c == ':';
}
/// A byte that starts a character: columns count characters, not UTF-8 bytes.
bool starts_character(char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }

}  // namespace

Writer::Writer(std::string_view source, const CommentTable& comments, std::string newline,
               bool record_spans)
    : source_(source),
      comments_(comments),
      newline_(std::move(newline)),
      record_spans_(record_spans) {
  out_.reserve(source.size() + source.size() / 8);
}

// ------------------------------------------------------------------ tokens

void Writer::token(TSNode node, Sep sep, uint32_t block_indent) {
  const uint32_t begin = ts_node_start_byte(node);
  const uint32_t end = ts_node_end_byte(node);
  if (begin < s_.verbatim_end) {
    return;  // inside a `yagi-fmt: off` region, already copied
  }
  gap(begin, sep, block_indent, begin < source_.size() ? source_[begin] : '\0');
  if (begin < s_.verbatim_end) {
    return;  // the gap held a `yagi-fmt: off` whose region covers this token
  }
  record(begin, end, write(source_.substr(begin, end - begin), true), false);
  s_.last_end = end;
  s_.after_line_comment = false;
}

void Writer::pair(TSNode first, Sep sep, TSNode second, bool space, uint32_t block_indent) {
  const uint32_t second_begin = ts_node_start_byte(second);
  if (ts_node_start_byte(first) < s_.verbatim_end) {
    token(first, sep, block_indent);  // skipped; `second` may lie after the region's end
    token(second, space ? Sep::kSpace : Sep::kNone);
    return;
  }
  token(first, sep, block_indent);
  if (second_begin < s_.verbatim_end) {
    return;
  }
  // The comments between the two move behind the second: `end /* c */ if` -> `end if /* c */`.
  const size_t from = s_.next_comment;
  size_t to = from;
  while (to < comments_.size() && comments_[to].begin < second_begin) {
    ++to;
  }
  s_.pending_space = space;
  const uint32_t second_end = ts_node_end_byte(second);
  record(second_begin, second_end,
         write(source_.substr(second_begin, second_end - second_begin), true), false);
  s_.after_line_comment = false;
  for (size_t i = from; i < to; ++i) {
    const Comment& c = comments_[i];
    if (s_.after_line_comment) {
      newline(false, s_.indent);  // nothing may follow a `//` comment on its line
    } else {
      s_.pending_space = true;
    }
    record(c.begin, c.end, write(printed_comment(source_, c), false), true);
    s_.after_line_comment = c.line;
  }
  s_.next_comment = to;
  s_.last_end = second_end;
}

void Writer::verbatim(uint32_t begin, uint32_t end, Sep sep) {
  if (begin >= s_.verbatim_end) {
    gap(begin, sep, kNoBlock, begin < source_.size() ? source_[begin] : '\0');
  }
  uint32_t from = std::max(begin, s_.verbatim_end);
  if (from >= end) {
    return;
  }
  // Untouched means its first line's indentation too, when nothing else stands before it.
  uint32_t line_start = from;
  while (line_start > 0 && (source_[line_start - 1] == ' ' || source_[line_start - 1] == '\t')) {
    --line_start;
  }
  if (s_.at_line_start && (line_start == 0 || source_[line_start - 1] == '\n')) {
    s_.pending_indent = 0;
    from = line_start;
  }
  record(from, end, write(source_.substr(from, end - from), false), false);
  // The region's own comments are part of what was copied.
  while (s_.next_comment < comments_.size() && comments_[s_.next_comment].begin < end) {
    ++s_.next_comment;
  }
  s_.last_end = end;
  s_.after_line_comment = false;
}

void Writer::finish() {
  gap(static_cast<uint32_t>(source_.size()), Sep::kLine, kNoBlock, '\0');
  // Exactly one line break at the end of a non-empty text (a region copied up to the end of
  // the file may bring its own).
  while (!out_.empty() && (out_.back() == '\n' || out_.back() == '\r' || out_.back() == ' ' ||
                           out_.back() == '\t')) {
    out_.pop_back();
  }
  if (!out_.empty()) {
    out_ += newline_;
  }
}

// ------------------------------------------------------------------ gaps

void Writer::gap(uint32_t next, Sep sep, uint32_t block_indent, char next_char) {
  const bool own_lines = sep == Sep::kLine || sep == Sep::kBlank;
  // At the start of the text nothing precedes the token that it would need a new line after.
  const bool breaks = (own_lines || sep == Sep::kBreak) && !out_.empty();
  uint32_t prev = s_.last_end;
  bool need_break = s_.after_line_comment;
  bool broke = false;
  bool any_comment = false;
  while (s_.next_comment < comments_.size() && comments_[s_.next_comment].begin < next) {
    const Comment& c = comments_[s_.next_comment++];
    if (c.begin < s_.last_end) {
      continue;  // already written (moved by pair())
    }
    const uint32_t lines = newlines(prev, c.begin);
    if (lines > 0 || need_break) {
      // On a line of its own, as the author had it.
      const bool blank =
          (sep == Sep::kBlank || (sep == Sep::kLine && any_comment)) && blank_line(prev, c.begin);
      newline(blank, own_lines ? comment_indent(c, next, block_indent) : s_.continuation);
      broke = true;
    } else {
      // At the end of the line of what precedes it.
      const bool hug = sep == Sep::kNone && !any_comment && !out_.empty() && opens(out_.back());
      s_.pending_space = !hug;
    }
    record(c.begin, c.end, write(printed_comment(source_, c), false), true);
    s_.last_end = c.end;
    s_.after_line_comment = c.line;
    any_comment = true;
    if (c.directive == Directive::kOff) {
      copy_region_after(c);
      if (next < s_.verbatim_end) {
        return;  // the token is in the region
      }
    }
    prev = s_.last_end;
    need_break = s_.after_line_comment;
  }
  const uint32_t lines = newlines(prev, next);
  if (need_break || (any_comment && lines > 0) || (breaks && !broke)) {
    const bool blank = sep == Sep::kBlank && blank_line(prev, next);
    newline(blank, own_lines ? s_.indent : s_.continuation);
  } else if (any_comment) {
    s_.pending_space = !(sep == Sep::kNone && closes(next_char));
  } else {
    s_.pending_space = sep == Sep::kSpace;
  }
}

uint32_t Writer::comment_indent(const Comment& comment, uint32_t next,
                                uint32_t block_indent) const {
  if (block_indent != kNoBlock && next < source_.size() &&
      source_column(comment.begin) > source_column(next)) {
    return block_indent;
  }
  return s_.indent;
}

void Writer::copy_region_after(const Comment& off) {
  size_t on = s_.next_comment;
  while (on < comments_.size() && comments_[on].directive != Directive::kOn) {
    ++on;
  }
  const bool closed = on < comments_.size();
  const uint32_t end = closed ? comments_[on].end : static_cast<uint32_t>(source_.size());
  // Straight into the output: the region's first line break and indentation are its own.
  s_.pending_space = false;
  if (end > off.end) {
    s_.at_line_start = false;
    record(off.end, end, write(source_.substr(off.end, end - off.end), false), false);
  }
  s_.next_comment = closed ? on + 1 : comments_.size();
  s_.last_end = end;
  s_.verbatim_end = end;
  s_.after_line_comment = closed;  // `// yagi-fmt: on` is a line comment
}

// ------------------------------------------------------------------ low level

void Writer::newline(bool blank, uint32_t indent) {
  if (!out_.empty()) {
    out_ += newline_;
    widths_.push_back(0);
    if (blank) {
      out_ += newline_;
      widths_.push_back(0);
    }
    s_.column = 0;
  }
  s_.at_line_start = true;
  s_.pending_indent = indent;
  s_.pending_space = false;
}

size_t Writer::write(std::string_view text, bool code) {
  if (text.empty()) {
    return out_.size();
  }
  if (s_.at_line_start) {
    out_.append(s_.pending_indent, ' ');
    s_.column = s_.pending_indent;
    s_.line_indent = s_.pending_indent;
    s_.at_line_start = false;
  } else if (s_.pending_space) {
    out_ += ' ';
    ++s_.column;
  }
  s_.pending_space = false;
  const size_t begin = out_.size();
  out_.append(text);
  uint32_t column = s_.column;
  for (const char c : text) {
    if (c == '\n') {
      if (code) {
        widths_.back() = std::max(widths_.back(), column);
      }
      widths_.push_back(0);
      column = 0;
      s_.line_indent = 0;
    } else if (c != '\r' && starts_character(c)) {
      ++column;
    }
  }
  if (text.find('\n') != std::string_view::npos) {
    // A token or comment spanning lines: its last line is indented the way it was written.
    const std::string_view last = text.substr(text.rfind('\n') + 1);
    s_.line_indent = static_cast<uint32_t>(std::min(last.find_first_not_of(" \t"), last.size()));
  }
  s_.column = column;
  if (code) {
    widths_.back() = std::max(widths_.back(), column);
  }
  return begin;
}

void Writer::record(uint32_t src_begin, uint32_t src_end, size_t out_begin, bool comment) {
  if (!record_spans_) {
    return;
  }
  spans_.push_back({src_begin, src_end, static_cast<uint32_t>(out_begin),
                    static_cast<uint32_t>(out_.size()), comment});
}

uint32_t Writer::newlines(uint32_t from, uint32_t to) const {
  if (to <= from) {
    return 0;
  }
  return static_cast<uint32_t>(std::count(source_.begin() + from, source_.begin() + to, '\n'));
}

bool Writer::blank_line(uint32_t from, uint32_t to) const {
  // An empty line, not merely two line breaks: a dropped `;` on a line of its own leaves none.
  bool after_break = false;
  for (uint32_t i = from; i < to; ++i) {
    const char c = source_[i];
    if (c == '\n') {
      if (after_break) return true;
      after_break = true;
    } else if (c != ' ' && c != '\t' && c != '\r' && c != '\f' && c != '\v') {
      after_break = false;
    }
  }
  return false;
}

uint32_t Writer::source_column(uint32_t offset) const {
  const size_t line_start = offset == 0 ? std::string_view::npos : source_.rfind('\n', offset - 1);
  return offset - static_cast<uint32_t>(line_start == std::string_view::npos ? 0 : line_start + 1);
}

// ------------------------------------------------------------------ measuring

Writer::State Writer::checkpoint() const {
  State state = s_;
  state.out_size = out_.size();
  state.spans = spans_.size();
  state.widths = widths_.size();
  state.last_width = widths_.back();
  return state;
}

void Writer::rollback(const State& state) {
  out_.resize(state.out_size);
  spans_.resize(state.spans);
  widths_.resize(state.widths);
  widths_.back() = state.last_width;
  s_ = state;
}

size_t Writer::first_line_over(const State& from, uint32_t width) const {
  for (size_t line = from.widths - 1; line < widths_.size(); ++line) {
    if (widths_[line] > width) {
      return line;
    }
  }
  return npos;
}

}  // namespace yagi::format
