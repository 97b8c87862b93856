// Pass 1: the symbol tables. Relations, callables (actions and procedures) and events each
// have one namespace (spec 3, 4); redeclaring is an error that points at the first
// declaration.

#include <set>

#include "analyzer.hpp"
#include "yagi/syntax/keywords.hpp"

namespace yagi::sema {

namespace {

class DeclarationCollector {
 public:
  explicit DeclarationCollector(Analysis& analysis) : a_(analysis) {}

  void run() {
    for (ItemIndex index = 0; index < a_.program.items.size(); ++index) {
      std::visit([&](const auto& node) { collect(node, index); }, a_.program.items[index]->node);
    }
  }

 private:
  void collect(const ast::RelationDecl& decl, ItemIndex index) {
    if (!declare(relations_, decl.name, decl.id, "relation")) return;
    a_.model.set_relation(decl.name.text, &decl);
    add(decl.is_fact ? SymbolKind::kFact : SymbolKind::kFluent, decl.name, decl.id, index);
  }

  void collect(const ast::ActionDecl& decl, ItemIndex index) {
    check_variables(decl.parameters, decl.externals);
    if (decl.has_external && decl.externals.empty()) {
      a_.report(Code::kEmptyExternalList, decl.name.range,
                "action " + quoted(decl.name.text) +
                    " has an empty `external ()` list: list the variables the robot answers, "
                    "or remove `external`");
    }
    if (decl.is_setting() && decl.signal == nullptr) {
      a_.report(Code::kSettingActionWithoutSignal, decl.name.range,
                "setting action " + quoted(decl.name.text) +
                    " has no `signal:`; its external variables are bound from the robot's "
                    "answer to the signal");
    }
    if (!declare(callables_, decl.name, decl.id, "callable")) return;
    a_.model.set_action(decl.name.text, &decl);
    add(SymbolKind::kAction, decl.name, decl.id, index);
  }

  void collect(const ast::ProcDecl& decl, ItemIndex index) {
    check_variables(decl.parameters, {});
    if (!declare(callables_, decl.name, decl.id, "callable")) return;
    a_.model.set_procedure(decl.name.text, &decl);
    add(SymbolKind::kProcedure, decl.name, decl.id, index);
  }

  void collect(const ast::EventDecl& decl, ItemIndex index) {
    check_variables(decl.parameters, {});
    if (!declare(events_, decl.name, decl.id, "exogenous event")) return;
    a_.model.set_event(decl.name.text, &decl);
    add(SymbolKind::kEvent, decl.name, decl.id, index);
  }

  void collect(const ast::SenseDecl& decl, ItemIndex) {
    a_.report(Code::kSenseUnsupported, decl.range,
              "sense declarations are not supported; use a setting action (external)");
  }

  void collect(const ast::Statement&, ItemIndex) {}
  void collect(const ast::IncludeDirective&, ItemIndex) {}

  /// Registers a name in a namespace; false (and E025) if it is taken.
  bool declare(std::unordered_map<std::string, const ast::Name*>& names, const ast::Name& name,
               ast::NodeId, const char* what) {
    if (name.text.empty()) return false;  // an erroneous parse
    if (syntax::is_keyword(name.text)) {
      a_.report(Code::kReservedName, name.range,
                quoted(name.text) + " is a keyword and cannot name " + article(what) + " " + what);
      return false;
    }
    const auto [it, inserted] = names.emplace(name.text, &name);
    if (!inserted) {
      Diagnostic& d = a_.report(Code::kRedeclaration, name.range,
                                std::string(what) + " " + quoted(name.text) +
                                    " is already declared at " + a_.where(it->second->range));
      d.related.push_back({it->second->range, "first declared here"});
    }
    return inserted;
  }

  void add(SymbolKind kind, const ast::Name& name, ast::NodeId decl, ItemIndex index) {
    const SymbolId symbol = a_.model.add_symbol(Symbol{kind, name.text, decl, name.range});
    a_.model.add_occurrence(name.id, name.range, symbol);
    a_.declared_at[decl] = index;
    a_.declaration_symbol[decl] = symbol;
  }

  void check_variables(const std::vector<ast::Variable>& parameters,
                       const std::vector<ast::Variable>& externals) {
    std::set<std::string> seen;
    for (const auto* list : {&parameters, &externals}) {
      for (const ast::Variable& v : *list) {
        if (!seen.insert(v.name).second) {
          a_.report(Code::kDuplicateParameter, v.range,
                    quoted("$" + v.name) +
                        " is listed twice; each parameter and external "
                        "variable needs its own name");
        }
      }
    }
  }

  Analysis& a_;
  std::unordered_map<std::string, const ast::Name*> relations_;
  std::unordered_map<std::string, const ast::Name*> callables_;
  std::unordered_map<std::string, const ast::Name*> events_;
};

}  // namespace

std::string article(std::string_view noun) {
  return noun.empty() || std::string_view("aeiou").find(noun.front()) == std::string_view::npos
             ? "a"
             : "an";
}

std::string quoted(std::string_view text) { return "`" + std::string(text) + "`"; }

std::string Analysis::where(const SourceRange& range) const {
  if (!range.valid()) return "?";
  const Position p = program.sources.start_of(range);
  std::string at = std::to_string(p.line) + ":" + std::to_string(p.column);
  if (range.file != 0) at = program.sources.file(range.file).path + ":" + at;
  return at;
}

void collect_declarations(Analysis& analysis) { DeclarationCollector(analysis).run(); }

}  // namespace yagi::sema
