#pragma once

// One function per rule, each defined in its own file under rules/; registry.cpp lists them.
// (An explicit list, not self-registration: static initialisers in a static library are
// dropped by the linker when nothing refers to their object file.)

#include "../facts.hpp"
#include "../util.hpp"
#include "../walk.hpp"
#include "yagi/lint/lint.hpp"
#include "yagi/lint/rule.hpp"

namespace yagi::lint::rules {

const Rule& argument_outside_domain();      // L101
const Rule& impossible_comparison();        // L102
const Rule& huge_wildcard_expansion();      // L103
const Rule& unused_domain_value();          // L104
const Rule& duplicate_domain_value();       // L105
const Rule& busy_wait_in_search();          // L201
const Rule& deterministic_search();         // L202
const Rule& unused_relation();              // L301
const Rule& unused_action();                // L302
const Rule& unused_procedure();             // L303
const Rule& unused_event();                 // L304
const Rule& unused_parameter();             // L305
const Rule& unused_variable();              // L306
const Rule& relation_callable_clash();      // L307
const Rule& shadowed_variable();            // L308
const Rule& effect_unmentioned_relation();  // L401
const Rule& fact_never_initialised();       // L402
const Rule& fluent_never_written();         // L403
const Rule& redundant_empty_statement();    // L501
const Rule& identical_if_branches();        // L502
const Rule& test_true();                    // L503
const Rule& unused_suppression();           // L901
const Rule& invalid_suppression();          // L902

/// A rule defined by its RuleInfo and a check function, so each rule file stays small.
class FunctionRule final : public Rule {
 public:
  using Check = void (*)(const RuleContext&, Reporter&);
  constexpr FunctionRule(RuleInfo rule_info, Check rule_check)
      : info_(rule_info), check_(rule_check) {}
  const RuleInfo& info() const override { return info_; }
  void check(const RuleContext& context, Reporter& out) const override { check_(context, out); }

 private:
  RuleInfo info_;
  Check check_;
};

}  // namespace yagi::lint::rules
