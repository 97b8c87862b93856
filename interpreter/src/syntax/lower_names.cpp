// Lowering of the leaves that name things: identifiers, variables, parameter lists.

#include "lower_context.hpp"

namespace yagi::syntax::lowering {

ast::Name name_field(Context& cx, TSNode parent, std::string_view field_name) {
  const TSNode node = field(parent, field_name);
  if (ts_node_is_null(node)) {
    return cx.make_missing<ast::Name>(parent);
  }
  auto name = cx.make<ast::Name>(node);
  name.text = cx.text(node);
  return name;
}

ast::Variable variable(Context& cx, TSNode node) {
  auto var = cx.make<ast::Variable>(node);
  var.name = variable_name(cx.text(node));
  return var;
}

std::vector<ast::Variable> parameters(Context& cx, TSNode parameter_list) {
  std::vector<ast::Variable> out;
  for_each_field(parameter_list, "parameter", [&](TSNode node) {
    if (kind_of(node) == NodeKind::kVariable) {
      out.push_back(variable(cx, node));
    }
  });
  return out;
}

}  // namespace yagi::syntax::lowering
