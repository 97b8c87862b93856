#pragma once

// Structural equality of ASTs: do two lowered files mean the same program, written the same
// way? The formatter's safety check asks this of its input and its output (docs/formatting.md).
//
// Ignored: every source range (Node::range, Statement::keyword, DomainValue::range), every
// NodeId, IncludeDirective::resolved (the loader's business, not the text's), and empty
// statements (`;`), wherever they stand: a block of only empty statements equals an empty one.
// Everything else is compared, including what records how the program was written: the
// number of parentheses around each formula, the shorthand flags (`Tuple::bare_value`,
// `SetExpr::from_tuple`, `DomainValue::from_range`) and doc comments.

#include <optional>
#include <string>

#include "yagi/ast/ast.hpp"
#include "yagi/source/source.hpp"

namespace yagi::ast {

/// Where two ASTs first differ, in document order: the range of the differing node in each
/// (invalid when that side has no node there, e.g. one file has fewer items) and what differs.
struct Mismatch {
  SourceRange left;
  SourceRange right;
  std::string what;  // e.g. "statement kind", "formula parentheses", "doc comment"
};

/// Removes trailing blanks (space, tab, CR, FF, VT) from every line of every doc comment:
/// the formatter drops trailing whitespace of `//` comments, so a file and its formatting
/// compare equal only after this. Every line is kept, an empty last line too.
void trim_doc_comment_lines(File& file);

/// The first difference between `a` and `b`, or nothing when they are structurally equal.
std::optional<Mismatch> first_difference(const File& a, const File& b);

bool equal(const File& a, const File& b);
bool equal(const Formula& a, const Formula& b);
bool equal(const SetExpr& a, const SetExpr& b);
bool equal(const Statement& a, const Statement& b);
bool equal(const Block& a, const Block& b);

}  // namespace yagi::ast
