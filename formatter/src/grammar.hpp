#pragma once

// The node symbols and field ids of the YAGI grammar (tree-sitter-yagi/grammar.js) that the
// formatter dispatches on, looked up once by name. Symbols rather than type strings, because
// the printer asks "what is this node" for every node of the tree.

#include <tree_sitter/api.h>

#include <vector>

namespace yagi::format {

struct Grammar {
  // Named nodes.
  TSSymbol program, include_directive, fluent_declaration, fact_declaration, domain, finite_domain,
      action_declaration, precondition_section, effect_section, signal_section,
      procedure_declaration, exogenous_event_declaration, sense_declaration, parameter_list, block,
      argument_list, if_statement, while_statement, foreach_statement, pick_statement,
      choose_statement, search_statement, empty_statement, implication, disjunction, conjunction,
      parenthesized_formula, set_operation, set_literal, tuple, concatenation, string, comment,
      missing_closer;
  // Anonymous tokens.
  TSSymbol kw_end, kw_external, comma, semicolon;
  // Fields.
  TSFieldId f_condition, f_left;

  static const Grammar& get();
};

/// A child of a node, comments left out.
struct Child {
  TSNode node;
  TSSymbol symbol;
  TSFieldId field;
};

/// The children of `node` in order, without comments. Reads them with a tree cursor: indexing
/// children one by one (ts_node_child) costs time linear in the index.
void children(TSNode node, std::vector<Child>& out);
std::vector<Child> children(TSNode node);

}  // namespace yagi::format
