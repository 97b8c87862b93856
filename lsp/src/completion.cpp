#include "completion.hpp"

#include <set>
#include <string_view>

#include "lookup.hpp"
#include "tuple_context.hpp"
#include "yagi/ast/domain.hpp"
#include "yagi/syntax/keywords.hpp"

namespace yagi::lsp {
namespace {

// LSP CompletionItemKind values.
constexpr int kFunction = 3;
constexpr int kValue = 12;
constexpr int kVariable = 6;
constexpr int kKeyword = 14;
constexpr int kConstant = 21;
constexpr int kSnippetFormat = 2;

std::string snippet(const std::string& name, const std::vector<ast::Variable>& parameters) {
  std::string out = name + "(";
  for (size_t i = 0; i < parameters.size(); ++i) {
    if (i > 0) out += ", ";
    out += "${" + std::to_string(i + 1) + ":\\$" + parameters[i].name + "}";
  }
  return out + ")";
}

std::string signature(const std::string& name, const std::vector<ast::Variable>& parameters) {
  std::string out = name + "(";
  for (size_t i = 0; i < parameters.size(); ++i) {
    if (i > 0) out += ", ";
    out += "$" + parameters[i].name;
  }
  return out + ")";
}

/// The range of the top-level item of the document containing `offset`, if any.
std::optional<ByteRange> enclosing_item(const Analysis& analysis, uint32_t offset) {
  if (analysis.file >= analysis.program.files.size()) return std::nullopt;
  for (const ast::Item& item : analysis.program.files[analysis.file].items) {
    const ByteRange r = item_range(item).bytes;
    if (r.begin <= offset && offset <= r.end) return r;
  }
  return std::nullopt;
}

/// The domain values of the tuple column at the cursor, or nullopt when the cursor is not in
/// a tuple of a relation with a finite domain there.
std::optional<json> domain_values(const Analysis& analysis, uint32_t offset, Encoding encoding) {
  const std::optional<TupleColumn> at = tuple_column_at(analysis, offset);
  if (!at) return std::nullopt;
  const ast::RelationDecl* relation = analysis.model.relation(at->relation->text);
  if (relation == nullptr || at->column >= relation->columns.size()) return std::nullopt;
  const ast::Domain& domain = relation->columns[at->column];
  if (domain.is_string) return std::nullopt;
  const ByteRange replaced = at->element ? at->element->range.bytes : ByteRange{offset, offset};
  const json range = to_range(analysis.source(), replaced, encoding);
  const std::string detail =
      "column " + std::to_string(at->column + 1) + " of " + relation->name.text;
  json items = json::array();
  for (const ast::DomainValue& v : domain.values) {
    const std::string quoted = "\"" + v.text + "\"";
    items.push_back({{"label", quoted},
                     {"kind", kValue},
                     {"detail", detail},
                     {"filterText", quoted},
                     {"textEdit", {{"range", range}, {"newText", quoted}}}});
  }
  return json{{"isIncomplete", false}, {"items", items}};
}

}  // namespace

json completion(const Analysis& analysis, uint32_t offset, Encoding encoding) {
  if (std::optional<json> values = domain_values(analysis, offset, encoding)) return *values;
  json items = json::array();
  for (std::string_view k : syntax::keywords()) {
    if (k == "sense") continue;  // parsed for old files, never offered: it is unsupported
    items.push_back({{"label", std::string(k)}, {"kind", kKeyword}});
  }
  const sema::SemanticModel& model = analysis.model;
  std::set<std::string> seen;
  const std::optional<ByteRange> item = enclosing_item(analysis, offset);
  for (const sema::Symbol& s : model.symbols()) {
    const bool variable = sema::is_variable_kind(s.kind);
    if (variable) {
      const bool visible =
          s.range.file == analysis.file &&
          (s.kind == sema::SymbolKind::kGlobal ||
           (item && item->begin <= s.range.bytes.begin && s.range.bytes.end <= item->end));
      if (!visible) continue;
    }
    const bool relation = s.kind == sema::SymbolKind::kFluent || s.kind == sema::SymbolKind::kFact;
    if (!seen.insert((variable ? "$" : relation ? "r:" : "c:") + s.name).second) continue;
    switch (s.kind) {
      case sema::SymbolKind::kFluent:
      case sema::SymbolKind::kFact:
        if (const ast::RelationDecl* r = model.relation(s.name)) {
          std::string detail = (r->is_fact ? "fact " : "fluent ") + s.name;
          for (const ast::Domain& d : r->columns) detail += "[" + ast::domain_text(d, 4) + "]";
          items.push_back({{"label", s.name},
                           {"kind", r->is_fact ? kConstant : kVariable},
                           {"detail", detail},
                           {"documentation", r->doc}});
        }
        break;
      case sema::SymbolKind::kAction:
        if (const ast::ActionDecl* a = model.action(s.name)) {
          items.push_back({{"label", s.name},
                           {"kind", kFunction},
                           {"detail", "action " + signature(s.name, a->parameters)},
                           {"documentation", a->doc},
                           {"insertText", snippet(s.name, a->parameters)},
                           {"insertTextFormat", kSnippetFormat}});
        }
        break;
      case sema::SymbolKind::kProcedure:
        if (const ast::ProcDecl* p = model.procedure(s.name)) {
          items.push_back({{"label", s.name},
                           {"kind", kFunction},
                           {"detail", "proc " + signature(s.name, p->parameters)},
                           {"documentation", p->doc},
                           {"insertText", snippet(s.name, p->parameters)},
                           {"insertTextFormat", kSnippetFormat}});
        }
        break;
      case sema::SymbolKind::kEvent:
        break;
      default:
        items.push_back({{"label", "$" + s.name}, {"kind", kVariable}, {"detail", "variable"}});
        break;
    }
  }
  return json{{"isIncomplete", false}, {"items", items}};
}

}  // namespace yagi::lsp
