// Lowering: the concrete syntax tree of one file -> the typed AST (lower.hpp, ast.hpp).
//
// This file lowers the top level (items, declarations, includes); lower_expressions.cpp,
// lower_statements.cpp, lower_domains.cpp (`...` ranges, E060) and lower_docs.cpp (doc
// comments) do the rest, sharing lower_context.hpp.
//
// Ids and ranges: every AST node gets a fresh id (parents before children, in document order)
// and the byte range of the concrete node it came from. A parenthesized formula keeps the
// range of the formula inside the parentheses and counts them in `parentheses`.
// Statement::keyword is the leading keyword (`if`, `while`, `foreach`, `pick`, `choose`,
// `search`, `test`); for calls, fluent assignments and queries the name, for a variable
// assignment the variable, and for an empty statement its `;`.
//
// Desugaring (ast.hpp): a bare value in a set literal is a 1-tuple with the value's range
// (`bare_value`); a tuple where a set stands is a one-tuple literal set with the tuple's range
// (`from_tuple`); `...` ranges are expanded as lower_domains.cpp describes.
//
// Erroneous trees. Lowering never fails: ERROR nodes are skipped wherever they stand (at top
// level, in blocks, among elements; a root that is itself an ERROR still has its complete
// children lowered), and a construct whose children the parse lost still lowers. After lowering a
// tree WITH syntax errors (ERROR, MISSING or missing_closer nodes):
// * these pointers may be null: Statement::condition, ::set_value, ::value, ::source;
//   Formula::source, ::left (also for kNot, kAnd, kOr, kImplies), ::right; SetExpr::left,
//   ::right; ActionDecl::precondition and ::signal even when their section was written;
//   SenseDecl::condition;
// * a comparison Operand never has both alternatives null: a missing operand is a ValueExpr
//   with no parts (so Operand::range() is always safe), and a missing operator is kEq;
// * ValueExpr::parts may be empty; Tuple::elements and arguments may lack elements;
// * a missing Name, Variable, Tuple or Block is present with a fresh id, empty text or no
//   children, and a zero-width range at the end of its parent's node.
// For an error-free tree, every pointer ast.hpp documents for a kind is non-null, and every
// ValueExpr has at least one part.
//
// One more limit: nesting of formulas, sets and statements deeper than Context::kMaxDepth
// (1000) levels is cut off, with an E001 diagnostic, so that no input can exhaust the stack;
// that inner part is then null or missing as above.

#include "yagi/syntax/lower.hpp"

#include "lower_context.hpp"

namespace yagi::syntax {

namespace {

using lowering::Context;
using lowering::DocComments;
using lowering::field;
using lowering::for_each_field;
using lowering::kind_of;
using lowering::NodeKind;

ast::RelationDecl relation(Context& cx, TSNode node, bool is_fact) {
  auto out = cx.make<ast::RelationDecl>(node);
  out.is_fact = is_fact;
  out.name = lowering::name_field(cx, node, "name");
  for_each_field(node, "domain",
                 [&](TSNode domain) { out.columns.push_back(lowering::domain(cx, domain)); });
  return out;
}

ast::ActionDecl action(Context& cx, TSNode node) {
  auto out = cx.make<ast::ActionDecl>(node);
  out.name = lowering::name_field(cx, node, "name");
  out.parameters = lowering::parameters(cx, field(node, "parameters"));
  const TSNode externals = field(node, "external");
  // The keyword alone counts too: `external` with a list the parse lost is still a setting
  // action, so its checks (e.g. "needs a signal") still apply.
  out.has_external = !ts_node_is_null(externals) || lowering::has_token(node, "external");
  out.externals = lowering::parameters(cx, externals);
  out.precondition = lowering::formula(cx, field(field(node, "precondition"), "condition"));
  const TSNode effect = field(node, "effect");
  if (!ts_node_is_null(effect)) {
    out.effect = lowering::block_field(cx, effect, "body");
  }
  out.signal = lowering::value_expr(cx, field(field(node, "signal"), "value"));
  return out;
}

/// Procedures and events have the same shape: a name, parameters and a body.
template <class Decl>
Decl callable(Context& cx, TSNode node) {
  auto out = cx.make<Decl>(node);
  out.name = lowering::name_field(cx, node, "name");
  out.parameters = lowering::parameters(cx, field(node, "parameters"));
  out.body = lowering::block_field(cx, node, "body");
  return out;
}

ast::SenseDecl sense(Context& cx, TSNode node) {
  auto out = cx.make<ast::SenseDecl>(node);
  out.name = lowering::name_field(cx, node, "name");
  out.parameters = lowering::parameters(cx, field(node, "parameters"));
  out.externals = lowering::parameters(cx, field(node, "external"));
  out.condition = lowering::formula(cx, field(node, "condition"));
  return out;
}

ast::IncludeDirective include(Context& cx, TSNode node) {
  auto out = cx.make<ast::IncludeDirective>(node);
  out.path = lowering::string_value(cx.text(field(node, "path")));
  out.resolved = kNoFile;  // the program loader resolves it
  return out;
}

template <class Decl>
ast::Item documented(Decl decl, const DocComments& docs) {
  decl.doc = docs.above(decl.range.bytes.begin);
  return ast::Item{std::move(decl)};
}

std::optional<ast::Item> item(Context& cx, const DocComments& docs, TSNode node) {
  switch (kind_of(node)) {
    case NodeKind::kIncludeDirective:
      return ast::Item{include(cx, node)};
    case NodeKind::kFluentDeclaration:
      return documented(relation(cx, node, /*is_fact=*/false), docs);
    case NodeKind::kFactDeclaration:
      return documented(relation(cx, node, /*is_fact=*/true), docs);
    case NodeKind::kActionDeclaration:
      return documented(action(cx, node), docs);
    case NodeKind::kProcedureDeclaration:
      return documented(callable<ast::ProcDecl>(cx, node), docs);
    case NodeKind::kExogenousEventDeclaration:
      return documented(callable<ast::EventDecl>(cx, node), docs);
    case NodeKind::kSenseDeclaration:
      return ast::Item{sense(cx, node)};
    default: {
      std::vector<ast::Statement> statement;
      if (lowering::append_statement(cx, node, statement)) {
        return ast::Item{std::move(statement.front())};
      }
      return std::nullopt;  // ERROR nodes and stray fragments of a broken parse
    }
  }
}

}  // namespace

ast::File lower(const SyntaxTree& tree, FileId file, NodeIdAllocator& ids,
                DiagnosticList& diagnostics) {
  Context cx(tree, file, ids, diagnostics);
  const DocComments docs(tree);
  ast::File out;
  out.id = file;
  // The root is `program`, or an ERROR when nothing parsed; either way its children are the
  // candidates for items, and whatever is not an item is skipped.
  lowering::for_each_child(tree.root(), [&](TSNode child, const char*) {
    if (auto lowered = item(cx, docs, child)) {
      out.items.push_back(std::move(*lowered));
    }
  });
  return out;
}

}  // namespace yagi::syntax
