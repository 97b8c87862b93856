// L503: `test true;` never fails, so it tests nothing. As the only statement of a `choose`
// branch it is the "do nothing" alternative, which `;` says directly. The fix removes it (or
// writes `;` where it is a block's only statement); it is unsafe because a `test` is a
// transition step after which queued events are processed (spec 8.6), and `;` is not.

#include "rules.hpp"

namespace yagi::lint::rules {

namespace {

bool is_true(const ast::Formula* f) { return f != nullptr && f->kind == ast::Formula::Kind::kTrue; }

class Tests : public Visitor {
 public:
  Tests(const RuleContext& cx, Reporter& out) : cx_(cx), out_(out) {}

  void statement(const ast::Statement& s, const ast::Block* parent, const Place&) override {
    if (s.kind != ast::Statement::Kind::kTest || !is_true(s.condition.get())) return;
    Finding& f = out_.report(s.range, "`test true` never fails and tests nothing");
    if (parent != nullptr && parent->statements.size() < 2) {
      f.diagnostic.fix = Fix{"write the empty statement `;`", {{s.range, ";"}}};
    } else {
      f.diagnostic.fix = Fix{"remove `test true;`", {{deletion_range(cx_.program, s.range), ""}}};
    }
    f.applicability = Applicability::kUnsafe;
  }

 private:
  const RuleContext& cx_;
  Reporter& out_;
};

void check(const RuleContext& cx, Reporter& out) {
  Tests tests(cx, out);
  walk_program(cx.program, cx.model, tests);
}

const FunctionRule kRule{{"L503", "test-true", Level::kWarning, Category::kStyle,
                          "`test true;` tests nothing", "unsafe", false},
                         check};

}  // namespace

const Rule& test_true() { return kRule; }

}  // namespace yagi::lint::rules
