#pragma once

// The SQLite store of record (spec 8.1): one table per relation, one column per argument, no
// duplicate rows; only prepared statements with bound parameters, so any value is stored
// verbatim and any relation name works (`order`, `Order`, `it's`). docs/store.md documents
// the schema. Online execution commits each completed action (or top-level statement) in one
// transaction, so an interrupted run leaves the database at the last completed step.

#include <memory>
#include <string>
#include <vector>

#include "yagi/runtime/state.hpp"

struct sqlite3;

namespace yagi::runtime {

struct RelationSchema {
  std::string name;
  size_t arity = 0;
  bool is_fact = false;
};

class SqliteStore {
 public:
  /// Opens (creating if needed) the database at `path`; ":memory:" for a private one. Throws
  /// std::runtime_error with SQLite's message on failure.
  explicit SqliteStore(const std::string& path);
  ~SqliteStore();
  SqliteStore(const SqliteStore&) = delete;
  SqliteStore& operator=(const SqliteStore&) = delete;

  /// Creates (or empties) one table per relation, in order, and records the schema.
  void declare(const std::vector<RelationSchema>& relations);
  /// Writes the listed relations of `state` in one transaction.
  void commit(const State& state, const std::vector<RelationIndex>& changed);
  /// Reads a relation back, sorted.
  TupleSet read(RelationIndex relation) const;

 private:
  sqlite3* db_ = nullptr;
  std::vector<RelationSchema> relations_;
};

}  // namespace yagi::runtime
