#include "yagi/runtime/store.hpp"

#include <sqlite3.h>

#include <stdexcept>
#include <string_view>

// Schema (docs/store.md): `yagi_relations` maps each relation, by declaration position, to its
// table `rel_<position>_<name>`. The position makes table names unique even though SQLite
// compares identifiers case-insensitively (`Order` and `order` are two relations).

namespace yagi::runtime {

namespace {

[[noreturn]] void fail(sqlite3* db, std::string_view what) {
  throw std::runtime_error("sqlite store: " + std::string(what) + ": " +
                           (db != nullptr ? sqlite3_errmsg(db) : "out of memory"));
}

/// A prepared statement, finalized on every path (including exceptions).
class Statement {
 public:
  Statement(sqlite3* db, std::string_view sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql.data(), static_cast<int>(sql.size()), &stmt_, nullptr) !=
        SQLITE_OK) {
      fail(db, "cannot prepare '" + std::string(sql) + "'");
    }
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  void bind(int index, std::string_view text) {
    // SQLITE_TRANSIENT: SQLite copies the bytes, so the value may die before step().
    if (sqlite3_bind_text(stmt_, index, text.data(), static_cast<int>(text.size()),
                          SQLITE_TRANSIENT) != SQLITE_OK) {
      fail(db_, "cannot bind a value");
    }
  }
  void bind(int index, int64_t number) {
    if (sqlite3_bind_int64(stmt_, index, number) != SQLITE_OK) fail(db_, "cannot bind a value");
  }
  /// Steps once; true while there is a row.
  bool step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    fail(db_, "statement failed");
  }
  /// Runs a statement that returns no rows, ready to be bound again.
  void run() {
    step();
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
  }
  std::string text(int column) const {
    const auto* bytes = reinterpret_cast<const char*>(sqlite3_column_text(stmt_, column));
    return bytes == nullptr
               ? std::string()
               : std::string(bytes, static_cast<size_t>(sqlite3_column_bytes(stmt_, column)));
  }
  int64_t integer(int column) const { return sqlite3_column_int64(stmt_, column); }
  int columns() const { return sqlite3_column_count(stmt_); }

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

void exec(sqlite3* db, const char* sql) {
  char* message = nullptr;
  if (sqlite3_exec(db, sql, nullptr, nullptr, &message) != SQLITE_OK) {
    const std::string text = message != nullptr ? message : sqlite3_errmsg(db);
    sqlite3_free(message);
    throw std::runtime_error("sqlite store: '" + std::string(sql) + "' failed: " + text);
  }
}

/// An SQL identifier: identifiers cannot be bound as parameters, so they are quoted, with
/// every `"` doubled; that makes any NUL-free name safe.
std::string quote_identifier(std::string_view name) {
  std::string quoted = "\"";
  for (const char c : name) {
    if (c == '\0') throw std::runtime_error("sqlite store: a relation name contains NUL");
    quoted += c;
    if (c == '"') quoted += '"';
  }
  return quoted + "\"";
}

std::string table_name(size_t position, std::string_view relation) {
  return "rel_" + std::to_string(position) + "_" + std::string(relation);
}

/// Zero-arity relations have one column `present` holding at most one row (the empty tuple).
std::string create_table_sql(const std::string& table, size_t arity) {
  std::string sql = "CREATE TABLE " + quote_identifier(table) + " (";
  if (arity == 0) return sql + "present INTEGER NOT NULL UNIQUE CHECK (present = 1))";
  std::string columns;
  for (size_t i = 1; i <= arity; ++i) {
    sql += "c" + std::to_string(i) + " TEXT NOT NULL, ";
    columns += (i > 1 ? ", c" : "c") + std::to_string(i);
  }
  return sql + "UNIQUE (" + columns + "))";
}

std::string insert_sql(const std::string& table, size_t arity) {
  std::string sql = "INSERT INTO " + quote_identifier(table);
  if (arity == 0) return sql + " (present) VALUES (1)";
  sql += " VALUES (";
  for (size_t i = 1; i <= arity; ++i) sql += (i > 1 ? ", ?" : "?") + std::to_string(i);
  return sql + ")";
}

bool has_mapping_table(sqlite3* db) {
  Statement query(db, "SELECT 1 FROM sqlite_schema WHERE type = 'table' AND name = ?1");
  query.bind(1, std::string_view("yagi_relations"));
  return query.step();
}

/// Runs `body` inside BEGIN IMMEDIATE … COMMIT; on any exception rolls back and rethrows, so
/// the database keeps its last committed contents.
template <typename Body>
void in_transaction(sqlite3* db, Body&& body) {
  exec(db, "BEGIN IMMEDIATE");
  try {
    body();
    exec(db, "COMMIT");
  } catch (...) {
    sqlite3_exec(db, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

}  // namespace

SqliteStore::SqliteStore(const std::string& path) {
  if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) !=
      SQLITE_OK) {
    const std::string message = db_ != nullptr ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    throw std::runtime_error("sqlite store: cannot open '" + path + "': " + message);
  }
  try {
    sqlite3_busy_timeout(db_, 5000);  // a `sqlite3` CLI reading the file must not fail a run
    // WAL: a commit is atomic even if the process is killed mid-write, and NORMAL sync keeps
    // per-action commits cheap (only a power loss can lose the last commits, never corrupt).
    if (path != ":memory:") exec(db_, "PRAGMA journal_mode = WAL");
    exec(db_, "PRAGMA synchronous = NORMAL");
    if (!has_mapping_table(db_)) return;
    Statement query(db_, "SELECT name, arity, is_fact FROM yagi_relations ORDER BY position");
    while (query.step()) {
      relations_.push_back(RelationSchema{query.text(0), static_cast<size_t>(query.integer(1)),
                                          query.integer(2) != 0});
    }
  } catch (...) {
    sqlite3_close(db_);
    throw;
  }
}

SqliteStore::~SqliteStore() { sqlite3_close_v2(db_); }

void SqliteStore::declare(const std::vector<RelationSchema>& relations) {
  in_transaction(db_, [&] {
    // Drop the previous program's tables first: its relations may differ in name or arity.
    if (has_mapping_table(db_)) {
      std::vector<std::string> old_tables;
      Statement query(db_, "SELECT table_name FROM yagi_relations");
      while (query.step()) old_tables.push_back(query.text(0));
      for (const std::string& table : old_tables) {
        exec(db_, ("DROP TABLE IF EXISTS " + quote_identifier(table)).c_str());
      }
      exec(db_, "DROP TABLE yagi_relations");
    }
    exec(db_,
         "CREATE TABLE yagi_relations (position INTEGER PRIMARY KEY, name TEXT NOT NULL UNIQUE, "
         "table_name TEXT NOT NULL UNIQUE, arity INTEGER NOT NULL, is_fact INTEGER NOT NULL)");
    Statement record(db_,
                     "INSERT INTO yagi_relations (position, name, table_name, arity, is_fact) "
                     "VALUES (?1, ?2, ?3, ?4, ?5)");
    for (size_t position = 0; position < relations.size(); ++position) {
      const RelationSchema& relation = relations[position];
      const std::string table = table_name(position, relation.name);
      exec(db_, create_table_sql(table, relation.arity).c_str());
      record.bind(1, static_cast<int64_t>(position));
      record.bind(2, relation.name);
      record.bind(3, table);
      record.bind(4, static_cast<int64_t>(relation.arity));
      record.bind(5, static_cast<int64_t>(relation.is_fact ? 1 : 0));
      record.run();
    }
  });
  relations_ = relations;
}

void SqliteStore::commit(const State& state, const std::vector<RelationIndex>& changed) {
  if (changed.empty()) return;  // nothing to write: not even an empty transaction
  in_transaction(db_, [&] {
    for (const RelationIndex index : changed) {
      if (index >= relations_.size() || index >= state.size()) {
        throw std::runtime_error("sqlite store: commit of undeclared relation #" +
                                 std::to_string(index));
      }
      const RelationSchema& schema = relations_[index];
      const std::string table = table_name(index, schema.name);
      exec(db_, ("DELETE FROM " + quote_identifier(table)).c_str());
      Statement insert(db_, insert_sql(table, schema.arity));
      for (const Tuple& tuple : state.relation(index)) {
        if (tuple.size() != schema.arity) {
          throw std::runtime_error("sqlite store: relation " + schema.name + " has arity " +
                                   std::to_string(schema.arity) + ", got " + format_tuple(tuple));
        }
        for (size_t i = 0; i < tuple.size(); ++i) insert.bind(static_cast<int>(i + 1), tuple[i]);
        insert.run();
      }
    }
  });
}

TupleSet SqliteStore::read(RelationIndex relation) const {
  if (relation >= relations_.size()) {
    throw std::runtime_error("sqlite store: read of undeclared relation #" +
                             std::to_string(relation));
  }
  const RelationSchema& schema = relations_[relation];
  Statement query(db_, "SELECT * FROM " + quote_identifier(table_name(relation, schema.name)));
  TupleSet tuples;  // std::set with TupleLess: sorted by the value order, whatever SQL returns
  while (query.step()) {
    Tuple tuple;
    if (schema.arity > 0) {
      for (int column = 0; column < query.columns(); ++column) tuple.push_back(query.text(column));
    }
    tuples.insert(std::move(tuple));
  }
  return tuples;
}

}  // namespace yagi::runtime
