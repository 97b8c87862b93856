#pragma once

// Private to the lowering (lower*.cpp): the state one lower() call shares, the concrete-tree
// helpers every part uses, and the entry points of the parts (expressions, statements,
// domains, doc comments). Nothing here is part of the library's API.

#include <tree_sitter/api.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "yagi/ast/ast.hpp"
#include "yagi/diagnostics/diagnostic.hpp"
#include "yagi/syntax/lower.hpp"
#include "yagi/syntax/syntax_tree.hpp"

namespace yagi::syntax::lowering {

// ------------------------------------------------------------------ node kinds

/// The named node types lowering dispatches on (grammar.js); everything else is kOther.
enum class NodeKind {
  kOther,
  kIncludeDirective,
  kFluentDeclaration,
  kFactDeclaration,
  kDomain,
  kStringDomain,
  kFiniteDomain,
  kEllipsis,
  kActionDeclaration,
  kProcedureDeclaration,
  kExogenousEventDeclaration,
  kSenseDeclaration,
  kCallStatement,
  kFluentAssignment,
  kVariableAssignment,
  kFluentQuery,
  kTestStatement,
  kIfStatement,
  kWhileStatement,
  kForeachStatement,
  kPickStatement,
  kChooseStatement,
  kSearchStatement,
  kEmptyStatement,
  kQuantifiedFormula,
  kImplication,
  kDisjunction,
  kConjunction,
  kNegation,
  kParenthesizedFormula,
  kBoolean,
  kMembership,
  kComparison,
  kRelationReference,
  kSetOperation,
  kSetLiteral,
  kTuple,
  kWildcard,
  kUnknown,
  kConcatenation,
  kIdentifier,
  kVariable,
  kString,
  kComment,
};

/// The kind of a node; kOther for null, anonymous, ERROR and unknown nodes.
NodeKind kind_of(TSNode node);

bool is_set_kind(NodeKind kind);
bool is_value_kind(NodeKind kind);

// ------------------------------------------------------------------ walking children

/// Calls `visit(child, field)` for every child of `node` that is neither an extra (comment)
/// nor an ERROR node, in order; `field` is the child's field name or nullptr. Fields are read
/// from a cursor rather than with ts_node_child_by_field_name so repeated fields (`element`,
/// `parameter`, ...) and single ones are found the same way.
template <class Visit>
void for_each_child(TSNode node, Visit&& visit) {
  if (ts_node_is_null(node)) {
    return;
  }
  TSTreeCursor cursor = ts_tree_cursor_new(node);
  struct CursorDeleter {
    TSTreeCursor* cursor;
    ~CursorDeleter() { ts_tree_cursor_delete(cursor); }
  } deleter{&cursor};
  if (!ts_tree_cursor_goto_first_child(&cursor)) {
    return;
  }
  do {
    const TSNode child = ts_tree_cursor_current_node(&cursor);
    if (!ts_node_is_extra(child) && !is_error(child)) {
      visit(child, ts_tree_cursor_current_field_name(&cursor));
    }
  } while (ts_tree_cursor_goto_next_sibling(&cursor));
}

/// Calls `visit(child)` for every child in field `name` (repeated fields give several).
template <class Visit>
void for_each_field(TSNode node, std::string_view name, Visit&& visit) {
  for_each_child(node, [&](TSNode child, const char* field) {
    if (field != nullptr && name == field) {
      visit(child);
    }
  });
}

/// The first child in field `name`, or a null node when the field is absent.
TSNode field(TSNode node, std::string_view name);

/// The first child that is not an extra (a construct's leading keyword), or a null node.
TSNode first_token(TSNode node);

/// True if `node` has an anonymous child token of type `type` (e.g. `external`), directly or
/// inside an ERROR child.
bool has_token(TSNode node, std::string_view type);

// ------------------------------------------------------------------ shared state

/// The state of one lower() call: where ids, ranges, text and diagnostics come from, and the
/// nesting depth guard.
class Context {
 public:
  /// Nesting of formulas, sets and statements beyond this is cut off (with a diagnostic), so
  /// a pathological input cannot exhaust the stack of lowering or of the AST's destructors.
  static constexpr uint32_t kMaxDepth = 1000;

