#include "hover.hpp"

#include <variant>

#include "lookup.hpp"
#include "yagi/ast/domain.hpp"

namespace yagi::lsp {
namespace {

// Hovers have room for more of a domain than one-line messages.
constexpr size_t kHoverDomainValues = 12;

std::string parameter_list(const std::vector<ast::Variable>& parameters) {
  std::string out = "(";
  for (size_t i = 0; i < parameters.size(); ++i) {
    if (i > 0) out += ", ";
    out += "$" + parameters[i].name;
  }
  return out + ")";
}

std::string code_block(const std::string& code) { return "```yagi\n" + code + "\n```"; }

std::string source_text(const Analysis& analysis, const SourceRange& range) {
  const std::string& text = analysis.source().text;
  if (range.bytes.end > text.size() || range.bytes.begin > range.bytes.end) return "";
  return text.substr(range.bytes.begin, range.bytes.end - range.bytes.begin);
}

std::string with_doc(std::string text, const std::string& doc) {
  if (!doc.empty()) text += "\n\n" + doc;
  return text;
}

std::string relation_hover(const ast::RelationDecl& decl) {
  std::string signature = std::string(decl.is_fact ? "fact " : "fluent ") + decl.name.text;
  for (const ast::Domain& column : decl.columns)
    signature += "[" + ast::domain_text(column, kHoverDomainValues) + "]";
  std::string text = code_block(signature);
  for (size_t i = 0; i < decl.columns.size(); ++i) {
    const ast::Domain& column = decl.columns[i];
    text += "\n\n";
    text += "column " + std::to_string(i + 1) + ": " +
            (column.is_string ? std::string("any string")
                              : std::to_string(column.values.size()) + " values");
  }
  return with_doc(text, decl.doc);
}

const char* variable_kind(sema::SymbolKind kind) {
  switch (kind) {
    case sema::SymbolKind::kParameter:
      return "parameter";
    case sema::SymbolKind::kExternal:
      return "external variable";
    case sema::SymbolKind::kLocal:
      return "local variable";
    case sema::SymbolKind::kGlobal:
      return "global variable";
    case sema::SymbolKind::kBinder:
      return "bound variable";
    default:
      return "variable";
  }
}

std::string hover_text(const sema::SemanticModel& model, const sema::Symbol& symbol) {
  switch (symbol.kind) {
    case sema::SymbolKind::kFluent:
    case sema::SymbolKind::kFact:
      if (const ast::RelationDecl* decl = model.relation(symbol.name)) return relation_hover(*decl);
      break;
    case sema::SymbolKind::kAction:
      if (const ast::ActionDecl* decl = model.action(symbol.name)) {
        std::string signature = "action " + decl->name.text + parameter_list(decl->parameters);
        if (decl->has_external) signature += " external " + parameter_list(decl->externals);
        return with_doc(code_block(signature), decl->doc);
      }
      break;
    case sema::SymbolKind::kProcedure:
      if (const ast::ProcDecl* decl = model.procedure(symbol.name)) {
        return with_doc(code_block("proc " + decl->name.text + parameter_list(decl->parameters)),
                        decl->doc);
      }
      break;
    case sema::SymbolKind::kEvent:
      if (const ast::EventDecl* decl = model.event(symbol.name)) {
        return with_doc(
            code_block("exogenous-event " + decl->name.text + parameter_list(decl->parameters)),
            decl->doc);
      }
      break;
    default:
      return code_block("$" + symbol.name) + "\n\n" + variable_kind(symbol.kind);
  }
  return code_block(symbol.name);
}

// ------------------------------------------------------------------ values

std::string cell(const std::string& value) {
  std::string out = "\"";
  for (char c : value) {
    if (c == '|') {
      out += "\\|";
    } else if (c == '\n') {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string relation_value(const StateLookup& state, const ast::RelationDecl& decl) {
  std::string text = "\n\n---\n\n";
  if (!state.view) return text + "*Value unavailable: " + state.unavailable + ".*";
  const StateView& view = *state.view;
  text += "**Value.** " + view.description + "\n\n";
  const std::optional<runtime::RelationIndex> index = view.inspector->relation(decl.name.text);
  if (!index) return text + "*not in this state*";
  const runtime::TupleSet& tuples = view.snapshot.state.relation(*index);
  if (decl.columns.empty()) {
    return text + (tuples.empty() ? "`false` (`{}`)" : "`true` (`{<>}`)");
  }
  if (tuples.empty()) return text + "empty (`{}`)";
  return text + value_table(tuples, decl.columns.size());
}

// ------------------------------------------------------------------ conditions

struct Condition {
  const ast::Formula* formula = nullptr;
  const char* what = "";
};

void conditions_in(const ast::Block& block, std::vector<Condition>& out);

void conditions_in(const ast::Statement& s, std::vector<Condition>& out) {
  using K = ast::Statement::Kind;
  if (s.condition) {
    out.push_back({s.condition.get(), s.kind == K::kIf      ? "`if` condition"
                                      : s.kind == K::kWhile ? "`while` condition"
                                                            : "test"});
  }
  conditions_in(s.body, out);
  if (s.else_body) conditions_in(*s.else_body, out);
  for (const ast::Block& branch : s.branches) conditions_in(branch, out);
}

void conditions_in(const ast::Block& block, std::vector<Condition>& out) {
  for (const ast::Statement& s : block.statements) conditions_in(s, out);
}

/// The condition (of an if, while, test, or a precondition) covering `offset`, innermost;
/// formula null when there is none.
Condition condition_at(const Analysis& analysis, uint32_t offset) {
  std::vector<Condition> all;
  for (const ast::Item* item : analysis.program.items) {
    std::visit(
        [&](const auto& node) {
          using T = std::decay_t<decltype(node)>;
          if constexpr (std::is_same_v<T, ast::Statement>) {
            conditions_in(node, all);
          } else if constexpr (std::is_same_v<T, ast::ActionDecl>) {
            if (node.precondition) all.push_back({node.precondition.get(), "precondition"});
            if (node.effect) conditions_in(*node.effect, all);
          } else if constexpr (std::is_same_v<T, ast::ProcDecl> ||
                               std::is_same_v<T, ast::EventDecl>) {
            conditions_in(node.body, all);
          }
        },
        item->node);
  }
  Condition best;
  for (const Condition& c : all) {
    const SourceRange& r = c.formula->range;
    if (r.file != analysis.file || offset < r.bytes.begin || offset > r.bytes.end) continue;
    if (best.formula != nullptr &&
        best.formula->range.bytes.end - best.formula->range.bytes.begin <=
            r.bytes.end - r.bytes.begin) {
      continue;
    }
    best = c;
  }
  return best;
}

std::string variables_text(const std::vector<std::string>& names) {
  std::string out;
  for (size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? " and " : ", ";
    out += "`$" + names[i] + "`";
  }
  return out;
}

std::string condition_value(const Analysis& analysis, const StateLookup& state,
                            const Condition& condition) {
  std::string text = std::string("**Value of this ") + condition.what + ".** ";
  if (!state.view) return text + "*Unavailable: " + state.unavailable + ".*";
  const std::vector<std::string> enclosing =
      runtime::enclosing_variables(analysis.model, *condition.formula);
  if (!enclosing.empty()) {
    return text + "*Not evaluated: it uses " + variables_text(enclosing) + ", bound by " +
           (enclosing.size() == 1 ? "an enclosing construct" : "enclosing constructs") +
           "; the value is known only when the program runs there.*";
  }
  const StateView& view = *state.view;
  try {
    const runtime::FormulaValue value =
        view.inspector->formula(view.snapshot, *condition.formula, 10);
    text += value.value ? "`true`" : "`false`";
    text += " in the " +
            std::string(view.kind == StateView::Kind::kInitial ? "initial state"
                                                               : "final state of the last run") +
            ".";
    if (!value.witnesses.empty()) {
      text += " Witnesses:";
      for (const runtime::Witness& witness : value.witnesses) {
        text += "\n- ";
        for (size_t i = 0; i < witness.size(); ++i) {
          if (i > 0) text += ", ";
          text += "`" + witness[i].first + " = \"" + witness[i].second + "\"`";
        }
      }
      if (value.more_witnesses) text += "\n- …";
    }
    return text;
  } catch (const runtime::EvaluationError& error) {
    return text + "*Cannot be evaluated: " + std::string(error.what()) + ".*";
  }
}

}  // namespace

std::string value_table(const runtime::TupleSet& tuples, size_t arity, size_t max_rows) {
  std::string header = "|";
  std::string rule = "|";
  for (size_t i = 0; i < arity; ++i) {
    header += " " + std::to_string(i + 1) + " |";
    rule += "---|";
  }
  std::string text = header + "\n" + rule + "\n";
  size_t rows = 0;
  for (const runtime::Tuple& tuple : tuples) {
    if (rows == max_rows) break;
    text += "|";
    for (const runtime::Value& value : tuple) text += " " + cell(value) + " |";
    text += "\n";
    ++rows;
  }
  if (tuples.size() > rows) {
    text += "\n… and " + std::to_string(tuples.size() - rows) + " more";
  } else {
    text += "\n" + std::to_string(tuples.size()) + " tuple" + (tuples.size() == 1 ? "" : "s");
  }
  return text;
}

json hover(const Analysis& analysis, uint32_t offset, Encoding encoding, const StateLookup* state) {
  const std::optional<OccurrenceAt> at = occurrence_at(analysis, offset);
  const Condition condition = state != nullptr ? condition_at(analysis, offset) : Condition{};
  if (!at && condition.formula == nullptr) return nullptr;
  std::string text;
  ByteRange range;
  if (at) {
    text = hover_text(analysis.model, *at->symbol);
    range = at->range.bytes;
    const sema::SymbolKind kind = at->symbol->kind;
    if (state != nullptr &&
        (kind == sema::SymbolKind::kFluent || kind == sema::SymbolKind::kFact)) {
      if (const ast::RelationDecl* decl = analysis.model.relation(at->symbol->name)) {
        text += relation_value(*state, *decl);
      }
    }
  } else {
    text = code_block(source_text(analysis, condition.formula->range));
    range = condition.formula->range.bytes;
  }
  if (condition.formula != nullptr) {
    text += "\n\n---\n\n" + condition_value(analysis, *state, condition);
  }
  return json{{"contents", {{"kind", "markdown"}, {"value", text}}},
              {"range", to_range(analysis.source(), range, encoding)}};
}

}  // namespace yagi::lsp
