#include "program_info.hpp"

#include <variant>

#include "exec_error.hpp"

namespace yagi::runtime::engine {

ProgramInfo::ProgramInfo(const frontend::Program& program, const sema::SemanticModel& model)
    : program_(program), model_(model) {
  for (const ast::Item* item : program.items) {
    const auto* decl = std::get_if<ast::RelationDecl>(&item->node);
    // A redeclaration is a static error; keep the first so indices stay those of the checker.
    if (decl == nullptr || by_name_.count(decl->name.text) != 0) continue;
    RelationInfo info;
    info.decl = decl;
    info.index = relations_.size();
    for (const ast::Domain& domain : decl->columns) {
      ColumnDomain column;
      column.any = domain.is_string;
      for (const ast::DomainValue& value : domain.values) {
        if (column.contains.insert(value.text).second) column.values.push_back(value.text);
      }
      info.columns.push_back(std::move(column));
    }
    by_name_.emplace(decl->name.text, info.index);
    relations_.push_back(std::move(info));
  }
}

const RelationInfo* ProgramInfo::find_relation(std::string_view name) const {
  const auto it = by_name_.find(std::string(name));
  return it == by_name_.end() ? nullptr : &relations_[it->second];
}

const RelationInfo& ProgramInfo::relation(const ast::Name& name) const {
  const RelationInfo* info = find_relation(name.text);
  if (info == nullptr) fail("\"" + name.text + "\" is not a declared fluent or fact", name.range);
  return *info;
}

std::vector<RelationSchema> ProgramInfo::schema() const {
  std::vector<RelationSchema> schema;
  schema.reserve(relations_.size());
  for (const RelationInfo& info : relations_) {
    schema.push_back(RelationSchema{info.name(), info.arity(), info.decl->is_fact});
  }
  return schema;
}

}  // namespace yagi::runtime::engine
