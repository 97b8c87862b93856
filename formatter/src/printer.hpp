#pragma once

// The printer: walks the concrete tree and tells the Writer which token comes next and what
// the style wants before it (docs/formatting.md). printer.cpp has the top level, declarations
// and the line-width machinery; print_statements.cpp the statements; print_expressions.cpp
// formulas, sets, values, lists and domains.

#include <tree_sitter/api.h>

#include <algorithm>
#include <cstdint>
#include <exception>
#include <vector>

#include "comments.hpp"
#include "grammar.hpp"
#include "writer.hpp"
#include "yagi/format/format.hpp"
#include "yagi/syntax/syntax_tree.hpp"

namespace yagi::format {

/// Thrown when the tree nests deeper than the printer recurses (Printer::kMaxDepth).
struct NestingTooDeep : std::exception {
  const char* what() const noexcept override { return "nested too deeply to format"; }
};

class Printer {
 public:
  /// The same bound as lowering's: deeper input is refused rather than risking the stack.
  static constexpr uint32_t kMaxDepth = 1000;

  /// `errors`: the ranges of the input's syntax errors (tolerate mode copies the top-level
  /// items they touch as written).
  Printer(const syntax::SyntaxTree& tree, const CommentTable& comments, Writer& writer,
          const FormatOptions& options, std::vector<ByteRange> errors = {});

  /// Prints the whole file. With options.tolerate_errors, top-level items with syntax errors
  /// are copied as written.
  void program();

 private:
  // printer.cpp: top level and declarations
  bool broken(TSNode item) const;
  void item(TSNode node, Sep sep);
  void include(TSNode node, Sep sep);
  void relation(TSNode node, Sep sep);
  void action(TSNode node, Sep sep);
  void section(TSNode node, Sep sep, uint32_t block_indent);
  bool effect_inline(TSNode node, Sep sep, uint32_t block_indent);
  void callable(TSNode node, Sep sep);
  void sense(TSNode node, Sep sep);
  /// `end` + keyword at the construct's indentation; a missing_closer prints nothing.
  void closer(const std::vector<Child>& kids, size_t at, uint32_t block_indent);
  /// Renders a statement or header, then breaks set literals one at a time, the widest on the
  /// first line that is too wide, until every line fits or no literal is left to break.
  template <class Render>
  void unit(uint32_t continuation, Render&& render);
  bool fits(const Writer::State& from) const;

  // print_statements.cpp
  void block(TSNode node, uint32_t indent, Sep first);
  void statement(TSNode node, Sep sep);
  void compound(TSNode node, Sep sep);
  bool is_compound(TSSymbol symbol) const;

  // print_expressions.cpp
  void node(TSNode node, Sep sep);
  void binary(TSNode node, Sep sep);
  void sequence(const std::vector<Child>& kids, Sep sep);
  void list(const std::vector<Child>& kids, Sep sep);
  void broken_list(const std::vector<Child>& kids, Sep sep);
  void set_literal(TSNode node, Sep sep);
  void domain(TSNode node, Sep sep, bool broken);
  bool author_break(uint32_t from, uint32_t to) const;

  /// Counts one level of nesting for the duration of a scope.
  class Nest {
   public:
    explicit Nest(Printer& printer) : printer_(printer) {
      if (++printer_.depth_ > kMaxDepth) {
        --printer_.depth_;
        throw NestingTooDeep();
      }
    }
    ~Nest() { --printer_.depth_; }
    Nest(const Nest&) = delete;
    Nest& operator=(const Nest&) = delete;

   private:
    Printer& printer_;
  };

  struct FlatLiteral {
    uint32_t begin;     // source offset of the literal
    size_t first_line;  // output lines it occupies
    size_t last_line;
    uint32_t indent;        // of the line its `{` is on
    uint32_t first_column;  // after its `{`
    uint32_t last_column;   // after its `}`
    size_t size;            // bytes it takes flat
  };

  const Grammar& g_;
  const syntax::SyntaxTree& tree_;
  const CommentTable& comments_;
  Writer& w_;
  uint32_t step_;   // one indentation level
  uint32_t width_;  // the line width
  bool tolerate_;
  std::vector<ByteRange> errors_;
  uint32_t depth_ = 0;
  bool in_unit_ = false;
  std::vector<uint32_t> broken_literals_;   // set literals of the current unit printed broken
  std::vector<FlatLiteral> flat_literals_;  // set literals the last rendering printed flat
};

// Defined here because every printer file uses it.
template <class Render>
void Printer::unit(uint32_t continuation, Render&& render) {
  if (in_unit_) {
    render();  // units do not nest; the outer one measures
    return;
  }
  in_unit_ = true;
  const uint32_t saved = w_.continuation();
  w_.set_continuation(continuation);
  const Writer::State start = w_.checkpoint();
  broken_literals_.clear();
  while (true) {
    flat_literals_.clear();
    render();
    const size_t over = w_.first_line_over(start, width_);
    if (over == Writer::npos) {
      break;
    }
    // Of the literals on that line that breaking helps (one that reaches past the width, or
    // one after which the rest of the line would fit), the widest gains the most. Breaking a
    // literal far from where the line gets too wide would only scatter it.
    const FlatLiteral* candidate = nullptr;
    const uint32_t line_width = w_.width_of_line(over);
    for (const FlatLiteral& l : flat_literals_) {
      const uint32_t rest = line_width > l.last_column ? line_width - l.last_column : 0;
      const bool helps =
          l.first_column <= width_ && (l.last_column > width_ || l.indent + 1 + rest <= width_);
      if (l.first_line <= over && over <= l.last_line && helps &&
          (candidate == nullptr || l.size > candidate->size)) {
        candidate = &l;
      }
    }
    if (candidate == nullptr) {
      break;  // nothing left that breaking would shorten: the line stays long
    }
    broken_literals_.push_back(candidate->begin);
    w_.rollback(start);
  }
  broken_literals_.clear();
  flat_literals_.clear();
  w_.set_continuation(saved);
  in_unit_ = false;
}

/// True if `node` and everything under it parsed cleanly: no ERROR or MISSING node, no
/// missing_closer, no unterminated string.
bool is_clean(const syntax::SyntaxTree& tree, TSNode node);

}  // namespace yagi::format
