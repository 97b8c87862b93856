#include "facts.hpp"

#include <functional>

namespace yagi::lint {

std::string owner_name(const Place& place) {
  if (place.action != nullptr) return place.action->name.text;
  if (place.procedure != nullptr) return place.procedure->name.text;
  if (place.event != nullptr) return place.event->name.text;
  return "";
}

std::optional<std::string> constant_value(const ast::ValueExpr& value) {
  std::string text;
  for (const ast::Atom& part : value.parts) {
    if (part.kind != ast::Atom::Kind::kString) return std::nullopt;
    text += part.text;
  }
  if (value.parts.empty()) return std::nullopt;
  return text;
}

namespace {

/// Events have a namespace of their own: their key cannot clash with a callable's name.
std::string owner_key(const Place& place) {
  return place.event != nullptr ? "!" + place.event->name.text : owner_name(place);
}

class Collector : public Visitor {
 public:
  Collector(ProgramFacts& facts,
            std::unordered_map<std::string, std::vector<const ast::Statement*>>& calls,
            std::unordered_map<std::string, std::set<std::string>>& writes,
            std::unordered_set<std::string>& choice)
      : f_(facts), calls_(calls), writes_(writes), choice_(choice) {}

  void statement(const ast::Statement& s, const ast::Block*, const Place& place) override {
    using K = ast::Statement::Kind;
    switch (s.kind) {
      case K::kCall:
        f_.calls.push_back({&s, place});
        calls_[owner_key(place)].push_back(&s);
        break;
      case K::kFluentAssign:
        f_.writes[s.name.text].push_back({&s, place});
        writes_[owner_key(place)].insert(s.name.text);
        if (place.event != nullptr) f_.event_writes.emplace(s.name.text, place.event->name.text);
        break;
      case K::kVariableAssign:
        f_.variable_assignments.insert(s.variable.id);
        break;
      case K::kSearch:
        f_.searches.push_back({&s, place});
        break;
      case K::kPick:
      case K::kChoose:
        choice_.insert(owner_key(place));
        break;
      default:
        break;
    }
  }

  void relation_read(const ast::Name& name, const Place& place) override {
    f_.reads[name.text].push_back({&name, place});
  }

  void tuple(const ast::Tuple& t, TupleRole, const ast::RelationDecl*, const Place&) override {
    for (const ast::Atom& atom : t.elements) {
      if (atom.kind == ast::Atom::Kind::kString) f_.constants.insert(atom.text);
    }
  }

  void value(const ast::ValueExpr& v, const Place&) override {
    for (const ast::Atom& atom : v.parts) {
      if (atom.kind == ast::Atom::Kind::kString) f_.constants.insert(atom.text);
    }
    if (auto whole = constant_value(v)) f_.constants.insert(*whole);
  }

 private:
  ProgramFacts& f_;
  std::unordered_map<std::string, std::vector<const ast::Statement*>>& calls_;
  std::unordered_map<std::string, std::set<std::string>>& writes_;
  std::unordered_set<std::string>& choice_;
};

}  // namespace

ProgramFacts::ProgramFacts(const frontend::Program& program, const sema::SemanticModel& model)
    : model_(model) {
  Collector collector(*this, calls_by_owner_, direct_writes_, direct_choice_);
  walk_program(program, model, collector);
}

const std::vector<const ast::Statement*>& ProgramFacts::calls_in(
    const std::string& callable) const {
  static const std::vector<const ast::Statement*> kNone;
  if (callable.empty() || model_.procedure(callable) == nullptr) return kNone;
  const auto it = calls_by_owner_.find(callable);
  return it == calls_by_owner_.end() ? kNone : it->second;
}

const std::set<std::string>& ProgramFacts::reachable_writes(const std::string& callable) const {
  if (const auto it = reachable_writes_.find(callable); it != reachable_writes_.end()) {
    return it->second;
  }
  // Insert first: a recursive procedure sees its own (partial) entry, not an endless loop.
  reachable_writes_[callable];
  std::set<std::string> found;
  if (const auto it = direct_writes_.find(callable); it != direct_writes_.end()) {
    found = it->second;
  }
  for (const ast::Statement* call : calls_in(callable)) {
    const std::set<std::string>& more = reachable_writes(call->name.text);
    found.insert(more.begin(), more.end());
  }
  std::set<std::string>& entry = reachable_writes_[callable];
  entry = std::move(found);
  return entry;
}

bool ProgramFacts::reaches_choice(const std::string& callable) const {
  if (const auto it = reaches_choice_.find(callable); it != reaches_choice_.end()) {
    return it->second;
  }
  reaches_choice_[callable] = false;  // cycle guard
  bool found = direct_choice_.count(callable) != 0;
  for (const ast::Statement* call : calls_in(callable)) {
    if (found) break;
    found = reaches_choice(call->name.text);
  }
  reaches_choice_[callable] = found;
  return found;
}

}  // namespace yagi::lint