  Context(const SyntaxTree& tree, FileId file, NodeIdAllocator& ids, DiagnosticList& diagnostics)
      : tree_(tree), file_(file), ids_(ids), diagnostics_(diagnostics) {}

  FileId file() const { return file_; }
  DiagnosticList& diagnostics() { return diagnostics_; }
  std::string_view text(TSNode node) const;
  SourceRange range(TSNode node) const;
  SourceRange range(uint32_t begin, uint32_t end) const { return {file_, {begin, end}}; }
  /// Where a child that the parse left out would have been: zero width at the parent's end.
  SourceRange missing_in(TSNode parent) const;

  /// Gives `node` a fresh id and the range of `from`.
  void stamp(ast::Node& node, TSNode from) {
    node.id = ids_.next();
    node.range = range(from);
  }
  /// A node of type T with a fresh id and the range of `from`.
  template <class T>
  T make(TSNode from) {
    T node;
    stamp(node, from);
    return node;
  }
  /// Like make(), for a child the parse left out (see missing_in()).
  template <class T>
  T make_missing(TSNode parent) {
    T node;
    node.id = ids_.next();
    node.range = missing_in(parent);
    return node;
  }

  /// Counts one level of nesting; false (and a diagnostic, once) when too deep.
  bool enter(TSNode node);
  void leave() { --depth_; }

 private:
  const SyntaxTree& tree_;
  FileId file_;
  NodeIdAllocator& ids_;
  DiagnosticList& diagnostics_;
  uint32_t depth_ = 0;
  bool reported_depth_ = false;
};

/// RAII for Context::enter/leave: `DepthGuard guard(cx, node); if (!guard) return ...;`.
class DepthGuard {
 public:
  DepthGuard(Context& cx, TSNode node) : cx_(cx), entered_(cx.enter(node)) {}
  ~DepthGuard() {
    if (entered_) {
      cx_.leave();
    }
  }
  DepthGuard(const DepthGuard&) = delete;
  DepthGuard& operator=(const DepthGuard&) = delete;
  explicit operator bool() const { return entered_; }

 private:
  Context& cx_;
  bool entered_;
};

// ------------------------------------------------------------------ the parts

/// The value of a string token: the text between the quotes; for an unterminated string (no
/// closing quote) the text after the opening quote.
std::string string_value(std::string_view token);

/// A variable token's name: its text without the `$`.
std::string variable_name(std::string_view token);

// lower_names.cpp
ast::Name name_field(Context& cx, TSNode parent, std::string_view field_name);
ast::Variable variable(Context& cx, TSNode node);
std::vector<ast::Variable> parameters(Context& cx, TSNode parameter_list);

// lower_expressions.cpp
std::unique_ptr<ast::ValueExpr> value_expr(Context& cx, TSNode node);
ast::Tuple tuple_field(Context& cx, TSNode parent, std::string_view field_name);
std::unique_ptr<ast::SetExpr> set_expr(Context& cx, TSNode node);
std::unique_ptr<ast::Formula> formula(Context& cx, TSNode node);

// lower_statements.cpp
ast::Block block_field(Context& cx, TSNode parent, std::string_view field_name);
ast::Block block(Context& cx, TSNode node);
/// Lowers `node` onto the end of `out` if it is a statement; false (nothing added) otherwise.
bool append_statement(Context& cx, TSNode node, std::vector<ast::Statement>& out);

// lower_domains.cpp
ast::Domain domain(Context& cx, TSNode node);

// lower_docs.cpp
/// The doc comments of one tree (spec 1): every comment node, looked up by the start of the
/// declaration they might document.
class DocComments {
 public:
  explicit DocComments(const SyntaxTree& tree);
  /// The doc comment directly above a declaration starting at byte `start` ("" if none).
  std::string above(uint32_t start) const;

 private:
  bool is_doc_line(ByteRange comment, uint32_t next_start) const;
  std::string_view text_;
  std::vector<ByteRange> comments_;  // every comment, in document order
};

}  // namespace yagi::syntax::lowering
