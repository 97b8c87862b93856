#include "folding.hpp"

#include "lookup.hpp"

namespace yagi::lsp {
namespace {

struct Folder {
  const SourceFile& file;
  Encoding encoding;
  json out = json::array();

  void range(ByteRange bytes) {
    if (bytes.end <= bytes.begin) return;
    const Position start = file.position(bytes.begin, encoding);
    const Position end = file.position(bytes.end - 1, encoding);  // the last character's line
    if (end.line <= start.line) return;
    out.push_back({{"startLine", start.line}, {"endLine", end.line}});
  }

  void block(const ast::Block& b) {
    for (const ast::Statement& s : b.statements) statement(s);
  }

  void statement(const ast::Statement& s) {
    using Kind = ast::Statement::Kind;
    switch (s.kind) {
      case Kind::kIf:
      case Kind::kWhile:
      case Kind::kForeach:
      case Kind::kPick:
      case Kind::kChoose:
      case Kind::kSearch:
        range(s.range.bytes);
        block(s.body);
        if (s.else_body) block(*s.else_body);
        for (const ast::Block& branch : s.branches) block(branch);
        break;
      default:
        break;
    }
  }
};

}  // namespace

json folding_ranges(const Analysis& analysis, Encoding encoding) {
  Folder f{analysis.source(), encoding};
  if (analysis.file >= analysis.program.files.size()) return f.out;
  for (const ast::Item& item : analysis.program.files[analysis.file].items) {
    if (const auto* s = std::get_if<ast::Statement>(&item.node)) {
      f.statement(*s);
      continue;
    }
    if (std::holds_alternative<ast::IncludeDirective>(item.node)) continue;
    f.range(item_range(item).bytes);
    if (const auto* a = std::get_if<ast::ActionDecl>(&item.node)) {
      if (a->effect) f.block(*a->effect);
    } else if (const auto* p = std::get_if<ast::ProcDecl>(&item.node)) {
      f.block(p->body);
    } else if (const auto* e = std::get_if<ast::EventDecl>(&item.node)) {
      f.block(e->body);
    }
  }
  return f.out;
}

}  // namespace yagi::lsp
