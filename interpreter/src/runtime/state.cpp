#include "yagi/runtime/state.hpp"

#include <functional>

namespace yagi::runtime {

namespace {

// Shared by every empty relation; the static's own reference keeps it from ever being
// changed in place.
const std::shared_ptr<TupleSet>& empty_relation() {
  static const auto empty = std::make_shared<TupleSet>();
  return empty;
}

/// A well-mixed hash of one tuple (splitmix64's finaliser over a combination of the values).
size_t hash_tuple(const Tuple& tuple) {
  const std::hash<std::string> hash_value;
  uint64_t h = tuple.size();
  for (const Value& value : tuple)
    h = (h ^ hash_value(value)) * 0x100000001b3ULL + 0x9e3779b97f4a7c15ULL;
  h ^= h >> 30;
  h *= 0xbf58476d1ce4e5b9ULL;
  h ^= h >> 27;
  h *= 0x94d049bb133111ebULL;
  h ^= h >> 31;
  return static_cast<size_t>(h);
}

/// A relation's hash is the sum of its tuples' hashes: independent of how the set was built,
/// and updated by one addition or subtraction per inserted or erased tuple.
size_t hash_relation(const TupleSet& relation) {
  size_t h = 0;
  for (const Tuple& tuple : relation) h += hash_tuple(tuple);
  return h;
}

}  // namespace

State::State(size_t relation_count)
    : relations_(relation_count, empty_relation()), hashes_(relation_count, 0) {}

void State::set(RelationIndex index, TupleSet tuples) {
  const size_t h = hash_relation(tuples);
  relations_.at(index) = std::make_shared<TupleSet>(std::move(tuples));
  hashes_[index] = h;
}

TupleSet& State::unshared(RelationIndex index) {
  std::shared_ptr<TupleSet>& relation = relations_.at(index);
  if (relation.use_count() != 1) relation = std::make_shared<TupleSet>(*relation);
  return *relation;
}

bool State::insert(RelationIndex index, const Tuple& tuple) {
  if (relations_.at(index)->count(tuple) != 0) return false;  // no copy for a no-op
  unshared(index).insert(tuple);
  hashes_[index] += hash_tuple(tuple);
  return true;
}

bool State::erase(RelationIndex index, const Tuple& tuple) {
  if (relations_.at(index)->count(tuple) == 0) return false;
  unshared(index).erase(tuple);
  hashes_[index] -= hash_tuple(tuple);
  return true;
}

RelationIndex State::add_relation() {
  relations_.push_back(empty_relation());
  hashes_.push_back(0);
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
