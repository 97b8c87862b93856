#pragma once

// Facts about a program that several rules need, gathered in one walk before the rules run:
// where each relation is read and written, every call and `search`, which variable
// occurrences are assignments, every string constant. Transitive questions over the call
// graph ("what can this procedure write", "can it choose") are answered on demand and
// memoised.

#include <set>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "walk.hpp"
#include "yagi/lint/rule.hpp"

namespace yagi::lint {

template <typename Node>
struct At {
  const Node* node;
  Place place;
};

class ProgramFacts {
 public:
  ProgramFacts(const frontend::Program& program, const sema::SemanticModel& model);

  /// Relation name -> every occurrence where its contents are read.
  std::unordered_map<std::string, std::vector<At<ast::Name>>> reads;
  /// Relation name -> every assignment to it.
  std::unordered_map<std::string, std::vector<At<ast::Statement>>> writes;
  std::vector<At<ast::Statement>> calls;
  std::vector<At<ast::Statement>> searches;
  /// Node ids of the variables on the left of `$x = ...;`.
  std::unordered_set<ast::NodeId> variable_assignments;
  /// Every string constant written outside a domain declaration.
  std::unordered_set<std::string> constants;

  /// Relations that a call of `callable` (action or procedure) may assign, through every
  /// procedure it calls.
  const std::set<std::string>& reachable_writes(const std::string& callable) const;
  /// Whether a call of `callable` may reach a `pick` or `choose` (a choice point in search).
  bool reaches_choice(const std::string& callable) const;
  /// Calls made directly in the body of a procedure (or the effect of an action: none).
  const std::vector<const ast::Statement*>& calls_in(const std::string& callable) const;

  /// Relations written by some exogenous event, with the first such event's name.
  std::unordered_map<std::string, std::string> event_writes;

 private:
  const sema::SemanticModel& model_;
  std::unordered_map<std::string, std::vector<const ast::Statement*>> calls_by_owner_;
  std::unordered_map<std::string, std::set<std::string>> direct_writes_;
  std::unordered_set<std::string> direct_choice_;
  mutable std::unordered_map<std::string, std::set<std::string>> reachable_writes_;
  mutable std::unordered_map<std::string, bool> reaches_choice_;
};

/// The name of the declaration owning `place` ("" at top level).
std::string owner_name(const Place& place);

/// The value of a constant value expression (only strings, concatenated), if it is one.
std::optional<std::string> constant_value(const ast::ValueExpr& value);

}  // namespace yagi::lint
