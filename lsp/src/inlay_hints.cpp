#include "inlay_hints.hpp"

#include "ast_walk.hpp"

namespace yagi::lsp {
namespace {

class CallHints : public AstVisitor {
 public:
  CallHints(const Analysis& analysis, ByteRange range, Encoding encoding)
      : analysis_(analysis), range_(range), encoding_(encoding) {}

  json hints = json::array();

  void statement(const ast::Statement& s) override {
    if (s.kind != ast::Statement::Kind::kCall) return;
    const std::vector<ast::Variable>* parameters = nullptr;
    if (const ast::ActionDecl* a = analysis_.model.action(s.name.text)) {
      parameters = &a->parameters;
    } else if (const ast::ProcDecl* p = analysis_.model.procedure(s.name.text)) {
      parameters = &p->parameters;
    }
    if (parameters == nullptr) return;
    for (size_t i = 0; i < s.arguments.size() && i < parameters->size(); ++i) {
      const ast::ValueExpr& arg = s.arguments[i];
      const std::string& name = (*parameters)[i].name;
      const uint32_t at = arg.range.bytes.begin;
      if (at < range_.begin || at > range_.end) continue;
      if (arg.parts.size() == 1 && arg.parts[0].kind == ast::Atom::Kind::kVariable &&
          arg.parts[0].text == name) {
        continue;
      }
      hints.push_back({{"position", to_position(analysis_.source().position(at, encoding_))},
                       {"label", "$" + name + ":"},
                       {"kind", 2},
                       {"paddingRight", true}});
    }
  }

 private:
  const Analysis& analysis_;
  ByteRange range_;
  Encoding encoding_;
};

}  // namespace

json inlay_hints(const Analysis& analysis, ByteRange range, Encoding encoding) {
  if (!analysis.program.loaded || analysis.file >= analysis.program.files.size()) {
    return json::array();
  }
  CallHints hints(analysis, range, encoding);
  hints.walk(analysis.program.files[analysis.file]);
  return std::move(hints.hints);
}

}  // namespace yagi::lsp
