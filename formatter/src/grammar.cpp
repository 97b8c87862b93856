#include "grammar.hpp"

#include <tree_sitter_yagi/yagi.h>

#include <cstring>
#include <stdexcept>
#include <string>

namespace yagi::format {

namespace {

TSSymbol symbol(const TSLanguage* language, const char* name, bool named) {
  const TSSymbol found =
      ts_language_symbol_for_name(language, name, static_cast<uint32_t>(std::strlen(name)), named);
  if (found == 0) {
    // The grammar and the formatter disagree; every formatted file would be wrong.
    throw std::logic_error(std::string("the YAGI grammar has no node type `") + name + "`");
  }
  return found;
}

TSFieldId field(const TSLanguage* language, const char* name) {
  const TSFieldId found =
      ts_language_field_id_for_name(language, name, static_cast<uint32_t>(std::strlen(name)));
  if (found == 0) {
    throw std::logic_error(std::string("the YAGI grammar has no field `") + name + "`");
  }
  return found;
}

Grammar load() {
  const TSLanguage* l = tree_sitter_yagi();
  Grammar g{};
  g.program = symbol(l, "program", true);
  g.include_directive = symbol(l, "include_directive", true);
  g.fluent_declaration = symbol(l, "fluent_declaration", true);
  g.fact_declaration = symbol(l, "fact_declaration", true);
  g.domain = symbol(l, "domain", true);
  g.finite_domain = symbol(l, "finite_domain", true);
  g.action_declaration = symbol(l, "action_declaration", true);
  g.precondition_section = symbol(l, "precondition_section", true);
  g.effect_section = symbol(l, "effect_section", true);
  g.signal_section = symbol(l, "signal_section", true);
  g.procedure_declaration = symbol(l, "procedure_declaration", true);
  g.exogenous_event_declaration = symbol(l, "exogenous_event_declaration", true);
  g.sense_declaration = symbol(l, "sense_declaration", true);
  g.parameter_list = symbol(l, "parameter_list", true);
  g.block = symbol(l, "block", true);
  g.argument_list = symbol(l, "argument_list", true);
  g.if_statement = symbol(l, "if_statement", true);
  g.while_statement = symbol(l, "while_statement", true);
  g.foreach_statement = symbol(l, "foreach_statement", true);
  g.pick_statement = symbol(l, "pick_statement", true);
  g.choose_statement = symbol(l, "choose_statement", true);
  g.search_statement = symbol(l, "search_statement", true);
  g.empty_statement = symbol(l, "empty_statement", true);
  g.implication = symbol(l, "implication", true);
  g.disjunction = symbol(l, "disjunction", true);
  g.conjunction = symbol(l, "conjunction", true);
  g.parenthesized_formula = symbol(l, "parenthesized_formula", true);
  g.set_operation = symbol(l, "set_operation", true);
  g.set_literal = symbol(l, "set_literal", true);
  g.tuple = symbol(l, "tuple", true);
  g.concatenation = symbol(l, "concatenation", true);
  g.string = symbol(l, "string", true);
  g.comment = symbol(l, "comment", true);
  g.missing_closer = symbol(l, "missing_closer", true);
  g.kw_end = symbol(l, "end", false);
  g.kw_external = symbol(l, "external", false);
  g.comma = symbol(l, ",", false);
  g.semicolon = symbol(l, ";", false);
  g.f_condition = field(l, "condition");
  g.f_left = field(l, "left");
  return g;
}

}  // namespace

const Grammar& Grammar::get() {
  static const Grammar grammar = load();
  return grammar;
}

void children(TSNode node, std::vector<Child>& out) {
  out.clear();
  // Comments are the grammar's only extras that are nodes. Not ts_node_is_extra(): error
  // recovery marks some ERROR nodes as extras too, and those must not get lost.
  const TSSymbol comment = Grammar::get().comment;
  TSTreeCursor cursor = ts_tree_cursor_new(node);
  if (ts_tree_cursor_goto_first_child(&cursor)) {
    do {
      const TSNode child = ts_tree_cursor_current_node(&cursor);
      if (ts_node_symbol(child) != comment) {
        out.push_back({child, ts_node_symbol(child), ts_tree_cursor_current_field_id(&cursor)});
      }
    } while (ts_tree_cursor_goto_next_sibling(&cursor));
  }
  ts_tree_cursor_delete(&cursor);
}

std::vector<Child> children(TSNode node) {
  std::vector<Child> out;
  children(node, out);
  return out;
}

}  // namespace yagi::format
