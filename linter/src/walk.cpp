#include "walk.hpp"

#include <variant>

namespace yagi::lint {

ast::NodeId Place::owner() const {
  if (action != nullptr) return action->id;
  if (procedure != nullptr) return procedure->id;
  if (event != nullptr) return event->id;
  return ast::kNoNode;
}

namespace {

class Walker {
 public:
  Walker(const sema::SemanticModel& model, Visitor& visitor) : model_(model), v_(visitor) {}

  void item(const ast::Item& item) {
    std::visit([&](const auto& node) { visit_item(node); }, item.node);
  }

 private:
  void visit_item(const ast::RelationDecl&) {}
  void visit_item(const ast::SenseDecl&) {}
  void visit_item(const ast::IncludeDirective&) {}

  void visit_item(const ast::Statement& s) {
    Place place;
    statement(s, nullptr, place);
  }

  void visit_item(const ast::ActionDecl& decl) {
    Place place;
    place.action = &decl;
    if (decl.precondition) {
      place.section = Section::kPrecondition;
      formula(*decl.precondition, place);
    }
    if (decl.effect) {
      place.section = Section::kEffect;
      block(*decl.effect, place);
    }
    if (decl.signal) {
      place.section = Section::kSignal;
      value(*decl.signal, place);
    }
  }

  void visit_item(const ast::ProcDecl& decl) {
    Place place;
    place.section = Section::kProcedure;
    place.procedure = &decl;
    block(decl.body, place);
  }

  void visit_item(const ast::EventDecl& decl) {
    Place place;
    place.section = Section::kEvent;
    place.event = &decl;
    block(decl.body, place);
  }

  void block(const ast::Block& b, const Place& place) {
    for (const ast::Statement& s : b.statements) statement(s, &b, place);
  }

  void statement(const ast::Statement& s, const ast::Block* parent, const Place& place) {
    using K = ast::Statement::Kind;
    v_.statement(s, parent, place);
    switch (s.kind) {
      case K::kCall:
        for (const ast::ValueExpr& argument : s.arguments) value(argument, place);
        break;
      case K::kFluentAssign:
        if (s.set_value) {
          const ast::RelationDecl* target = model_.relation(s.name.text);
          set(*s.set_value,
              s.assign_op == ast::AssignOp::kRemove ? TupleRole::kRemoved : TupleRole::kAdded,
              target, place);
        }
        break;
      case K::kVariableAssign:
        if (s.value) value(*s.value, place);
        break;
      case K::kQuery:
        v_.relation_read(s.name, place);
        break;
      case K::kTest:
      case K::kWhile:
      case K::kIf:
        if (s.condition) formula(*s.condition, place);
        break;
      case K::kForeach:
      case K::kPick:
        pattern(s.pattern, s.source.get(), place);
        break;
      case K::kSearch: {
        Place inner = place;
        inner.search = &s;
        block(s.body, inner);
        return;
      }
      case K::kChoose:
      case K::kEmpty:
        break;
    }
    block(s.body, place);
    if (s.else_body) block(*s.else_body, place);
    for (const ast::Block& b : s.branches) block(b, place);
  }

  void formula(const ast::Formula& f, const Place& place) {
    using K = ast::Formula::Kind;
    v_.formula(f, place);
    switch (f.kind) {
      case K::kMembership:
      case K::kExists:
      case K::kAll:
        pattern(f.pattern, f.source.get(), place);
        break;
      case K::kCompare:
        for (const ast::Operand* operand : {&f.lhs, &f.rhs}) {
          if (operand->value) value(*operand->value, place);
          if (operand->set) set(*operand->set, TupleRole::kOther, nullptr, place);
        }
        break;
      default:
        break;
    }
    if (f.left) formula(*f.left, place);
    if (f.right) formula(*f.right, place);
  }

  void pattern(const ast::Tuple& pattern, const ast::SetExpr* source, const Place& place) {
    const ast::RelationDecl* relation = nullptr;
    if (source != nullptr) {
      if (source->kind == ast::SetExpr::Kind::kRelation) {
        relation = model_.relation(source->relation.text);
      }
      set(*source, TupleRole::kOther, nullptr, place);
    }
    v_.tuple(pattern, TupleRole::kPattern, relation, place);
  }

  void set(const ast::SetExpr& s, TupleRole role, const ast::RelationDecl* target,
           const Place& place) {
    using K = ast::SetExpr::Kind;
    switch (s.kind) {
      case K::kRelation:
        v_.relation_read(s.relation, place);
        break;
      case K::kLiteral:
        for (const ast::Tuple& t : s.tuples) v_.tuple(t, role, target, place);
        break;
      case K::kUnion:
        if (s.left) set(*s.left, role, target, place);
        if (s.right) set(*s.right, role, target, place);
        break;
      case K::kDifference:
        if (s.left) set(*s.left, role, target, place);
        // What is subtracted is never added, whatever the left side does.
        if (s.right) {
          set(*s.right, role == TupleRole::kAdded ? TupleRole::kRemoved : role, target, place);
        }
        break;
    }
  }

  void value(const ast::ValueExpr& value, const Place& place) { v_.value(value, place); }

  const sema::SemanticModel& model_;
  Visitor& v_;
};

}  // namespace

void walk_program(const frontend::Program& program, const sema::SemanticModel& model,
                  Visitor& visitor) {
  Walker walker(model, visitor);
  for (const ast::Item* item : program.items) walker.item(*item);
}

}  // namespace yagi::lint
