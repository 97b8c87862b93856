#include "yagi/lint/registry.hpp"

#include <array>

#include "rules/rules.hpp"

namespace yagi::lint {

std::span<const Rule* const> all_rules() {
  using namespace rules;
  static const std::array<const Rule*, 23> kRules{&argument_outside_domain(),
                                                  &impossible_comparison(),
                                                  &huge_wildcard_expansion(),
                                                  &unused_domain_value(),
                                                  &duplicate_domain_value(),
                                                  &busy_wait_in_search(),
                                                  &deterministic_search(),
                                                  &unused_relation(),
                                                  &unused_action(),
                                                  &unused_procedure(),
                                                  &unused_event(),
                                                  &unused_parameter(),
                                                  &unused_variable(),
                                                  &relation_callable_clash(),
                                                  &shadowed_variable(),
                                                  &effect_unmentioned_relation(),
                                                  &fact_never_initialised(),
                                                  &fluent_never_written(),
                                                  &redundant_empty_statement(),
                                                  &identical_if_branches(),
                                                  &test_true(),
                                                  &unused_suppression(),
                                                  &invalid_suppression()};
  return kRules;
}

const Rule* find_rule(std::string_view code_or_name) {
  for (const Rule* rule : all_rules()) {
    if (rule->info().code == code_or_name || rule->info().name == code_or_name) return rule;
  }
  return nullptr;
}

}  // namespace yagi::lint
