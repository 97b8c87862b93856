#pragma once

// What the engine needs to know about the program beyond the AST: relations by index in
// declaration order (the State's layout) with their column domains as hash sets, so that the
// domain check of every added tuple (spec 8.2) is a lookup.

#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "yagi/ast/ast.hpp"
#include "yagi/frontend/program.hpp"
#include "yagi/runtime/state.hpp"
#include "yagi/runtime/store.hpp"
#include "yagi/sema/model.hpp"

namespace yagi::runtime::engine {

struct ColumnDomain {
  bool any = false;                          // `String`
  std::vector<std::string> values;           // written order, ranges expanded
  std::unordered_set<std::string> contains;  // the same values, for lookups

  bool admits(const std::string& value) const { return any || contains.count(value) != 0; }
};

struct RelationInfo {
  const ast::RelationDecl* decl = nullptr;
  RelationIndex index = 0;
  std::vector<ColumnDomain> columns;

  const std::string& name() const { return decl->name.text; }
  size_t arity() const { return columns.size(); }
};

class ProgramInfo {
 public:
  ProgramInfo(const frontend::Program& program, const sema::SemanticModel& model);

  const frontend::Program& program() const { return program_; }
  const sema::SemanticModel& model() const { return model_; }
  const std::vector<RelationInfo>& relations() const { return relations_; }

  /// The relation a name occurrence refers to; an ExecError if it is not declared (the
  /// checker reports that statically, so this is a guard, not a feature).
  const RelationInfo& relation(const ast::Name& name) const;
  const RelationInfo* find_relation(std::string_view name) const;

  std::vector<RelationSchema> schema() const;

 private:
  const frontend::Program& program_;
  const sema::SemanticModel& model_;
  std::vector<RelationInfo> relations_;
  std::unordered_map<std::string, RelationIndex> by_name_;
};

}  // namespace yagi::runtime::engine
