#include "yagi/sema/model.hpp"

#include <algorithm>

namespace yagi::sema {

bool is_variable_kind(SymbolKind kind) {
  switch (kind) {
    case SymbolKind::kParameter:
    case SymbolKind::kExternal:
    case SymbolKind::kLocal:
    case SymbolKind::kGlobal:
    case SymbolKind::kBinder:
      return true;
    default:
      return false;
  }
}

namespace {

template <typename Map>
auto find_in(const Map& map, std::string_view name) -> typename Map::mapped_type {
  const auto it = map.find(std::string(name));
  return it == map.end() ? nullptr : it->second;
}

}  // namespace

const ast::RelationDecl* SemanticModel::relation(std::string_view name) const {
  return find_in(relations_, name);
}
const ast::ActionDecl* SemanticModel::action(std::string_view name) const {
  return find_in(actions_, name);
}
const ast::ProcDecl* SemanticModel::procedure(std::string_view name) const {
  return find_in(procedures_, name);
}
const ast::EventDecl* SemanticModel::event(std::string_view name) const {
  return find_in(events_, name);
}

const Symbol* SemanticModel::resolve(ast::NodeId occurrence) const {
  const auto it = occurrences_.find(occurrence);
  return it == occurrences_.end() ? nullptr : &symbols_.at(it->second.symbol);
}

std::vector<ast::NodeId> SemanticModel::occurrences(SymbolId symbol) const {
  std::vector<std::pair<SourceRange, ast::NodeId>> found;
  if (symbol < by_symbol_.size()) {
    for (ast::NodeId id : by_symbol_[symbol]) found.emplace_back(occurrences_.at(id).range, id);
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) {
    return std::pair(a.first.file, a.first.bytes.begin) <
           std::pair(b.first.file, b.first.bytes.begin);
  });
  std::vector<ast::NodeId> ids;
  ids.reserve(found.size());
  for (const auto& entry : found) ids.push_back(entry.second);
  return ids;
}

const SourceRange* SemanticModel::occurrence_range(ast::NodeId occurrence) const {
  const auto it = occurrences_.find(occurrence);
  return it == occurrences_.end() ? nullptr : &it->second.range;
}

SymbolId SemanticModel::add_symbol(Symbol symbol) {
  symbols_.push_back(std::move(symbol));
  by_symbol_.emplace_back();
  return static_cast<SymbolId>(symbols_.size() - 1);
}

void SemanticModel::add_occurrence(ast::NodeId occurrence, SourceRange range, SymbolId symbol) {
  const auto [it, inserted] = occurrences_.emplace(occurrence, Occurrence{range, symbol});
  if (inserted) by_symbol_.at(symbol).push_back(occurrence);
}

void SemanticModel::set_relation(const std::string& name, const ast::RelationDecl* decl) {
  relations_.emplace(name, decl);
}
void SemanticModel::set_action(const std::string& name, const ast::ActionDecl* decl) {
  actions_.emplace(name, decl);
}
void SemanticModel::set_procedure(const std::string& name, const ast::ProcDecl* decl) {
  procedures_.emplace(name, decl);
}
void SemanticModel::set_event(const std::string& name, const ast::EventDecl* decl) {
  events_.emplace(name, decl);
}

}  // namespace yagi::sema
