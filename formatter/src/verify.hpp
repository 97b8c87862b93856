#pragma once

// The formatter's safety checks (docs/formatting.md, "Safety"): what a text means (its AST),
// which comments it has and which syntax errors, taken from the input once and from every
// output; an output is accepted only when all three agree.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "comments.hpp"
#include "yagi/ast/ast.hpp"
#include "yagi/diagnostics/diagnostic.hpp"
#include "yagi/syntax/syntax_tree.hpp"

namespace yagi::format {

struct Snapshot {
  ast::File ast;                      // doc comments without trailing whitespace
  std::vector<std::string> comments;  // every comment as printed, sorted
  DiagnosticList syntax;              // syntax errors
  bool too_deep = false;              // lowering cut off nesting deeper than it analyses
};

Snapshot take_snapshot(const syntax::SyntaxTree& tree, const CommentTable& comments, FileId file);

/// Why `after` is not a faithful formatting of the text `before` was taken from, as a
/// diagnostic located in that text; nothing when it is. With `tolerate_errors`, the output may
/// have syntax errors, but exactly the kinds and number the input has.
std::optional<Diagnostic> check_output(const Snapshot& before, std::string_view before_text,
                                       const std::string& after, bool tolerate_errors, FileId file);

/// The code of the formatter's own diagnostic: it refused to format (docs/formatting.md).
inline constexpr const char* kRefusedCode = "F001";

}  // namespace yagi::format
