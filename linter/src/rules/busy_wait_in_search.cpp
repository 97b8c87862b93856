// L201: a `while` reached from a `search` (directly or through procedures, at any depth) whose
// condition reads a relation that exogenous events change, and whose body (with every
// action and procedure it calls) writes none of the relations the condition reads. This is
// the online idiom for waiting (`while not ... do sleep_ms("1000"); end while`), but events
// are not considered while planning (spec 8.5): once entered, the planner never leaves it.

#include <set>
#include <unordered_set>

#include "rules.hpp"

namespace yagi::lint::rules {

namespace {

void relations_in(const ast::SetExpr& set, std::set<std::string>& out) {
  if (set.kind == ast::SetExpr::Kind::kRelation) out.insert(set.relation.text);
  if (set.left) relations_in(*set.left, out);
  if (set.right) relations_in(*set.right, out);
}

void relations_in(const ast::Formula& f, std::set<std::string>& out) {
  if (f.source) relations_in(*f.source, out);
  for (const ast::Operand* operand : {&f.lhs, &f.rhs}) {
    if (operand->set) relations_in(*operand->set, out);
  }
  if (f.left) relations_in(*f.left, out);
  if (f.right) relations_in(*f.right, out);
}

class Checker {
 public:
  Checker(const RuleContext& cx, Reporter& out) : cx_(cx), out_(out) {}

  void search(const ast::Statement& s) {
    search_ = &s;
    visited_.clear();
    block(s.body, "");
  }

 private:
  void block(const ast::Block& b, const std::string& chain) {
    for (const ast::Statement& s : b.statements) statement(s, chain);
  }

  void statement(const ast::Statement& s, const std::string& chain) {
    if (s.kind == ast::Statement::Kind::kWhile) loop(s, chain);
    if (s.kind == ast::Statement::Kind::kCall) {
      const ast::ProcDecl* procedure = cx_.model.procedure(s.name.text);
      if (procedure != nullptr && visited_.insert(procedure).second) {
        block(procedure->body,
              chain + " → calls " + s.name.text + "() at " + cx_.where(s.name.range));
      }
    }
    block(s.body, chain);
    if (s.else_body) block(*s.else_body, chain);
    for (const ast::Block& b : s.branches) block(b, chain);
  }

  void writes_in(const ast::Block& b, std::set<std::string>& out) const {
    for (const ast::Statement& s : b.statements) {
      if (s.kind == ast::Statement::Kind::kFluentAssign) out.insert(s.name.text);
      if (s.kind == ast::Statement::Kind::kCall) {
        const auto& more = cx_.facts.reachable_writes(s.name.text);
        out.insert(more.begin(), more.end());
      }
      writes_in(s.body, out);
      if (s.else_body) writes_in(*s.else_body, out);
      for (const ast::Block& branch : s.branches) writes_in(branch, out);
    }
  }

  void loop(const ast::Statement& s, const std::string& chain) {
    if (!s.condition || !reported_.insert(&s).second) return;
    std::set<std::string> read;
    relations_in(*s.condition, read);
    std::string waited;
    std::string event;
    for (const std::string& relation : read) {
      const auto it = cx_.facts.event_writes.find(relation);
      if (it == cx_.facts.event_writes.end()) continue;
      if (waited.empty()) event = it->second;
      waited += (waited.empty() ? "" : ", ") + quoted(relation);
    }
    if (waited.empty()) return;
    std::set<std::string> written;
    writes_in(s.body, written);
    for (const std::string& relation : read) {
      if (written.count(relation) != 0) return;  // the body itself can end the loop
    }
    const SourceRange& at = s.keyword.valid() ? s.keyword : s.range;
    const SourceRange& search_at = search_->keyword.valid() ? search_->keyword : search_->range;
    Finding& f = out_.report(
        at, "busy wait inside search: this `while` waits for " + waited +
                ", which exogenous events change (e.g. " + quoted(event) +
                "), and its body changes none of the relations its condition reads; it runs "
                "inside the search at " +
                cx_.where(search_at) + chain +
                ", and events are not considered while planning, so once entered the loop "
                "never ends");
    f.diagnostic.related.push_back({search_at, "the search block"});
  }

  const RuleContext& cx_;
  Reporter& out_;
  const ast::Statement* search_ = nullptr;
  std::unordered_set<const ast::ProcDecl*> visited_;
  std::unordered_set<const ast::Statement*> reported_;
};

void check(const RuleContext& cx, Reporter& out) {
  Checker checker(cx, out);
  for (const At<ast::Statement>& s : cx.facts.searches) checker.search(*s.node);
}

const FunctionRule kRule{
    {"L201", "busy-wait-in-search", Level::kWarning, Category::kSearch,
     "a loop inside `search` waits for an exogenous event, which never comes while planning", "",
     false},
    check};

}  // namespace

const Rule& busy_wait_in_search() { return kRule; }

}  // namespace yagi::lint::rules
