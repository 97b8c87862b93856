#include <doctest/doctest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "backends_test_support.hpp"
#include "yagi/runtime/store.hpp"

namespace yagi::runtime {

namespace {

TupleSet tuples(std::initializer_list<Tuple> list) { return TupleSet(list.begin(), list.end()); }

std::vector<RelationIndex> all(const std::vector<RelationSchema>& schema) {
  std::vector<RelationIndex> indices;
  for (RelationIndex i = 0; i < schema.size(); ++i) indices.push_back(i);
  return indices;
}

/// Runs one query with the sqlite3 C API and returns the first column of every row, the way a
/// user inspecting the file would see it.
std::vector<std::string> query_column(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  REQUIRE(sqlite3_open(path.c_str(), &db) == SQLITE_OK);
  sqlite3_stmt* stmt = nullptr;
  REQUIRE_MESSAGE(sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt, nullptr) == SQLITE_OK,
                  sqlite3_errmsg(db));
  std::vector<std::string> rows;
  while (sqlite3_step(stmt) == SQLITE_ROW) {
    rows.emplace_back(reinterpret_cast<const char*>(sqlite3_column_text(stmt, 0)));
  }
  sqlite3_finalize(stmt);
  sqlite3_close(db);
  return rows;
}

}  // namespace

TEST_CASE("store: hostile relation names and values round trip verbatim") {
  const std::vector<RelationSchema> schema = {
      {"order", 2, false}, {"it's", 1, false}, {"say \"hi\"", 1, true}, {"select", 3, false}};
  const std::vector<std::string> hostile = {"'; DROP TABLE x; --",
                                            "\"quoted\"",
                                            "semi;colon",
                                            "SELECT * FROM yagi_relations",
                                            "",
                                            " spaced ",
                                            "Grüße, 日本語, 🤖",
                                            "line\nbreak\ttab",
                                            "007",
                                            "-0",
                                            "?1",
                                            "%_"};
  State state(schema.size());
  TupleSet order;
  for (size_t i = 0; i < hostile.size(); ++i) order.insert({hostile[i], std::to_string(i)});
  state.set(0, order);
  TupleSet single;
  for (const std::string& value : hostile) single.insert({value});
  state.set(1, single);
  state.set(2, single);
  state.set(3, tuples({{"a", "b", "c"}, {"'", "\"", ";"}}));

  SqliteStore store(":memory:");
  store.declare(schema);
  store.commit(state, all(schema));
  for (RelationIndex i = 0; i < schema.size(); ++i) {
    CHECK(store.read(i) == state.relation(i));
  }
}

TEST_CASE("store: NUL bytes, bytes that are not UTF-8 and SQL in names survive a file") {
  using namespace std::string_literals;
  const test::ScratchDir dir;
  const std::string path = dir.file("hostile.db");
  const std::vector<RelationSchema> schema = {{"x\"; DROP TABLE yagi_relations; --", 2, false},
                                              {"yagi_relations", 1, true},
                                              {"sqlite_master", 1, false}};
  const std::vector<std::string> values = {
      "a\0b"s, "\0"s, "\xff\xfe"s, "\xc3"s, "\xc0\xaf"s, "'\0'); DROP TABLE x; --"s, "é"s};
  State state(schema.size());
  TupleSet pairs;
  TupleSet single;
  for (size_t i = 0; i < values.size(); ++i) {
    pairs.insert({values[i], values[(i + 1) % values.size()]});
    single.insert({values[i]});
  }
  state.set(0, pairs);
  state.set(1, single);
  state.set(2, single);
  {
    SqliteStore store(path);
    store.declare(schema);
    store.commit(state, all(schema));
  }
  SqliteStore reopened(path);
  for (RelationIndex i = 0; i < schema.size(); ++i) CHECK(reopened.read(i) == state.relation(i));
  // What a reader sees: the names exactly, and the values' bytes (NUL included) exactly.
  CHECK(query_column(path, "SELECT name FROM yagi_relations ORDER BY position") ==
        std::vector<std::string>{"x\"; DROP TABLE yagi_relations; --", "yagi_relations",
                                 "sqlite_master"});
  sqlite3* db = nullptr;
  REQUIRE(sqlite3_open(path.c_str(), &db) == SQLITE_OK);
  sqlite3_stmt* stmt = nullptr;
  REQUIRE(sqlite3_prepare_v2(db, "SELECT c1 FROM \"rel_1_yagi_relations\"", -1, &stmt, nullptr) ==
          SQLITE_OK);
  std::set<std::string> stored;
  while (sqlite3_step(stmt) == SQLITE_ROW) {
    stored.emplace(static_cast<const char*>(sqlite3_column_blob(stmt, 0)),
                   static_cast<size_t>(sqlite3_column_bytes(stmt, 0)));
  }
  sqlite3_finalize(stmt);
  sqlite3_close(db);
  CHECK(stored == std::set<std::string>(values.begin(), values.end()));
}

