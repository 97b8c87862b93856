#include "symbols.hpp"

#include "lookup.hpp"
#include "yagi/ast/domain.hpp"

namespace yagi::lsp {
namespace {

// LSP SymbolKind values.
constexpr int kModule = 2;
constexpr int kProperty = 7;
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

/// The `precondition:` / `effect:` / `signal:` sections of an action, from the syntax tree
/// (the AST keeps their contents, not the sections' own ranges).
void add_sections(const Builder& b, const syntax::SyntaxTree& tree, const ast::ActionDecl& action,
                  json& symbol) {
  const TSNode decl = ts_node_descendant_for_byte_range(tree.root(), action.range.bytes.begin,
                                                        action.range.bytes.end);
  const uint32_t count = ts_node_named_child_count(decl);
  for (uint32_t i = 0; i < count; ++i) {
    const TSNode child = ts_node_named_child(decl, i);
    const std::string_view type = ts_node_type(child);
    const size_t suffix = type.rfind("_section");
    if (suffix == std::string_view::npos || suffix + 8 != type.size()) continue;
    const ByteRange range{ts_node_start_byte(child), ts_node_end_byte(child)};
    const TSNode keyword = ts_node_child(child, 0);
    const ByteRange selection{ts_node_start_byte(keyword), ts_node_end_byte(keyword)};
    symbol["children"].push_back(
        b.symbol(std::string(type.substr(0, suffix)), "section", kProperty, range, selection));
  }
}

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
      json s = b.callable(a->is_setting() ? "setting action" : "action", kFunction, *a, a->name,
                          a->parameters);
      for (const ast::Variable& x : a->externals) {
        s["children"].push_back(
            b.symbol("$" + x.name, "external", kVariable, x.range.bytes, x.range.bytes));
      }
      if (analysis.file < analysis.program.trees.size() && analysis.program.trees[analysis.file]) {
        add_sections(b, *analysis.program.trees[analysis.file], *a, s);
      }
      out.push_back(std::move(s));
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
