// L401: an action's effect assigns a relation that its precondition does not mention and
// that no procedure or top-level statement ever reads. Nothing in the control program can
// react to that change, and the action does not depend on it either: often the effect
// writes the wrong relation, or a test of it is missing. Info by default: it is a hint.

#include <algorithm>
#include <set>
#include <unordered_map>

#include "rules.hpp"

namespace yagi::lint::rules {

namespace {

void check(const RuleContext& cx, Reporter& out) {
  std::unordered_map<const ast::ActionDecl*, std::set<std::string>> mentioned;
  std::set<std::string> read_by_control;
  for (const auto& [relation, reads] : cx.facts.reads) {
    for (const auto& r : reads) {
      if (r.place.section == Section::kPrecondition) mentioned[r.place.action].insert(relation);
      if (r.place.section == Section::kProcedure || r.place.section == Section::kTopLevel) {
        read_by_control.insert(relation);
      }
    }
  }
  std::set<std::pair<const ast::ActionDecl*, std::string>> reported;
  std::vector<const At<ast::Statement>*> candidates;
  for (const auto& [relation, writes] : cx.facts.writes) {
    if (read_by_control.count(relation) != 0 || cx.model.relation(relation) == nullptr) continue;
    for (const auto& w : writes) {
      if (w.place.section != Section::kEffect) continue;
      if (mentioned[w.place.action].count(relation) != 0) continue;
      if (!reported.emplace(w.place.action, relation).second) continue;
      candidates.push_back(&w);
    }
  }
  // Deterministic order whatever the hash map did.
  std::sort(candidates.begin(), candidates.end(), [](const auto* a, const auto* b) {
    return std::pair(a->node->name.range.file, a->node->name.range.bytes.begin) <
           std::pair(b->node->name.range.file, b->node->name.range.bytes.begin);
  });
  for (const auto* w : candidates) {
    out.report(w->node->name.range,
               "the effect of " + quoted(w->place.action->name.text) + " assigns " +
                   quoted(w->node->name.text) +
                   ", which its precondition does not mention and no procedure or top-level "
                   "statement reads: nothing in the control program can react to this change");
  }
}

const FunctionRule kRule{
    {"L401", "effect-unmentioned-relation", Level::kInfo, Category::kEffects,
     "an effect assigns a relation that neither the precondition nor any procedure reads", "",
     true},
    check};

}  // namespace

const Rule& effect_unmentioned_relation() { return kRule; }

}  // namespace yagi::lint::rules