TEST_CASE("store: relation names that differ only in case are separate tables") {
  // SQLite compares table names case-insensitively; the store must not.
  const std::vector<RelationSchema> schema = {
      {"Order", 1, false}, {"order", 1, false}, {"ORDER", 1, false}};
  State state(schema.size());
  state.set(0, tuples({{"upper first"}}));
  state.set(1, tuples({{"lower"}}));
  state.set(2, tuples({{"all caps"}, {"second"}}));
  SqliteStore store(":memory:");
  store.declare(schema);
  store.commit(state, all(schema));
  CHECK(store.read(0) == tuples({{"upper first"}}));
  CHECK(store.read(1) == tuples({{"lower"}}));
  CHECK(store.read(2) == tuples({{"all caps"}, {"second"}}));
}

TEST_CASE("store: zero-arity relations hold the empty tuple or nothing") {
  const std::vector<RelationSchema> schema = {{"done", 0, false}, {"started", 0, false}};
  State state(schema.size());
  state.set(0, tuples({Tuple{}}));
  SqliteStore store(":memory:");
  store.declare(schema);
  store.commit(state, all(schema));
  CHECK(store.read(0) == tuples({Tuple{}}));
  CHECK(store.read(1).empty());
  state.set(0, {});
  store.commit(state, {0});
  CHECK(store.read(0).empty());
}

TEST_CASE("store: reads come back sorted by the value order") {
  const std::vector<RelationSchema> schema = {{"f", 1, false}};
  State state(1);
  state.set(0, tuples({{"b"}, {"10"}, {"a"}, {"9"}, {"-3"}}));
  SqliteStore store(":memory:");
  store.declare(schema);
  store.commit(state, {0});
  std::vector<Tuple> read;
  for (const Tuple& tuple : store.read(0)) read.push_back(tuple);
  CHECK(read == std::vector<Tuple>{{"-3"}, {"9"}, {"10"}, {"a"}, {"b"}});
}

TEST_CASE("store: reopening a file reads back the last commit, and the schema is inspectable") {
  const test::ScratchDir dir;
  const std::string path = dir.file("run.db");
  const std::vector<RelationSchema> schema = {
      {"at", 2, false}, {"Order", 1, true}, {"order", 1, false}, {"done", 0, false}};
  {
    SqliteStore store(path);
    store.declare(schema);
    State state(schema.size());
    state.set(0, tuples({{"R1", "M1"}, {"R2", "it's"}}));
    state.set(1, tuples({{"x"}}));
    state.set(3, tuples({Tuple{}}));
    store.commit(state, all(schema));
    state.set(0, tuples({{"R1", "M2"}}));
    store.commit(state, {0});
  }
  SqliteStore reopened(path);
  CHECK(reopened.read(0) == tuples({{"R1", "M2"}}));
  CHECK(reopened.read(1) == tuples({{"x"}}));
  CHECK(reopened.read(2).empty());
  CHECK(reopened.read(3) == tuples({Tuple{}}));
  CHECK_THROWS_AS(reopened.read(4), std::runtime_error);

  CHECK(query_column(path, "SELECT table_name FROM yagi_relations ORDER BY position") ==
        std::vector<std::string>{"rel_0_at", "rel_1_Order", "rel_2_order", "rel_3_done"});
  CHECK(query_column(path, "SELECT c2 FROM rel_0_at") == std::vector<std::string>{"M2"});
  // The UNIQUE constraint over all columns: no duplicate rows, even written by hand.
  sqlite3* db = nullptr;
  REQUIRE(sqlite3_open(path.c_str(), &db) == SQLITE_OK);
  CHECK(sqlite3_exec(db, "INSERT INTO rel_0_at VALUES ('R1', 'M2')", nullptr, nullptr, nullptr) ==
        SQLITE_CONSTRAINT);
  CHECK(sqlite3_exec(db, "INSERT INTO rel_3_done VALUES (1)", nullptr, nullptr, nullptr) ==
        SQLITE_CONSTRAINT);
  sqlite3_close(db);
}

