// L101: a constant passed to an action or procedure whose parameter ends up in a column of a
// relation with a finite domain that does not contain it. Assigned, the action fails with a
// domain error; matched, the pattern never matches. The parameter is followed through calls
// that pass it on unchanged, at any depth. (A constant written directly into an assignment or
// a pattern is the core's E062 / W001.)

#include <map>
#include <set>
#include <tuple>

#include "rules.hpp"

namespace yagi::lint::rules {

namespace {

/// Where a parameter's value ends up: a column of a relation, reached through `chain`.
struct Use {
  const ast::RelationDecl* relation;
  size_t column;
  bool assigned;  // false: matched by a pattern
  SourceRange at;
  std::string chain;  // " → passed on to f() at 3:4" ...
};

using Key = std::pair<std::string, size_t>;  // callable, parameter index

class Flow : public Visitor {
 public:
  Flow(const RuleContext& cx) : cx_(cx) {}

  // A pattern under `not`, on the left of `implies` or in `all` never matching makes the
  // formula true, not impossible: those are left alone.
  void formula(const ast::Formula& f, const Place&) override {
    if (f.kind == ast::Formula::Kind::kNot && f.left) negate(*f.left);
    if (f.kind == ast::Formula::Kind::kImplies && f.left) negate(*f.left);
    if (f.kind == ast::Formula::Kind::kAll) negate(f);
  }

  void tuple(const ast::Tuple& t, TupleRole role, const ast::RelationDecl* relation,
             const Place& place) override {
    if (relation == nullptr || role == TupleRole::kOther || role == TupleRole::kRemoved) return;
    if (negated_.count(&t) != 0) return;
    if (t.elements.size() != relation->columns.size()) return;  // E024 already
    for (size_t column = 0; column < t.elements.size(); ++column) {
      if (relation->columns[column].is_string) continue;
      if (auto key = parameter(t.elements[column], place)) {
        direct_[*key].push_back(
            {relation, column, role == TupleRole::kAdded, t.elements[column].range, ""});
      }
    }
  }

  void statement(const ast::Statement& s, const ast::Block*, const Place& place) override {
    if (s.kind != ast::Statement::Kind::kCall) return;
    for (size_t i = 0; i < s.arguments.size(); ++i) {
      const ast::ValueExpr& argument = s.arguments[i];
      if (argument.parts.size() != 1) continue;
      if (auto key = parameter(argument.parts[0], place)) {
        forwards_[*key].push_back({&s, i});
      }
    }
  }

  /// Every use a value passed as parameter `key` reaches (memoised; cycles contribute once).
  /// Each use site is listed once, with the first chain that reaches it: without that, a call
  /// graph shaped like a ladder of diamonds (p0 calls p1 twice, p1 calls p2 twice, …) has
  /// 2^depth chains, and twenty levels cost gigabytes.
  const std::vector<Use>& uses(const Key& key) {
    if (const auto it = memo_.find(key); it != memo_.end()) return it->second;
    memo_[key];  // cycle guard
    std::vector<Use> found;
    std::set<std::tuple<const ast::RelationDecl*, size_t, bool, uint32_t, uint32_t, uint32_t>>
        sites;
    const auto add = [&](Use use) {
      if (sites
              .emplace(use.relation, use.column, use.assigned, use.at.file, use.at.bytes.begin,
                       use.at.bytes.end)
              .second) {
        found.push_back(std::move(use));
      }
    };
    for (const Use& use : direct_[key]) add(use);
    for (const auto& [call, index] : forwards_[key]) {
      if (!callable(call->name.text)) continue;
      for (Use use : uses({call->name.text, index})) {
        use.chain = " → passed on to " + call->name.text + "() at " + cx_.where(call->name.range) +
                    use.chain;
        add(std::move(use));
      }
    }
    std::vector<Use>& entry = memo_[key];
    entry = std::move(found);
    return entry;
  }

  bool callable(const std::string& name) const {
    return cx_.model.action(name) != nullptr || cx_.model.procedure(name) != nullptr;
  }

  const std::vector<ast::Variable>* parameters_of(const std::string& name) const {
    if (const auto* a = cx_.model.action(name)) return &a->parameters;
    if (const auto* p = cx_.model.procedure(name)) return &p->parameters;
    return nullptr;
  }

 private:
  /// The (callable, index) of a parameter occurrence inside that callable's body.
  std::optional<Key> parameter(const ast::Atom& atom, const Place& place) const {
    if (atom.kind != ast::Atom::Kind::kVariable) return std::nullopt;
    if (place.action == nullptr && place.procedure == nullptr) return std::nullopt;
    const sema::Symbol* symbol = cx_.model.resolve(atom.id);
    if (symbol == nullptr || symbol->kind != sema::SymbolKind::kParameter) return std::nullopt;
    if (symbol->scope_owner != place.owner()) return std::nullopt;
    const std::string name = owner_name(place);
    const auto& parameters = place.action ? place.action->parameters : place.procedure->parameters;
    for (size_t i = 0; i < parameters.size(); ++i) {
      if (parameters[i].name == symbol->name) return Key{name, i};
    }
    return std::nullopt;
  }

  void negate(const ast::Formula& f) {
    negated_.insert(&f.pattern);
    if (f.left) negate(*f.left);
    if (f.right) negate(*f.right);
  }

  const RuleContext& cx_;
  std::set<const ast::Tuple*> negated_;
  std::map<Key, std::vector<Use>> direct_;
  std::map<Key, std::vector<std::pair<const ast::Statement*, size_t>>> forwards_;
  std::map<Key, std::vector<Use>> memo_;
};

void check(const RuleContext& cx, Reporter& out) {
  Flow flow(cx);
  walk_program(cx.program, cx.model, flow);
  for (const At<ast::Statement>& at : cx.facts.calls) {
    const ast::Statement& call = *at.node;
    const auto* parameters = flow.parameters_of(call.name.text);
    if (parameters == nullptr || parameters->size() != call.arguments.size()) continue;
    for (size_t i = 0; i < call.arguments.size(); ++i) {
      const auto value = constant_value(call.arguments[i]);
      if (!value) continue;
      for (const Use& use : flow.uses({call.name.text, i})) {
        const ast::Domain& domain = use.relation->columns[use.column];
        if (domain_contains(domain, *value)) continue;
        const std::string what = use.assigned ? "is assigned into" : "is matched against";
        const std::string outcome = use.assigned ? "the call would fail with a domain error"
                                                 : "that pattern can never match";
        Finding& f = out.report(call.arguments[i].range,
                                "\"" + *value + "\" is passed to " + call.name.text + "() as " +
                                    quoted("$" + (*parameters)[i].name) + use.chain + ", which " +
                                    what + " column " + std::to_string(use.column + 1) + " of " +
                                    quoted(use.relation->name.text) + " " + domain_text(domain) +
                                    " at " + cx.where(use.at) + "; " + outcome);
        f.diagnostic.related.push_back({use.at, "the parameter is used here"});
        break;  // one finding per argument
      }
    }
  }
}

const FunctionRule kRule{
    {"L101", "argument-outside-domain", Level::kWarning, Category::kDomains,
     "a constant argument flows into a relation column whose domain does not contain it", "",
     false},
    check};

}  // namespace

const Rule& argument_outside_domain() { return kRule; }

}  // namespace yagi::lint::rules
