#include "hover.hpp"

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

}  // namespace

json hover(const Analysis& analysis, uint32_t offset, Encoding encoding) {
  const std::optional<OccurrenceAt> at = occurrence_at(analysis, offset);
  if (!at) return nullptr;
  return json{
      {"contents", {{"kind", "markdown"}, {"value", hover_text(analysis.model, *at->symbol)}}},
      {"range", to_range(analysis.source(), at->range.bytes, encoding)}};
}

}  // namespace yagi::lsp
