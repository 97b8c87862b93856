#pragma once

// The state (spec 8.1): the contents of every relation. Relations are immutable, sorted
// tuple sets shared between states; changing a relation replaces only that relation, so a
// search node costs one pointer per relation plus the relations its actions changed — never a
// copy of the whole database. SQLite (store.hpp) is the store of record that online
// execution writes through to.

#include <cstddef>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "yagi/runtime/value.hpp"

namespace yagi::runtime {

using TupleSet = std::set<Tuple, TupleLess>;

/// Index of a relation, in declaration order.
using RelationIndex = size_t;

class State {
 public:
  State() = default;
  explicit State(size_t relation_count);

  size_t size() const { return relations_.size(); }
  const TupleSet& relation(RelationIndex index) const { return *relations_.at(index); }
  /// Replaces one relation; other relations stay shared with the states this was copied from.
  void set(RelationIndex index, TupleSet tuples);
  /// Adds one tuple; false when it was already there. Copy-on-write: the relation is copied
  /// first only when another state shares it, so repeated small changes to a relation this
  /// state owns cost O(log n), not O(n).
  bool insert(RelationIndex index, const Tuple& tuple);
  /// Removes one tuple; false when it was not there. Copy-on-write like insert().
  bool erase(RelationIndex index, const Tuple& tuple);
  /// Adds an (initially empty) relation at the end; returns its index.
  RelationIndex add_relation();

  /// Equal contents (cheap when relations are shared).
  friend bool operator==(const State& a, const State& b);
  /// A hash of the contents, for duplicate-state pruning in search. O(relations): each
  /// relation's hash is kept up to date as it changes (a sum of tuple hashes, so insert()
  /// and erase() adjust it in O(1)).
  size_t hash() const;

 private:
  TupleSet& unshared(RelationIndex index);

  // A relation is changed in place only while no other state shares it (use_count() == 1).
  std::vector<std::shared_ptr<TupleSet>> relations_;
  std::vector<size_t> hashes_;  // hashes_[i] is the content hash of *relations_[i]
};

}  // namespace yagi::runtime
