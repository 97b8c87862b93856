// Formulas, sets, values, tuples, lists and domains (spec 3, 6, 7): spaces around binary
// operators and after commas, none inside brackets; parentheses and shorthand exactly as
// written (they are tokens, and every token is printed). A line break the author put at a
// binary operator (`and`, `or`, `implies`, set `+`/`-`, concatenation `+`) is kept, on the
// same side of the operator, at the continuation indentation; set literals and finite domains break
// one element per line when the line is too wide (unit(), relation()) or when they hold a comment.

#include <algorithm>

#include "printer.hpp"

namespace yagi::format {

void Printer::node(TSNode n, Sep sep) {
  const TSSymbol s = ts_node_symbol(n);
  if (ts_node_child_count(n) == 0) {
    w_.token(n, sep);  // a token: keyword, name, variable, string, `_`, ...
    return;
  }
  Nest nest(*this);
  if (s == g_.conjunction || s == g_.disjunction || s == g_.implication || s == g_.set_operation ||
      s == g_.concatenation) {
    binary(n, sep);
  } else if (s == g_.set_literal) {
    set_literal(n, sep);
  } else if (s == g_.tuple || s == g_.argument_list || s == g_.parameter_list) {
    list(children(n), sep);
  } else if (s == g_.parenthesized_formula) {
    const std::vector<Child> kids = children(n);  // `(` formula `)`
    for (size_t i = 0; i < kids.size(); ++i) {
      node(kids[i].node, i == 0 ? sep : Sep::kNone);
    }
  } else {
    // comparison, negation, membership, quantified formula, relation reference, boolean:
    // parts separated by one space.
    sequence(children(n), sep);
  }
}

void Printer::sequence(const std::vector<Child>& kids, Sep sep) {
  for (size_t i = 0; i < kids.size(); ++i) {
    Sep s = Sep::kSpace;
    if (i == 0) {
      s = sep;
    } else if (kids[i].symbol == g_.semicolon || kids[i].symbol == g_.comma) {
      s = Sep::kNone;
    }
    node(kids[i].node, s);
  }
}

void Printer::binary(TSNode n, Sep sep) {
  // Left-associative chains (`a and b and c`, `"x" + $y + "z"`) nest to the left; walking
  // their left spine iteratively keeps long chains off the stack.
  const TSSymbol type = ts_node_symbol(n);
  std::vector<TSNode> spine{n};
  TSNode left = ts_node_child_by_field_id(n, g_.f_left);
  while (type != g_.implication && !ts_node_is_null(left) && ts_node_symbol(left) == type) {
    spine.push_back(left);
    left = ts_node_child_by_field_id(left, g_.f_left);
  }
  std::vector<Child> kids;
  for (auto level = spine.rbegin(); level != spine.rend(); ++level) {
    children(*level, kids);  // left, operator, right
    if (kids.size() != 3) {
      sequence(kids, level == spine.rbegin() ? sep : Sep::kSpace);  // not in a clean tree
      continue;
    }
    if (level == spine.rbegin()) {
      node(kids[0].node, sep);
    }
    const TSNode op = kids[1].node;
    const TSNode right = kids[2].node;
    // The break stays on the side of the operator where the author put it.
    const bool before = author_break(ts_node_end_byte(kids[0].node), ts_node_start_byte(op));
    const bool after = !before && author_break(ts_node_end_byte(op), ts_node_start_byte(right));
    w_.token(op, before ? Sep::kBreak : Sep::kSpace);
    node(right, after ? Sep::kBreak : Sep::kSpace);
  }
}

bool Printer::author_break(uint32_t from, uint32_t to) const {
  const std::string_view text = tree_.text();
  return to > from && text.substr(from, to - from).find('\n') != std::string_view::npos;
}

void Printer::list(const std::vector<Child>& kids, Sep sep) {
  // `(a, b)`, `<a, b>`, `{a, b}`: nothing inside the brackets, a space after each comma.
  for (size_t i = 0; i < kids.size(); ++i) {
    Sep s = Sep::kNone;
    if (i == 0) {
      s = sep;
    } else if (kids[i - 1].symbol == g_.comma) {
      s = Sep::kSpace;
    }
    node(kids[i].node, s);
  }
}

void Printer::broken_list(const std::vector<Child>& kids, Sep sep) {
  // One element per line, one level deeper than the line the opening bracket is on; the
  // closing bracket on its own line, aligned with that line.
  node(kids.front().node, sep);
  const uint32_t outer = w_.line_indent();
  const uint32_t inner = outer + step_;
  const uint32_t saved_indent = w_.indent();
  const uint32_t saved_continuation = w_.continuation();
  w_.set_indent(inner);
  w_.set_continuation(inner + step_);
  for (size_t i = 1; i + 1 < kids.size(); ++i) {
    node(kids[i].node, kids[i].symbol == g_.comma ? Sep::kNone : Sep::kLine);
  }
  w_.set_indent(outer);
  w_.set_continuation(saved_continuation);
  if (kids.size() > 1) {
    w_.token(kids.back().node, Sep::kLine, inner);
  }
  w_.set_indent(saved_indent);
}

void Printer::set_literal(TSNode n, Sep sep) {
  const std::vector<Child> kids = children(n);  // `{`, elements and commas, `}`
  const uint32_t begin = ts_node_start_byte(n);
  const bool has_elements = kids.size() > 2;
  const bool broken = has_elements && (comments_.any_within(begin, ts_node_end_byte(n)) ||
                                       std::find(broken_literals_.begin(), broken_literals_.end(),
                                                 begin) != broken_literals_.end());
  if (broken) {
    broken_list(kids, sep);
    return;
  }
  node(kids.front().node, sep);
  const size_t first_line = w_.line();
  const uint32_t first_column = w_.column();
  const size_t first_byte = w_.text().size();
  for (size_t i = 1; i < kids.size(); ++i) {
    node(kids[i].node, kids[i - 1].symbol == g_.comma ? Sep::kSpace : Sep::kNone);
  }
  if (has_elements && in_unit_) {
    flat_literals_.push_back({begin, first_line, w_.line(), w_.line_indent(), first_column,
                              w_.column(), w_.text().size() - first_byte});
  }
}

void Printer::domain(TSNode n, Sep sep, bool broken) {
  Nest nest(*this);
  const std::vector<Child> kids = children(n);  // `[`, type, `]`
  for (size_t i = 0; i < kids.size(); ++i) {
    const Sep s = i == 0 ? sep : Sep::kNone;
    if (kids[i].symbol == g_.finite_domain) {
      const std::vector<Child> values = children(kids[i].node);
      const bool commented =
          comments_.any_within(ts_node_start_byte(kids[i].node), ts_node_end_byte(kids[i].node));
      if ((broken || commented) && values.size() > 2) {
        broken_list(values, s);
      } else {
        list(values, s);
      }
    } else {
      node(kids[i].node, s);
    }
  }
}

}  // namespace yagi::format
