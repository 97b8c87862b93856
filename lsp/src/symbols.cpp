#include "symbols.hpp"

#include "lookup.hpp"
#include "yagi/ast/domain.hpp"

namespace yagi::lsp {
namespace {

// LSP SymbolKind values.
constexpr int kModule = 2;
constexpr int kField = 8;
constexpr int kFunction = 12;
constexpr int kVariable = 13;
constexpr int kConstant = 14;
constexpr int kEvent = 24;

struct Builder {
  const SourceFile& file;
  Encoding encoding;

  json symbol(const std::string& name, const std::string& detail, int kind, ByteRange range,
              ByteRange selection) const {
    return json{{"name", name.empty() ? std::string("?") : name},
                {"detail", detail},
                {"kind", kind},
                {"range", to_range(file, range, encoding)},
                {"selectionRange", to_range(file, selection, encoding)},
                {"children", json::array()}};
  }

  json callable(const std::string& detail, int kind, const ast::Node& decl, const ast::Name& name,
                const std::vector<ast::Variable>& parameters) const {
    json out = symbol(name.text, detail, kind, decl.range.bytes, name.range.bytes);
    for (const ast::Variable& p : parameters) {
      out["children"].push_back(
          symbol("$" + p.name, "parameter", kVariable, p.range.bytes, p.range.bytes));
    }
    return out;
  }
};

}  // namespace

json document_symbols(const Analysis& analysis, Encoding encoding) {
  json out = json::array();
  if (analysis.file >= analysis.program.files.size()) return out;
  const Builder b{analysis.source(), encoding};
  for (const ast::Item& item : analysis.program.files[analysis.file].items) {
    if (const auto* r = std::get_if<ast::RelationDecl>(&item.node)) {
      json s = b.symbol(r->name.text, r->is_fact ? "fact" : "fluent",
                        r->is_fact ? kConstant : kVariable, r->range.bytes, r->name.range.bytes);
      for (size_t i = 0; i < r->columns.size(); ++i) {
        s["children"].push_back(b.symbol("column " + std::to_string(i + 1),
                                         ast::domain_text(r->columns[i], 5), kField,
                                         r->columns[i].range.bytes, r->columns[i].range.bytes));
      }
      out.push_back(std::move(s));
    } else if (const auto* a = std::get_if<ast::ActionDecl>(&item.node)) {
      out.push_back(b.callable(a->is_setting() ? "setting action" : "action", kFunction, *a,
                               a->name, a->parameters));
    } else if (const auto* p = std::get_if<ast::ProcDecl>(&item.node)) {
      out.push_back(b.callable("proc", kFunction, *p, p->name, p->parameters));
    } else if (const auto* e = std::get_if<ast::EventDecl>(&item.node)) {
      out.push_back(b.callable("exogenous-event", kEvent, *e, e->name, e->parameters));
    } else if (const auto* inc = std::get_if<ast::IncludeDirective>(&item.node)) {
      out.push_back(b.symbol(inc->path, "include", kModule, inc->range.bytes, inc->range.bytes));
    }
  }
  return out;
}

}  // namespace yagi::lsp