TEST_CASE("store: a failing commit leaves the previous contents") {
  const std::vector<RelationSchema> schema = {{"a", 1, false}, {"b", 2, false}};
  SqliteStore store(":memory:");
  store.declare(schema);
  State state(schema.size());
  state.set(0, tuples({{"old a"}}));
  state.set(1, tuples({{"old", "b"}}));
  store.commit(state, all(schema));

  State bad = state;
  bad.set(0, tuples({{"new a"}}));
  bad.set(1, tuples({{"wrong arity"}}));  // written after `a`: the whole commit must roll back
  CHECK_THROWS_WITH_AS(store.commit(bad, all(schema)), doctest::Contains("arity"),
                       std::runtime_error);
  CHECK(store.read(0) == tuples({{"old a"}}));
  CHECK(store.read(1) == tuples({{"old", "b"}}));
  CHECK_THROWS_AS(store.commit(state, {7}), std::runtime_error);

  // The store is still usable afterwards.
  state.set(0, tuples({{"next a"}}));
  store.commit(state, {0});
  CHECK(store.read(0) == tuples({{"next a"}}));
}

TEST_CASE("store: declare replaces an earlier program's schema") {
  const test::ScratchDir dir;
  const std::string path = dir.file("reuse.db");
  {
    SqliteStore store(path);
    store.declare({{"x", 1, false}, {"y", 2, false}});
    State state(2);
    state.set(0, tuples({{"1"}}));
    store.commit(state, {0, 1});
  }
  SqliteStore store(path);
  store.declare({{"x", 3, false}});
  CHECK(store.read(0).empty());
  CHECK(query_column(path, "SELECT name FROM sqlite_schema WHERE type = 'table' ORDER BY name") ==
        std::vector<std::string>{"rel_0_x", "yagi_relations"});
}

TEST_CASE("store: a file that is not a database is a clear error") {
  const test::ScratchDir dir;
  const std::string path = dir.write("text.db", std::string(4096, 'x'));
  CHECK_THROWS_WITH_AS(SqliteStore{path}, doctest::Contains("not a database"), std::runtime_error);
}

TEST_CASE("store: a process killed mid-run leaves the last completed commit") {
  const test::ScratchDir dir;
  const std::string path = dir.file("killed.db");
  const std::vector<RelationSchema> schema = {{"a", 1, false}, {"b", 1, false}};
  {
    SqliteStore store(path);
    store.declare(schema);
  }
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    // Commits forever: each commit writes the same counter to both relations.
    try {
      SqliteStore store(path);
      State state(schema.size());
      for (uint64_t i = 0;; ++i) {
        state.set(0, tuples({{std::to_string(i)}}));
        state.set(1, tuples({{std::to_string(i)}}));
        store.commit(state, {0, 1});
      }
    } catch (...) {
      _exit(1);
    }
  }
  // Kill it in the middle of its commits: once the first one is visible, after a little more.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (SqliteStore(path).read(0).empty() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  CHECK(WIFSIGNALED(status));
  SqliteStore store(path);
  const TupleSet a = store.read(0);
  CHECK(a.size() == 1);
  CHECK(store.read(1) == a);
}

}  // namespace yagi::runtime
