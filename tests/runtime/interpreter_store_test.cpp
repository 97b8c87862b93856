// The store of record (spec 8.1): the interpreter declares every relation and commits after
// each completed step, so after a failure the database holds the last completed state.

#include "runtime_test_support.hpp"
#include "yagi/runtime/store.hpp"

using namespace yagi;

TEST_CASE("interpreter: the store reflects the last completed step") {
  runtime::SqliteStore store(":memory:");
  runtime::RunOptions options = test::first_choice();
  options.store = &store;
  auto r = test::run_program(R"(
fluent f[String];
fact g[String][String];
g = {<"k", "v">};
action add($x)
effect: f += {<$x>};
end action
add("1");
add("2");
f;
)",
                             options);
  REQUIRE(r->outcome.ok);
  CHECK(store.read(0) == runtime::TupleSet{{"1"}, {"2"}});
  CHECK(store.read(1) == runtime::TupleSet{{"k", "v"}});
}

TEST_CASE("interpreter: after a failed action the store holds the state before it") {
  runtime::SqliteStore store(":memory:");
  runtime::RunOptions options = test::first_choice();
  options.store = &store;
  auto r = test::run_program(R"(
fluent f[{"1", "2"}];
action add($x)
effect: f += {<$x>};
end action
add("1");
add("3");
)",
                             options);
  REQUIRE_FALSE(r->outcome.ok);
  CHECK(store.read(0) == runtime::TupleSet{{"1"}});
  CHECK(r->state() == "f = {<\"1\">};\n");
}
