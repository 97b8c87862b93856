#pragma once

// The output of one formatting run. The printer hands it the tokens of the concrete tree in
// order, each with the separator the style wants before it; the writer decides what really
// goes between two tokens once it knows which comments the author put there:
//
// * A comment the author wrote on the line of the code before it stays at the end of that
//   line; a comment on a line of its own stays on a line of its own (above the next token, or,
//   before a block's closer, at the block's indentation if the author indented it so).
// * A `//` comment ends its line; so does a block comment the author ended a line with.
// * Up to one blank line is kept where the author left blank lines, between statements and
//   items (kBlank) and between comments.
// * `// yagi-fmt: off` copies the source as it is up to the end of the next
//   `// yagi-fmt: on` (or of the file); tokens in that region are skipped.
//
// It also measures the code on each output line (comments do not count), so that the printer
// can try a layout, check it against the line width and roll it back (checkpoint/rollback).

#include <tree_sitter/api.h>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "comments.hpp"

namespace yagi::format {

enum class Sep : uint8_t {
  kNone,   // directly adjacent: `f(`
  kSpace,  // one space: `a and`
  kBreak,  // a new line at the continuation indentation (a break the author chose in an
           // expression)
  kLine,   // a new line at the current indentation
  kBlank,  // a new line at the current indentation, after one blank line if the author left any
};

/// Where a piece of the source ended up in the output (for range formatting).
struct Span {
  uint32_t src_begin;
  uint32_t src_end;
  uint32_t out_begin;
  uint32_t out_end;
  bool comment;  // a comment (else a token or a region copied as written)
};

inline constexpr uint32_t kNoBlock = UINT32_MAX;

class Writer {
 public:
  /// `newline` is what a line break is written as ("\n" or "\r\n"). With `record_spans`, the
  /// writer keeps a Span for every token, comment and copied region.
  Writer(std::string_view source, const CommentTable& comments, std::string newline,
         bool record_spans);

  /// Indentation (in columns) of new lines started by kLine and kBlank.
  void set_indent(uint32_t columns) { s_.indent = columns; }
  uint32_t indent() const { return s_.indent; }
  /// Indentation of lines broken inside a construct (kBreak, or a comment forcing a break
  /// where the style wants none).
  void set_continuation(uint32_t columns) { s_.continuation = columns; }
  uint32_t continuation() const { return s_.continuation; }

  /// Writes the source text of `node` (a token) after separator `sep`. `block_indent`, when
  /// given, is the indentation of the block this token closes (`end`, `else`, `or`, a section
  /// label after `effect:`): own-line comments before it that the author indented deeper than
  /// the token stay at that indentation.
  void token(TSNode node, Sep sep, uint32_t block_indent = kNoBlock);
  /// Two tokens that belong together (`end if`, `effect:`), joined by one space or none;
  /// comments between them are written after the second.
  void pair(TSNode first, Sep sep, TSNode second, bool space, uint32_t block_indent = kNoBlock);
  /// Copies source [begin, end) as written, indentation of its first line included (top-level
  /// items with syntax errors).
  void verbatim(uint32_t begin, uint32_t end, Sep sep);
  /// Writes the comments after the last token and ends the text with one line break.
  void finish();

  /// The writer's state, to return to with rollback().
  struct State {
    size_t out_size = 0;
    size_t spans = 0;
    size_t widths = 1;
    uint32_t last_width = 0;  // widths_.back() at the time of the checkpoint
    uint32_t column = 0;
    uint32_t line_indent = 0;
    uint32_t pending_indent = 0;
    bool at_line_start = true;
    bool pending_space = false;
    bool after_line_comment = false;  // the last thing written was a `//` comment
    uint32_t last_end = 0;            // source offset after the last token or comment written
    size_t next_comment = 0;          // index of the first comment not yet written
    uint32_t verbatim_end = 0;        // tokens before this offset were copied as written
    uint32_t indent = 0;
    uint32_t continuation = 0;
  };
  State checkpoint() const;
  void rollback(const State& state);

  /// The first output line since `from` whose code is wider than `width`; npos if none.
  size_t first_line_over(const State& from, uint32_t width) const;
  /// Column after the text written so far on the current line.
  uint32_t column() const { return s_.at_line_start ? s_.pending_indent : s_.column; }
  /// The widest code column of output line `line` (0-based).
  uint32_t width_of_line(size_t line) const { return widths_.at(line); }
  /// 0-based number of the line being written.
  size_t line() const { return widths_.size() - 1; }
  /// Indentation of the line being written (or about to be started).
  uint32_t line_indent() const { return s_.at_line_start ? s_.pending_indent : s_.line_indent; }

  const std::string& text() const { return out_; }
  std::string take() { return std::move(out_); }
  const std::vector<Span>& spans() const { return spans_; }

  static constexpr size_t npos = static_cast<size_t>(-1);

 private:
  /// Writes the comments standing before source offset `next` and the separator before the
  /// token at `next` (whose first character is `next_char`, 0 at the end of the file).
  void gap(uint32_t next, Sep sep, uint32_t block_indent, char next_char);
  void newline(bool blank, uint32_t indent);
  /// Writes `text` after the pending indentation or space; returns where the text starts.
  size_t write(std::string_view text, bool code);
  void copy_region_after(const Comment& off);
  void record(uint32_t src_begin, uint32_t src_end, size_t out_begin, bool comment);
  uint32_t newlines(uint32_t from, uint32_t to) const;
  /// True if source [from, to) holds an empty line.
  bool blank_line(uint32_t from, uint32_t to) const;
  uint32_t source_column(uint32_t offset) const;
  uint32_t comment_indent(const Comment& comment, uint32_t next, uint32_t block_indent) const;

  std::string_view source_;
  const CommentTable& comments_;
  std::string newline_;
  bool record_spans_;
  std::string out_;
  std::vector<Span> spans_;
  std::vector<uint32_t> widths_{0};  // widest code column of each output line
  State s_;
};

}  // namespace yagi::format
