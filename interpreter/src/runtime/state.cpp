#include "yagi/runtime/state.hpp"

#include <functional>

namespace yagi::runtime {

namespace {

const std::shared_ptr<const TupleSet>& empty_relation() {
  static const auto empty = std::make_shared<const TupleSet>();
  return empty;
}

/// Content hash of one relation. Tuples are visited in sorted order, so equal sets hash
/// equally however they were built.
size_t hash_relation(const TupleSet& relation) {
  const std::hash<std::string> hash_value;
  size_t r = relation.size();
  for (const Tuple& tuple : relation) {
    for (const Value& value : tuple) r = r * 1099511628211ULL ^ hash_value(value);
    r = r * 31 + tuple.size();
  }
  return r;
}

}  // namespace

State::State(size_t relation_count)
    : relations_(relation_count, empty_relation()),
      hashes_(relation_count, hash_relation(*empty_relation())) {}

void State::set(RelationIndex index, TupleSet tuples) {
  // Hashing here costs no more than building the set did, and keeps hash() independent of
  // the database size: search hashes every state it meets.
  const size_t h = hash_relation(tuples);
  relations_.at(index) = std::make_shared<const TupleSet>(std::move(tuples));
  hashes_[index] = h;
}

RelationIndex State::add_relation() {
  relations_.push_back(empty_relation());
  hashes_.push_back(hash_relation(*empty_relation()));
  return relations_.size() - 1;
}

bool operator==(const State& a, const State& b) {
  if (a.relations_.size() != b.relations_.size()) return false;
  for (size_t i = 0; i < a.relations_.size(); ++i) {
    if (a.relations_[i] == b.relations_[i]) continue;  // shared: equal without looking
    if (a.hashes_[i] != b.hashes_[i] || *a.relations_[i] != *b.relations_[i]) return false;
  }
  return true;
}

size_t State::hash() const {
  size_t h = relations_.size();
  for (const size_t r : hashes_) h = h * 1000003ULL ^ r;
  return h;
}

}  // namespace yagi::runtime
