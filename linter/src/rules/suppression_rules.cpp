// L901 and L902 describe suppression comments, not the program, so the suppression pass
// (suppressions.cpp) reports them after every other rule has run; their entries here give
// them a code, a name and a level like every rule.

#include "rules.hpp"

namespace yagi::lint::rules {

namespace {

void reported_by_suppression_pass(const RuleContext&, Reporter&) {}

const FunctionRule kUnused{{"L901", "unused-suppression", Level::kWarning, Category::kSuppressions,
                            "a suppression comment suppresses nothing", "safe", false},
                           reported_by_suppression_pass};

const FunctionRule kInvalid{
    {"L902", "invalid-suppression", Level::kWarning, Category::kSuppressions,
     "a suppression comment is malformed or names an unknown rule or a core error", "", false},
    reported_by_suppression_pass};

}  // namespace

const Rule& unused_suppression() { return kUnused; }
const Rule& invalid_suppression() { return kInvalid; }

}  // namespace yagi::lint::rules
