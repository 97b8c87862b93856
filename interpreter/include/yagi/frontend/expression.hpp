#pragma once

// One expression typed on its own (the language server's `yagi.evaluate`, a console's
// evaluation): a formula, a set expression or a value expression, parsed and lowered with the
// grammar of programs. Names are not resolved here; the runtime's Inspector looks relations
// and globals up by name.

#include <memory>
#include <optional>
#include <string>

#include "yagi/ast/ast.hpp"

namespace yagi::frontend {

struct Expression {
  enum class Kind { kFormula, kSet, kValue };
  Kind kind = Kind::kFormula;
  /// Exactly one is set, by kind; they point into `file`.
  const ast::Formula* formula = nullptr;
  const ast::SetExpr* set = nullptr;
  const ast::ValueExpr* value = nullptr;
  std::shared_ptr<const ast::File> file;  // owns the nodes (FileId kNoFile)
};

/// Reads `text` as a formula if it is one (`<$x> in at and $x != "A"`), else as a set
/// expression (`at + {<"b">}`, a relation name), else as a value (`"a" + $x`). Returns nullopt
/// with `error` set when it is none of them.
std::optional<Expression> parse_expression(const std::string& text, std::string& error);

}  // namespace yagi::frontend
