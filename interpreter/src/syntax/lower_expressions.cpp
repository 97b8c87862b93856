// Lowering of values, tuples, set expressions and formulas (spec 6, 7), with the paper
// shorthand desugared: a bare value in a set literal becomes a 1-tuple (`bare_value`), a tuple
// where a set is expected becomes a one-tuple literal (`from_tuple`).

#include <string_view>

#include "lower_context.hpp"

namespace yagi::syntax::lowering {

namespace {

// ------------------------------------------------------------------ atoms and tuples

std::optional<ast::Atom> atom(Context& cx, TSNode node) {
  ast::Atom::Kind kind{};
  switch (kind_of(node)) {
    case NodeKind::kString:
      kind = ast::Atom::Kind::kString;
      break;
    case NodeKind::kVariable:
      kind = ast::Atom::Kind::kVariable;
      break;
    case NodeKind::kWildcard:
      kind = ast::Atom::Kind::kWildcard;
      break;
    case NodeKind::kUnknown:
      kind = ast::Atom::Kind::kUnknown;
      break;
    default:
      return std::nullopt;
  }
  auto out = cx.make<ast::Atom>(node);
  out.kind = kind;
  if (kind == ast::Atom::Kind::kString) {
    out.text = string_value(cx.text(node));
  } else if (kind == ast::Atom::Kind::kVariable) {
    out.text = variable_name(cx.text(node));
  }
  return out;
}

ast::Tuple tuple(Context& cx, TSNode node) {
  auto out = cx.make<ast::Tuple>(node);
  for_each_field(node, "element", [&](TSNode element) {
    if (auto a = atom(cx, element)) {
      out.elements.push_back(std::move(*a));
    }
  });
  return out;
}

/// `{"P"}`: the value becomes the 1-tuple `<"P">`, both with the value's range.
ast::Tuple bare_tuple(Context& cx, TSNode value) {
  auto out = cx.make<ast::Tuple>(value);
  out.bare_value = true;
  if (auto a = atom(cx, value)) {
    out.elements.push_back(std::move(*a));
  }
  return out;
}

// ------------------------------------------------------------------ sets

std::unique_ptr<ast::SetExpr> new_set(Context& cx, TSNode node, ast::SetExpr::Kind kind) {
  auto out = std::make_unique<ast::SetExpr>(cx.make<ast::SetExpr>(node));
  out->kind = kind;
  return out;
}

std::unique_ptr<ast::SetExpr> set_literal(Context& cx, TSNode node) {
  auto out = new_set(cx, node, ast::SetExpr::Kind::kLiteral);
  for_each_field(node, "element", [&](TSNode element) {
    const NodeKind kind = kind_of(element);
    if (kind == NodeKind::kTuple) {
      out->tuples.push_back(tuple(cx, element));
    } else if (kind == NodeKind::kString || kind == NodeKind::kVariable) {
      out->tuples.push_back(bare_tuple(cx, element));
    }
  });
  return out;
}

/// `F += <"a">;`: the singleton set `{<"a">}`; set and tuple both keep the tuple's range.
std::unique_ptr<ast::SetExpr> tuple_as_set(Context& cx, TSNode node) {
  auto out = new_set(cx, node, ast::SetExpr::Kind::kLiteral);
  out->from_tuple = true;
  out->tuples.push_back(tuple(cx, node));
  return out;
}

std::unique_ptr<ast::SetExpr> set_operation(Context& cx, TSNode node) {
  const bool minus = cx.text(field(node, "operator")) == "-";
  auto out =
      new_set(cx, node, minus ? ast::SetExpr::Kind::kDifference : ast::SetExpr::Kind::kUnion);
  out->left = set_expr(cx, field(node, "left"));
  out->right = set_expr(cx, field(node, "right"));
  return out;
}

// ------------------------------------------------------------------ formulas

std::unique_ptr<ast::Formula> new_formula(Context& cx, TSNode node, ast::Formula::Kind kind) {
  auto out = std::make_unique<ast::Formula>(cx.make<ast::Formula>(node));
  out->kind = kind;
  return out;
}

/// A comparison operand. Never leaves both alternatives empty (Operand::range() would fail):
/// a missing operand lowers to a value expression without parts.
ast::Operand operand(Context& cx, TSNode parent, std::string_view field_name) {
  const TSNode node = field(parent, field_name);
  ast::Operand out;
  const NodeKind kind = kind_of(node);
  if (is_set_kind(kind)) {
    out.set = set_expr(cx, node);
  } else if (is_value_kind(kind)) {
    out.value = value_expr(cx, node);
  }
  if (!out.set && !out.value) {
    out.value = std::make_unique<ast::ValueExpr>(cx.make_missing<ast::ValueExpr>(parent));
  }
  return out;
}

ast::CompareOp compare_op(std::string_view text) {
  if (text == "!=") return ast::CompareOp::kNe;
  if (text == "<") return ast::CompareOp::kLt;
  if (text == "<=") return ast::CompareOp::kLe;
  if (text == ">") return ast::CompareOp::kGt;
  if (text == ">=") return ast::CompareOp::kGe;
  return ast::CompareOp::kEq;  // `==`, or an operator the parse left out
}

std::unique_ptr<ast::Formula> comparison(Context& cx, TSNode node) {
  auto out = new_formula(cx, node, ast::Formula::Kind::kCompare);
  out->lhs = operand(cx, node, "left");
  out->op = compare_op(cx.text(field(node, "operator")));
  out->rhs = operand(cx, node, "right");
  return out;
}

/// membership, exists and all: a pattern, a source, and for quantifiers an optional `such`.
std::unique_ptr<ast::Formula> pattern_formula(Context& cx, TSNode node, ast::Formula::Kind kind) {
  auto out = new_formula(cx, node, kind);
  out->pattern = tuple_field(cx, node, "pattern");
  out->source = set_expr(cx, field(node, "source"));
  if (kind != ast::Formula::Kind::kMembership) {
    out->left = formula(cx, field(node, "condition"));
  }
  return out;
}

std::unique_ptr<ast::Formula> quantified(Context& cx, TSNode node) {
  const bool all = cx.text(field(node, "quantifier")) == "all";
  return pattern_formula(cx, node, all ? ast::Formula::Kind::kAll : ast::Formula::Kind::kExists);
}

std::unique_ptr<ast::Formula> binary(Context& cx, TSNode node, ast::Formula::Kind kind) {
  auto out = new_formula(cx, node, kind);
  out->left = formula(cx, field(node, "left"));
  out->right = formula(cx, field(node, "right"));
  return out;
}

std::unique_ptr<ast::Formula> negation(Context& cx, TSNode node) {
  auto out = new_formula(cx, node, ast::Formula::Kind::kNot);
  out->left = formula(cx, field(node, "operand"));
  return out;
}

std::unique_ptr<ast::Formula> boolean(Context& cx, TSNode node) {
  const bool is_false = cx.text(node) == "false";
  return new_formula(cx, node, is_false ? ast::Formula::Kind::kFalse : ast::Formula::Kind::kTrue);
}

/// Any formula node except parenthesized_formula (formula() unwraps those).
std::unique_ptr<ast::Formula> unparenthesized(Context& cx, TSNode node) {
  switch (kind_of(node)) {
    case NodeKind::kQuantifiedFormula:
      return quantified(cx, node);
    case NodeKind::kImplication:
      return binary(cx, node, ast::Formula::Kind::kImplies);
    case NodeKind::kDisjunction:
      return binary(cx, node, ast::Formula::Kind::kOr);
    case NodeKind::kConjunction:
      return binary(cx, node, ast::Formula::Kind::kAnd);
    case NodeKind::kNegation:
      return negation(cx, node);
    case NodeKind::kBoolean:
      return boolean(cx, node);
    case NodeKind::kMembership:
      return pattern_formula(cx, node, ast::Formula::Kind::kMembership);
    case NodeKind::kComparison:
      return comparison(cx, node);
    default:
      return nullptr;
  }
}

}  // namespace

// ------------------------------------------------------------------ entry points

std::unique_ptr<ast::ValueExpr> value_expr(Context& cx, TSNode node) {
  if (!is_value_kind(kind_of(node))) {
    return nullptr;
  }
  auto out = std::make_unique<ast::ValueExpr>(cx.make<ast::ValueExpr>(node));
  // Flatten the concatenation tree in order, with an explicit stack: a long `+` chain is a
  // deep left spine, and this walk needs no recursion for it.
  std::vector<TSNode> pending{node};
  while (!pending.empty()) {
    const TSNode current = pending.back();
    pending.pop_back();
    if (kind_of(current) == NodeKind::kConcatenation) {
      pending.push_back(field(current, "right"));
      pending.push_back(field(current, "left"));
    } else if (auto a = atom(cx, current)) {
      out->parts.push_back(std::move(*a));
    }
  }
  return out;
}

ast::Tuple tuple_field(Context& cx, TSNode parent, std::string_view field_name) {
  const TSNode node = field(parent, field_name);
  if (kind_of(node) != NodeKind::kTuple) {
    return cx.make_missing<ast::Tuple>(parent);
  }
  return tuple(cx, node);
}

std::unique_ptr<ast::SetExpr> set_expr(Context& cx, TSNode node) {
  const NodeKind kind = kind_of(node);
  if (!is_set_kind(kind)) {
    return nullptr;
  }
  const DepthGuard guard(cx, node);
  if (!guard) {
    return nullptr;
  }
  switch (kind) {
    case NodeKind::kRelationReference: {
      auto out = new_set(cx, node, ast::SetExpr::Kind::kRelation);
      out->relation = name_field(cx, node, "name");
      return out;
    }
    case NodeKind::kSetLiteral:
      return set_literal(cx, node);
    case NodeKind::kTuple:
      return tuple_as_set(cx, node);
    default:
      return set_operation(cx, node);
  }
}

std::unique_ptr<ast::Formula> formula(Context& cx, TSNode node) {
  const DepthGuard guard(cx, node);
  if (!guard) {
    return nullptr;
  }
  // `((A))` is A with two pairs of parentheses; the formula keeps A's range, so messages
  // point at the formula itself. Unwrapped in a loop: deep parentheses need no recursion.
  uint32_t parentheses = 0;
  while (kind_of(node) == NodeKind::kParenthesizedFormula) {
    ++parentheses;
    node = field(node, "formula");
  }
  auto out = unparenthesized(cx, node);
  if (out) {
    out->parentheses = parentheses;
  }
  return out;
}

}  // namespace yagi::syntax::lowering
