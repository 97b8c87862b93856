// Interpreter::run_extension, the console's way to go on (spec 8.4: each input is
// independent): a program that extends the current one takes over the state, the globals, the
// step count and the choice generator, and only its new top-level statements run.

#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "runtime_test_support.hpp"
#include "yagi/runtime/store.hpp"

using namespace yagi;

namespace {

/// A console session in miniature: each input is appended to the text so far, and the whole
/// text is loaded again; the interpreter runs only the items the input added.
class Session {
 public:
  explicit Session(runtime::RunOptions options = test::first_choice()) {
    options.output = &output;
    options.trace = [this](const runtime::TraceEntry& e) { trace.push_back(e.action); };
    programs_.push_back(test::load_text(""));
    interpreter = std::make_unique<runtime::Interpreter>(
        *programs_.back()->program, programs_.back()->model, system, std::move(options));
  }

  runtime::Outcome input(const std::string& text) {
    const size_t first = programs_.back()->program->items.size();
    text_ += text;
    programs_.push_back(test::load_text(text_));
    return interpreter->run_extension(*programs_.back()->program, programs_.back()->model, first);
  }

  test::FakeSystem system;
  std::ostringstream output;
  std::vector<std::string> trace;
  std::unique_ptr<runtime::Interpreter> interpreter;

 private:
  std::string text_;
  std::vector<std::unique_ptr<test::Loaded>> programs_;
};

}  // namespace

TEST_CASE("run_extension: only the new statements run, on the state left before") {
  Session s;
  REQUIRE(s.input("fluent f[String];\naction add($x) effect: f += {<$x>}; end action\n").ok);
  REQUIRE(s.input("add(\"1\");\n$g = \"2\";\n").ok);
  REQUIRE(s.input("add($g);\nf;\n").ok);
  CHECK(s.trace == std::vector<std::string>{"add", "add"});
  CHECK(s.output.str() == "f = {<\"1\">, <\"2\">};\n");
  CHECK(s.interpreter->format_state() == "f = {<\"1\">, <\"2\">};\n");
  CHECK(s.interpreter->steps() == 3);  // two actions and the assignment
}

TEST_CASE("run_extension: relations declared later start empty, after the earlier ones") {
  Session s;
  REQUIRE(s.input("fluent f[String];\nf = {\"a\"};\n").ok);
  REQUIRE(s.input("fact g[String];\nfluent h[{\"x\"}];\nh += {\"x\"};\n").ok);
  CHECK(s.interpreter->format_state() == "f = {<\"a\">};\ng = {};\nh = {<\"x\">};\n");
}

TEST_CASE("run_extension: a failed input keeps what completed and the session goes on") {
  Session s;
  REQUIRE(s.input("fluent f[{\"1\", \"2\"}];\n").ok);
  const runtime::Outcome failed = s.input("f += {\"1\"};\ntest <\"2\"> in f;\nf += {\"2\"};\n");
  REQUIRE_FALSE(failed.ok);
  REQUIRE(failed.failure.has_value());
  CHECK(s.interpreter->format_state() == "f = {<\"1\">};\n");
  REQUIRE(s.input("f += {\"2\"};\n").ok);
  CHECK(s.interpreter->format_state() == "f = {<\"1\">, <\"2\">};\n");
}

TEST_CASE("run_extension: the limits apply to each call on its own") {
  runtime::RunOptions options = test::first_choice();
  options.max_steps = 2;
  Session s(options);
  REQUIRE(s.input("fluent f[String];\nf += {\"1\"};\nf += {\"2\"};\n").ok);
  REQUIRE(s.input("f += {\"3\"};\nf += {\"4\"};\n").ok);
  const runtime::Outcome o = s.input("f += {\"5\"};\nf += {\"6\"};\nf += {\"7\"};\n");
  REQUIRE_FALSE(o.ok);
  CHECK(o.failure->message == "stopped after 2 steps (--max-steps)");
  CHECK(s.interpreter->steps() == 6);
}

TEST_CASE("run_extension: the choice generator goes on as in one run") {
  const std::string declarations =
      "fluent f[{\"a\", \"b\", \"c\", \"d\"}];\nfluent seen[String];\n";
  const std::string pick = "pick <$x> from f such seen += {<$x>}; f -= {<$x>}; end pick\n";
  runtime::RunOptions options;  // random
  options.seed = 7;

  auto whole = test::run_program(
      declarations + "f = {\"a\", \"b\", \"c\", \"d\"};\n" + pick + pick + pick, options);
  REQUIRE(whole->outcome.ok);

  Session s(options);
  REQUIRE(s.input(declarations + "f = {\"a\", \"b\", \"c\", \"d\"};\n").ok);
  REQUIRE(s.input(pick).ok);
  REQUIRE(s.input(pick).ok);
  REQUIRE(s.input(pick).ok);
  CHECK(s.interpreter->format_state() == whole->state());
}

TEST_CASE("run_extension: a program that does not extend the current one is refused") {
  Session s;
  REQUIRE(s.input("fluent f[String];\nf = {\"a\"};\n").ok);
  auto other = test::load_text("fluent g[String];\ng = {\"b\"};\n");
  CHECK_THROWS_WITH_AS(s.interpreter->run_extension(*other->program, other->model, 0),
                       doctest::Contains("does not extend the current one"), std::invalid_argument);
  CHECK(s.interpreter->format_state() == "f = {<\"a\">};\n");
  auto narrower = test::load_text("fluent f[{\"a\"}];\n");
  CHECK_THROWS_AS(s.interpreter->run_extension(*narrower->program, narrower->model, 0),
                  std::invalid_argument);
  REQUIRE(s.input("f += {\"c\"};\n").ok);
  CHECK(s.interpreter->format_state() == "f = {<\"a\">, <\"c\">};\n");
}

TEST_CASE("run_extension: new relations are added to the store, old contents kept") {
  runtime::SqliteStore store(":memory:");
  runtime::RunOptions options = test::first_choice();
  options.store = &store;
  Session s(options);
  REQUIRE(s.input("fluent f[String];\nf = {\"a\"};\n").ok);
  CHECK(store.read(0) == runtime::TupleSet{{"a"}});
  REQUIRE(s.input("fluent g[String][String];\ng = {<\"k\", \"v\">};\n").ok);
  CHECK(store.read(0) == runtime::TupleSet{{"a"}});
  CHECK(store.read(1) == runtime::TupleSet{{"k", "v"}});
  REQUIRE(s.input("f += {\"b\"};\n").ok);
  CHECK(store.read(0) == runtime::TupleSet{{"a"}, {"b"}});
}
