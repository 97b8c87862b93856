// Statements (spec 5): one per line, blocks indented one level, compound statements as
// header / body / `end keyword` lines, empty statements dropped unless a block has nothing
// else.

#include "printer.hpp"

namespace yagi::format {

void Printer::block(TSNode node, uint32_t indent, Sep first) {
  Nest nest(*this);
  const uint32_t saved = w_.indent();
  w_.set_indent(indent);
  const std::vector<Child> kids = children(node);
  bool only_empty = true;
  for (const Child& kid : kids) {
    only_empty = only_empty && kid.symbol == g_.empty_statement;
  }
  bool printed = false;
  for (const Child& kid : kids) {
    // A block is never empty: of a block of nothing but `;`, one stays.
    if (kid.symbol == g_.empty_statement && (printed || !only_empty)) {
      continue;
    }
    statement(kid.node, printed ? Sep::kBlank : first);
    printed = true;
  }
  w_.set_indent(saved);
}

bool Printer::is_compound(TSSymbol s) const {
  return s == g_.if_statement || s == g_.while_statement || s == g_.foreach_statement ||
         s == g_.pick_statement || s == g_.choose_statement || s == g_.search_statement;
}

void Printer::statement(TSNode node, Sep sep) {
  Nest nest(*this);
  if (is_compound(ts_node_symbol(node))) {
    compound(node, sep);
    return;
  }
  // Calls, assignments, queries, tests, `;`: the first token after `sep`, then one space
  // between the parts, none before `(` of the arguments and before `;`.
  const std::vector<Child> kids = children(node);
  unit(w_.indent() + step_, [&] {
    for (size_t i = 0; i < kids.size(); ++i) {
      Sep s = Sep::kSpace;
      if (i == 0) {
        s = sep;
      } else if (kids[i].symbol == g_.semicolon || kids[i].symbol == g_.argument_list) {
        s = Sep::kNone;
      }
      this->node(kids[i].node, s);
    }
  });
}

void Printer::compound(TSNode node, Sep sep) {
  // `if φ then` / `while φ do` / `foreach t in S do` / `pick t from S such` / `choose` /
  // `search`: the header up to the first block on one line (continuation lines, if the
  // author broke the condition, two levels in, so they stand apart from the body); each block
  // one level in; `else`, `or` and the closer at the statement's indentation.
  const std::vector<Child> kids = children(node);
  const uint32_t indent = w_.indent();
  const uint32_t inner = indent + step_;
  size_t i = 0;
  unit(indent + 2 * step_, [&] {
    for (i = 0; i < kids.size() && kids[i].symbol != g_.block; ++i) {
      this->node(kids[i].node, i == 0 ? sep : Sep::kSpace);
    }
  });
  for (; i < kids.size(); ++i) {
    const TSSymbol s = kids[i].symbol;
    if (s == g_.block) {
      block(kids[i].node, inner, Sep::kLine);
    } else if (s == g_.kw_end || s == g_.missing_closer) {
      closer(kids, i, inner);
      break;
    } else {
      w_.token(kids[i].node, Sep::kLine, inner);  // `else`, `or`
    }
  }
}

}  // namespace yagi::format
