// L502: an `if` whose `then` and `else` blocks are the same code (compared on the AST, so
// layout and comments do not matter). The condition decides nothing: either a branch was
// meant to differ, or the `if` can go. The fix keeps one block; it is unsafe because the
// condition's evaluation is a transition step after which events are processed (spec 8.6).

#include "../canonical.hpp"
#include "rules.hpp"

namespace yagi::lint::rules {

namespace {

class Ifs : public Visitor {
 public:
  Ifs(const RuleContext& cx, Reporter& out) : cx_(cx), out_(out) {}

  void statement(const ast::Statement& s, const ast::Block*, const Place&) override {
    if (s.kind != ast::Statement::Kind::kIf || !s.else_body) return;
    if (s.body.statements.empty() || canonical(s.body) != canonical(*s.else_body)) return;
    Finding& f = out_.report(s.keyword.valid() ? s.keyword : s.range,
                             "both branches of this `if` are the same, so its condition "
                             "decides nothing");
    f.diagnostic.related.push_back({s.else_body->range, "the identical `else` block"});
    if (s.body.range.valid() && s.body.range.file == s.range.file) {
      f.diagnostic.fix = Fix{"replace the `if` by its `then` block",
                             {{s.range, std::string(cx_.text(s.body.range))}}};
      f.applicability = Applicability::kUnsafe;
    }
  }

 private:
  const RuleContext& cx_;
  Reporter& out_;
};

void check(const RuleContext& cx, Reporter& out) {
  Ifs ifs(cx, out);
  walk_program(cx.program, cx.model, ifs);
}

const FunctionRule kRule{{"L502", "identical-if-branches", Level::kWarning, Category::kStyle,
                          "an `if` whose `then` and `else` blocks are identical", "unsafe", false},
                         check};

}  // namespace

const Rule& identical_if_branches() { return kRule; }

}  // namespace yagi::lint::rules
