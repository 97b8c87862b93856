#pragma once

// Syntax errors people understand: one diagnostic per error region, derived from ERROR and
// MISSING nodes, `missing_closer` nodes and unterminated strings/comments, worded from the
// surrounding context ("`while` at 3:5 is not closed: expected `end while`").

#include "yagi/diagnostics/diagnostic.hpp"
#include "yagi/source/source.hpp"
#include "yagi/syntax/syntax_tree.hpp"

namespace yagi::syntax {

/// Appends the syntax diagnostics of `tree` (parsed from `source.text`) to `out`, in document
/// order. Adds nothing for a tree without syntax errors.
void syntax_diagnostics(const SyntaxTree& tree, const SourceFile& source, DiagnosticList& out);

}  // namespace yagi::syntax
