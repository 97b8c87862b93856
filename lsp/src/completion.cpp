#include "completion.hpp"

#include <algorithm>
#include <cctype>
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

/// The item for an action or procedure: its signature, and a snippet with a placeholder per
/// parameter.
json callable_item(const std::string& keyword, const std::string& name,
                   const std::vector<ast::Variable>& parameters, const std::string& doc) {
  return json{{"label", name},
              {"kind", kFunction},
              {"detail", keyword + " " + signature(name, parameters)},
              {"documentation", doc},
              {"insertText", snippet(name, parameters)},
              {"insertTextFormat", kSnippetFormat}};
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

// More candidates than this are cut (the best-ranked kept) and the list marked incomplete, so
// the client asks again as the word grows: a 10,000-line program has thousands of names.
constexpr size_t kMaxItems = 200;

/// The part of the word before the cursor (`$` included), which the candidates must match.
std::string_view typed_prefix(std::string_view text, uint32_t offset) {
  uint32_t begin = std::min<uint32_t>(offset, static_cast<uint32_t>(text.size()));
  const auto word = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '$';
  };
  while (begin > 0 && word(text[begin - 1])) --begin;
  return text.substr(begin, offset - begin);
}

/// Whether the characters of `typed` appear in `label` in order, ignoring case (how editors
/// filter completion lists; `$` is ignored so `$w` and `w` both find `$who`).
bool matches_typed(std::string_view label, std::string_view typed) {
  size_t at = 0;
  for (char c : typed) {
    if (c == '$') continue;
    const auto lower = [](char x) { return std::tolower(static_cast<unsigned char>(x)); };
    while (at < label.size() && lower(label[at]) != lower(c)) ++at;
    if (at == label.size()) return false;
    ++at;
  }
  return true;
}

}  // namespace

json completion(const Analysis& analysis, uint32_t offset, Encoding encoding) {
  if (std::optional<json> values = domain_values(analysis, offset, encoding)) return *values;
  const std::string_view typed = typed_prefix(analysis.source().text, offset);
  // Candidates by rank (variables in scope, then declarations, then keywords), each built only
  // if it matches what is typed.
  std::vector<json> ranked[3];
  size_t matched = 0;
  auto offer = [&](int rank, const std::string& label, auto build) {
    if (!matches_typed(label, typed)) return;
    ++matched;
    if (ranked[0].size() + ranked[1].size() + ranked[2].size() < kMaxItems) {
      ranked[rank].push_back(build());
    }
  };
  for (std::string_view k : syntax::keywords()) {
    if (k == "sense") continue;  // parsed for old files, never offered: it is unsupported
    offer(2, std::string(k), [&] { return json{{"label", std::string(k)}, {"kind", kKeyword}}; });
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
          offer(1, s.name, [&] {
            std::string detail = (r->is_fact ? "fact " : "fluent ") + s.name;
            for (const ast::Domain& d : r->columns) detail += "[" + ast::domain_text(d, 4) + "]";
            return json{{"label", s.name},
                        {"kind", r->is_fact ? kConstant : kVariable},
                        {"detail", detail},
                        {"documentation", r->doc}};
          });
        }
        break;
      case sema::SymbolKind::kAction:
        if (const ast::ActionDecl* a = model.action(s.name)) {
          offer(1, s.name, [&] { return callable_item("action", s.name, a->parameters, a->doc); });
        }
        break;
      case sema::SymbolKind::kProcedure:
        if (const ast::ProcDecl* p = model.procedure(s.name)) {
          offer(1, s.name, [&] { return callable_item("proc", s.name, p->parameters, p->doc); });
        }
        break;
      case sema::SymbolKind::kEvent:
        break;
      default:
        offer(0, "$" + s.name, [&] {
          return json{{"label", "$" + s.name}, {"kind", kVariable}, {"detail", "variable"}};
        });
        break;
    }
  }
  json items = json::array();
  for (std::vector<json>& group : ranked) {
    for (json& candidate : group) items.push_back(std::move(candidate));
  }
  return json{{"isIncomplete", matched > items.size()}, {"items", std::move(items)}};
}

}  // namespace yagi::lsp
