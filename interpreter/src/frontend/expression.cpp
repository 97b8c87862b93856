#include "yagi/frontend/expression.hpp"

#include <variant>

#include "yagi/syntax/lower.hpp"
#include "yagi/syntax/syntax_tree.hpp"

namespace yagi::frontend {
namespace {

/// The single statement of `source` when it parses without errors, else null.
const ast::Statement* only_statement(const std::string& source,
                                     std::shared_ptr<const ast::File>& file) {
  const syntax::SyntaxTree tree = syntax::SyntaxTree::parse(source);
  if (tree.has_errors()) return nullptr;
  syntax::NodeIdAllocator ids;
  DiagnosticList diagnostics;
  auto lowered = std::make_shared<ast::File>(syntax::lower(tree, kNoFile, ids, diagnostics));
  if (diagnostics.has_errors() || lowered->items.size() != 1) return nullptr;
  const auto* statement = std::get_if<ast::Statement>(&lowered->items.front().node);
  file = lowered;
  return statement;
}

}  // namespace

std::optional<Expression> parse_expression(const std::string& text, std::string& error) {
  // A newline before the closer, so that a trailing `//` comment cannot swallow it.
  Expression out;
  std::shared_ptr<const ast::File> file;
  if (const ast::Statement* s = only_statement("test " + text + "\n;", file);
      s != nullptr && s->kind == ast::Statement::Kind::kTest && s->condition) {
    out.kind = Expression::Kind::kFormula;
    out.formula = s->condition.get();
    out.file = file;
    return out;
  }
  if (const ast::Statement* s = only_statement("yagi_evaluate = " + text + "\n;", file);
      s != nullptr && s->kind == ast::Statement::Kind::kFluentAssign && s->set_value) {
    out.kind = Expression::Kind::kSet;
    out.set = s->set_value.get();
    out.file = file;
    return out;
  }
  if (const ast::Statement* s = only_statement("$yagi_evaluate = " + text + "\n;", file);
      s != nullptr && s->kind == ast::Statement::Kind::kVariableAssign && s->value) {
    out.kind = Expression::Kind::kValue;
    out.value = s->value.get();
    out.file = file;
    return out;
  }
  error = "'" + text + "' is not a formula, a set expression or a value";
  return std::nullopt;
}

}  // namespace yagi::frontend
