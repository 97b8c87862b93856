// The printer's top level: the program, declarations, action sections, closers, and the
// line-width machinery shared by every statement (unit()).

#include "printer.hpp"

#include <algorithm>

namespace yagi::format {

Printer::Printer(const syntax::SyntaxTree& tree, const CommentTable& comments, Writer& writer,
                 const FormatOptions& options, std::vector<ByteRange> errors)
    : g_(Grammar::get()),
      tree_(tree),
      comments_(comments),
      w_(writer),
      step_(options.indent),
      width_(options.line_width),
      tolerate_(options.tolerate_errors),
      errors_(std::move(errors)) {}

bool Printer::broken(TSNode item) const {
  if (!is_clean(tree_, item)) {
    return true;
  }
  // What only the syntax diagnostics see (an absent block, a missing operand): any error
  // inside the item, or touching it.
  const uint32_t begin = ts_node_start_byte(item);
  const uint32_t end = ts_node_end_byte(item);
  return std::any_of(errors_.begin(), errors_.end(), [&](const ByteRange& error) {
    return error.begin <= end && error.end >= begin;
  });
}

void Printer::program() {
  const TSNode root = tree_.root();
  if (ts_node_symbol(root) != g_.program) {
    // Nothing parsed at all (tolerate mode only).
    w_.verbatim(ts_node_start_byte(root), ts_node_end_byte(root), Sep::kBlank);
    w_.finish();
    return;
  }
  const std::vector<Child> kids = children(root);
  for (size_t i = 0; i < kids.size(); ++i) {
    if (tolerate_ && broken(kids[i].node)) {
      // A run of broken items, with the `;` that error recovery parsed after them, is copied
      // as one piece: where one ends and the next begins is the parser's guess, not the
      // author's layout.
      size_t last = i;
      while (last + 1 < kids.size() &&
             (broken(kids[last + 1].node) || kids[last + 1].symbol == g_.empty_statement)) {
        ++last;
      }
      w_.verbatim(ts_node_start_byte(kids[i].node), ts_node_end_byte(kids[last].node), Sep::kBlank);
      i = last;
    } else if (kids[i].symbol != g_.empty_statement) {
      item(kids[i].node, Sep::kBlank);
    }
    // A stray `;` between items is dropped (its comments stay).
  }
  w_.finish();
}

void Printer::item(TSNode node, Sep sep) {
  const TSSymbol s = ts_node_symbol(node);
  w_.set_indent(0);
  if (s == g_.include_directive) {
    include(node, sep);
  } else if (s == g_.fluent_declaration || s == g_.fact_declaration) {
    relation(node, sep);
  } else if (s == g_.action_declaration) {
    action(node, sep);
  } else if (s == g_.procedure_declaration || s == g_.exogenous_event_declaration) {
    callable(node, sep);
  } else if (s == g_.sense_declaration) {
    sense(node, sep);
  } else {
    statement(node, sep);
  }
}

// ------------------------------------------------------------------ line width

bool Printer::fits(const Writer::State& from) const {
  return w_.first_line_over(from, width_) == Writer::npos;
}

// ------------------------------------------------------------------ declarations

void Printer::include(TSNode node, Sep sep) {
  unit(w_.indent() + step_, [&] { sequence(children(node), sep); });
}

void Printer::relation(TSNode node, Sep sep) {
  // `fluent name[D1][D2]...;`: the domains fill the line; one that does not fit goes to a
  // continuation line, and one that does not fit there either is broken one value per line.
  const std::vector<Child> kids = children(node);
  const uint32_t saved = w_.continuation();
  w_.set_continuation(w_.indent() + step_);
  size_t domains = 0;
  for (const Child& kid : kids) {
    domains += kid.symbol == g_.domain ? 1 : 0;
  }
  size_t seen = 0;
  for (size_t i = 0; i < kids.size(); ++i) {
    const Child& kid = kids[i];
    if (kid.symbol != g_.domain) {
      if (seen == domains && kid.symbol == g_.semicolon && domains > 0) {
        continue;  // printed with the last domain, so that it counts for its width
      }
      w_.token(kid.node, i == 0 ? sep : (kid.symbol == g_.semicolon ? Sep::kNone : Sep::kSpace));
      continue;
    }
    const bool last = ++seen == domains;
    const auto render = [&](Sep s, bool broken) {
      domain(kid.node, s, broken);
      if (last && i + 1 < kids.size()) {
        w_.token(kids[i + 1].node, Sep::kNone);  // the `;`
      }
    };
    const Writer::State start = w_.checkpoint();
    const bool commented =
        comments_.any_within(ts_node_start_byte(kid.node), ts_node_end_byte(kid.node));
    if (!commented) {
      render(Sep::kNone, false);
      if (fits(start)) continue;
      w_.rollback(start);
      if (seen > 1) {
        render(Sep::kBreak, false);
        if (fits(start)) continue;
        w_.rollback(start);
      }
    }
    render(seen > 1 ? Sep::kBreak : Sep::kNone, true);
  }
  w_.set_continuation(saved);
}

void Printer::action(TSNode node, Sep sep) {
  const std::vector<Child> kids = children(node);
  const uint32_t indent = w_.indent();
  size_t first_section = 0;
  while (first_section < kids.size() && kids[first_section].symbol != g_.precondition_section &&
         kids[first_section].symbol != g_.effect_section &&
         kids[first_section].symbol != g_.signal_section &&
         kids[first_section].symbol != g_.kw_end &&
         kids[first_section].symbol != g_.missing_closer) {
    ++first_section;
  }
  // `action name($a) external ($b)`
  unit(indent + 2 * step_, [&] {
    for (size_t i = 0; i < first_section; ++i) {
      const Child& kid = kids[i];
      Sep s = Sep::kSpace;
      if (i == 0) {
        s = sep;
      } else if (kid.symbol == g_.parameter_list && kids[i - 1].symbol != g_.kw_external) {
        s = Sep::kNone;  // `name(`, but `external (`
      }
      this->node(kid.node, s);
    }
  });
  uint32_t block_indent = kNoBlock;  // after `effect:`, the indentation of its statements
  bool first = true;
  for (size_t i = first_section; i < kids.size(); ++i) {
    const TSSymbol s = kids[i].symbol;
    if (s == g_.kw_end || s == g_.missing_closer) {
      closer(kids, i, block_indent);
      break;
    }
    section(kids[i].node, first ? Sep::kLine : Sep::kBlank, block_indent);
    block_indent = s == g_.effect_section ? indent + step_ : kNoBlock;
    first = false;
  }
}

void Printer::section(TSNode node, Sep sep, uint32_t block_indent) {
  const std::vector<Child> kids = children(node);  // label, `:`, content...
  const uint32_t indent = w_.indent();
  if (kids.size() < 3) {
    return;  // cannot happen in a clean tree
  }
  if (ts_node_symbol(node) == g_.effect_section) {
    if (effect_inline(node, sep, block_indent)) {
      return;
    }
    w_.pair(kids[0].node, sep, kids[1].node, false, block_indent);
    block(kids[2].node, indent + step_, Sep::kLine);
    return;
  }
  // `precondition: formula;` and `signal: value;` on the label's line.
  unit(indent + step_, [&] {
    w_.pair(kids[0].node, sep, kids[1].node, false, block_indent);
    for (size_t i = 2; i < kids.size(); ++i) {
      this->node(kids[i].node, kids[i].symbol == g_.semicolon ? Sep::kNone : Sep::kSpace);
    }
  });
}

bool Printer::effect_inline(TSNode node, Sep sep, uint32_t block_indent) {
  // `effect: f += <"a">;` stays on one line when the author wrote one simple statement on
  // the label's line, nothing but spaces between, and it fits.
  const std::vector<Child> kids = children(node);
  const std::vector<Child> statements = children(kids[2].node);
  const Child* only = nullptr;
  for (const Child& s : statements) {
    if (s.symbol == g_.empty_statement && only != nullptr) {
      continue;
    }
    if (only != nullptr && only->symbol != g_.empty_statement) {
      return false;  // two statements
    }
    only = &s;
  }
  if (only == nullptr || is_compound(only->symbol)) {
    return false;
  }
  const uint32_t colon_end = ts_node_end_byte(kids[1].node);
  const uint32_t statement_begin = ts_node_start_byte(only->node);
  const std::string_view between =
      std::string_view(tree_.text()).substr(colon_end, statement_begin - colon_end);
  if (between.find_first_not_of(" \t") != std::string_view::npos) {
    return false;  // a line break or a comment
  }
  const Writer::State start = w_.checkpoint();
  w_.pair(kids[0].node, sep, kids[1].node, false, block_indent);
  const size_t line = w_.line();
  block(kids[2].node, w_.indent() + step_, Sep::kSpace);
  if (w_.line() == line && fits(start)) {
    return true;
  }
  w_.rollback(start);
  return false;
}

void Printer::callable(TSNode node, Sep sep) {
  // `proc name($a)` / `exogenous-event name($a)`, the body, the closer.
  const std::vector<Child> kids = children(node);
  const uint32_t indent = w_.indent();
  size_t i = 0;
  unit(indent + 2 * step_, [&] {
    for (i = 0; i < kids.size() && kids[i].symbol != g_.block; ++i) {
      this->node(kids[i].node,
                 i == 0 ? sep : (kids[i].symbol == g_.parameter_list ? Sep::kNone : Sep::kSpace));
    }
  });
  for (; i < kids.size(); ++i) {
    if (kids[i].symbol == g_.block) {
      block(kids[i].node, indent + step_, Sep::kLine);
    } else {
      closer(kids, i, indent + step_);
      break;
    }
  }
}

void Printer::sense(TSNode node, Sep sep) {
  // `sense name($a) external ($b)`, the formula indented on its own line, the closer.
  const std::vector<Child> kids = children(node);
  const uint32_t indent = w_.indent();
  size_t i = 0;
  unit(indent + 2 * step_, [&] {
    for (i = 0; i < kids.size() && kids[i].field != g_.f_condition; ++i) {
      Sep s = Sep::kSpace;
      if (i == 0) {
        s = sep;
      } else if (kids[i].symbol == g_.parameter_list && kids[i - 1].symbol != g_.kw_external) {
        s = Sep::kNone;
      }
      this->node(kids[i].node, s);
    }
  });
  for (; i < kids.size(); ++i) {
    if (kids[i].field == g_.f_condition) {
      const uint32_t saved = w_.indent();
      w_.set_indent(indent + step_);
      unit(indent + 2 * step_, [&] { this->node(kids[i].node, Sep::kLine); });
      w_.set_indent(saved);
    } else {
      closer(kids, i, indent + step_);
      break;
    }
  }
}

void Printer::closer(const std::vector<Child>& kids, size_t at, uint32_t block_indent) {
  if (kids[at].symbol == g_.kw_end && at + 1 < kids.size()) {
    w_.pair(kids[at].node, Sep::kLine, kids[at + 1].node, true, block_indent);
  }
  // A missing_closer has no text; the tree is not clean and is never printed this way.
}

// ------------------------------------------------------------------ cleanliness

bool is_clean(const syntax::SyntaxTree& tree, TSNode node) {
  if (ts_node_has_error(node) || syntax::is_error(node)) {
    return false;
  }
  const Grammar& g = Grammar::get();
  const std::string_view text = tree.text();
  TSTreeCursor cursor = ts_tree_cursor_new(node);
  bool clean = true;
  bool more = true;
  while (more && clean) {
    const TSNode current = ts_tree_cursor_current_node(&cursor);
    const TSSymbol s = ts_node_symbol(current);
    if (s == g.missing_closer) {
      clean = false;
    } else if (s == g.string) {
      const uint32_t begin = ts_node_start_byte(current);
      const uint32_t end = ts_node_end_byte(current);
      clean = end - begin >= 2 && text[end - 1] == '"';
    }
    if (ts_tree_cursor_goto_first_child(&cursor)) {
      continue;
    }
    while (!ts_tree_cursor_goto_next_sibling(&cursor)) {
      if (!ts_tree_cursor_goto_parent(&cursor)) {
        more = false;
        break;
      }
    }
  }
  ts_tree_cursor_delete(&cursor);
  return clean;
}

}  // namespace yagi::format
