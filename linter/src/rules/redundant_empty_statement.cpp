// L501: a stray `;` that is not the only statement of its block (spec 2: an empty statement,
// legal and doing nothing), e.g. `end if;`. The safe fix deletes it; the formatter does too.
// A `;` that is a block's only statement stays: a block is never empty.

#include "rules.hpp"

namespace yagi::lint::rules {

namespace {

class Empties : public Visitor {
 public:
  Empties(const RuleContext& cx, Reporter& out) : cx_(cx), out_(out) {}

  void statement(const ast::Statement& s, const ast::Block* parent, const Place&) override {
    if (s.kind != ast::Statement::Kind::kEmpty) return;
    if (parent != nullptr && parent->statements.size() < 2) return;
    Finding& f = out_.report(s.range, "redundant `;`: an empty statement does nothing here");
    f.diagnostic.fix = Fix{"remove the `;`", {{deletion_range(cx_.program, s.range), ""}}};
    f.applicability = Applicability::kSafe;
  }

 private:
  const RuleContext& cx_;
  Reporter& out_;
};

void check(const RuleContext& cx, Reporter& out) {
  Empties empties(cx, out);
  walk_program(cx.program, cx.model, empties);
}

const FunctionRule kRule{{"L501", "redundant-empty-statement", Level::kWarning, Category::kStyle,
                          "a stray `;` (empty statement) that does nothing", "safe", false},
                         check};

}  // namespace

const Rule& redundant_empty_statement() { return kRule; }

}  // namespace yagi::lint::rules
