#include "format.hpp"

namespace yagi::runtime::engine {

std::string format_relation(const std::string& name, const TupleSet& tuples) {
  std::string out = name + " = {";
  bool first = true;
  for (const Tuple& tuple : tuples) {  // a TupleSet is ordered by compare_tuples
    if (!first) out += ", ";
    first = false;
    out += format_tuple(tuple);
  }
  return out + "};";
}

std::string format_state(const ProgramInfo& info, const State& state) {
  std::string out;
  for (const RelationInfo& relation : info.relations()) {
    out += format_relation(relation.name(), state.relation(relation.index));
    out += '\n';
  }
  return out;
}

}  // namespace yagi::runtime::engine
