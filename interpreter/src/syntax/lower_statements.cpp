// Lowering of statements and blocks (spec 5).

#include "lower_context.hpp"

namespace yagi::syntax::lowering {

namespace {

using Kind = ast::Statement::Kind;

/// Statements that start with a keyword get its range; the others start with a name.
void set_keyword(Context& cx, ast::Statement& s, TSNode node) {
  s.keyword = cx.range(first_token(node));
}

ast::AssignOp assign_op(std::string_view text) {
  if (text == "+=") return ast::AssignOp::kAdd;
  if (text == "-=") return ast::AssignOp::kRemove;
  return ast::AssignOp::kAssign;
}

void call(Context& cx, ast::Statement& s, TSNode node) {
  s.name = name_field(cx, node, "name");
  s.keyword = s.name.range;
  for_each_field(field(node, "arguments"), "argument", [&](TSNode argument) {
    if (auto value = value_expr(cx, argument)) {
      s.arguments.push_back(std::move(*value));
    }
  });
}

void fluent_assignment(Context& cx, ast::Statement& s, TSNode node) {
  s.name = name_field(cx, node, "name");
  s.keyword = s.name.range;
  s.assign_op = assign_op(cx.text(field(node, "operator")));
  s.set_value = set_expr(cx, field(node, "value"));
}

void variable_assignment(Context& cx, ast::Statement& s, TSNode node) {
  const TSNode var = field(node, "variable");
  s.variable = kind_of(var) == NodeKind::kVariable ? variable(cx, var)
                                                   : cx.make_missing<ast::Variable>(node);
  s.keyword = s.variable.range;
  s.value = value_expr(cx, field(node, "value"));
}

void query(Context& cx, ast::Statement& s, TSNode node) {
  s.name = name_field(cx, node, "name");
  s.keyword = s.name.range;
}

void conditional(Context& cx, ast::Statement& s, TSNode node) {
  set_keyword(cx, s, node);
  s.condition = formula(cx, field(node, "condition"));
}

void if_statement(Context& cx, ast::Statement& s, TSNode node) {
  conditional(cx, s, node);
  s.body = block_field(cx, node, "consequence");
  const TSNode alternative = field(node, "alternative");
  if (!ts_node_is_null(alternative)) {
    s.else_body = block(cx, alternative);
  }
}

void while_statement(Context& cx, ast::Statement& s, TSNode node) {
  conditional(cx, s, node);
  s.body = block_field(cx, node, "body");
}

/// foreach and pick: a pattern over a source, then a body.
void binder(Context& cx, ast::Statement& s, TSNode node) {
  set_keyword(cx, s, node);
  s.pattern = tuple_field(cx, node, "pattern");
  s.source = set_expr(cx, field(node, "source"));
  s.body = block_field(cx, node, "body");
}

void choose(Context& cx, ast::Statement& s, TSNode node) {
  set_keyword(cx, s, node);
  for_each_field(node, "branch", [&](TSNode branch) { s.branches.push_back(block(cx, branch)); });
}

void search(Context& cx, ast::Statement& s, TSNode node) {
  set_keyword(cx, s, node);
  s.body = block_field(cx, node, "body");
}

void empty(Context&, ast::Statement& s, TSNode) { s.keyword = s.range; }

using Filler = void (*)(Context&, ast::Statement&, TSNode);

struct Rule {
  NodeKind node;
  Kind kind;
  Filler fill;
};

// Dispatching through a table (rather than a switch the compiler would inline) keeps each
// kind's temporaries in that kind's own frame: only the frames of the kinds actually nested
// stack up, which keeps deep nesting cheap.
constexpr Rule kRules[] = {
    {NodeKind::kCallStatement, Kind::kCall, call},
    {NodeKind::kFluentAssignment, Kind::kFluentAssign, fluent_assignment},
    {NodeKind::kVariableAssignment, Kind::kVariableAssign, variable_assignment},
    {NodeKind::kFluentQuery, Kind::kQuery, query},
    {NodeKind::kTestStatement, Kind::kTest, conditional},
    {NodeKind::kIfStatement, Kind::kIf, if_statement},
    {NodeKind::kWhileStatement, Kind::kWhile, while_statement},
    {NodeKind::kForeachStatement, Kind::kForeach, binder},
    {NodeKind::kPickStatement, Kind::kPick, binder},
    {NodeKind::kChooseStatement, Kind::kChoose, choose},
    {NodeKind::kSearchStatement, Kind::kSearch, search},
    {NodeKind::kEmptyStatement, Kind::kEmpty, empty},
};

const Rule* rule_for(NodeKind kind) {
  for (const Rule& rule : kRules) {
    if (rule.node == kind) {
      return &rule;
    }
  }
  return nullptr;
}

}  // namespace

bool append_statement(Context& cx, TSNode node, std::vector<ast::Statement>& out) {
  const Rule* rule = rule_for(kind_of(node));
  if (rule == nullptr) {
    return false;
  }
  const DepthGuard guard(cx, node);
  if (!guard) {
    return false;
  }
  // Filled in place: a Statement is large, and one copy per nesting level on the stack would
  // make deep nesting costly. Only the nested blocks' vectors grow below, never `out`.
  ast::Statement& s = out.emplace_back();
  cx.stamp(s, node);
  s.kind = rule->kind;
  rule->fill(cx, s, node);
  return true;
}

ast::Block block(Context& cx, TSNode node) {
  auto out = cx.make<ast::Block>(node);
  // ERROR children are skipped by for_each_child; the statements around them survive.
  for_each_child(node,
                 [&](TSNode child, const char*) { append_statement(cx, child, out.statements); });
  return out;
}

ast::Block block_field(Context& cx, TSNode parent, std::string_view field_name) {
  const TSNode node = field(parent, field_name);
  if (ts_node_is_null(node)) {
    return cx.make_missing<ast::Block>(parent);
  }
  return block(cx, node);
}

}  // namespace yagi::syntax::lowering
