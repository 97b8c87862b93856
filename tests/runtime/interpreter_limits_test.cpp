// RunOptions limits: --max-steps, --timeout and cancellation stop any run, an infinite
// loop included, with a message naming the limit; and the choice mode: a seeded generator
// makes random runs reproducible.

#include <atomic>
#include <set>

#include "runtime_test_support.hpp"

using namespace yagi;

TEST_CASE("interpreter: --max-steps stops an infinite loop") {
  runtime::RunOptions options = test::first_choice();
  options.max_steps = 100;
  auto r = test::run_program(R"(
fluent f[String];
while true do f += {"x"}; end while
)",
                             options);
  REQUIRE_FALSE(r->outcome.ok);
  CHECK(r->message() == "stopped after 100 steps (--max-steps)");
  CHECK(r->interpreter->steps() == 100);
  CHECK(r->state() == "f = {<\"x\">};\n");
}

TEST_CASE("interpreter: each call() has its own step budget") {
  runtime::RunOptions options = test::first_choice();
  options.max_steps = 3;
  auto r = test::run_program(R"(
fluent f[String];
proc three() f += {"1"}; f += {"2"}; f += {"3"}; end proc
proc four() f += {"1"}; f += {"2"}; f += {"3"}; f += {"4"}; end proc
)",
                             options);
  REQUIRE(r->outcome.ok);
  CHECK(r->interpreter->call("three", {}).ok);
  CHECK(r->interpreter->call("three", {}).ok);
  const runtime::Outcome o = r->interpreter->call("four", {});
  REQUIRE_FALSE(o.ok);
  CHECK(o.failure->message == "stopped after 3 steps (--max-steps)");
  CHECK(r->interpreter->steps() == 9);
}

TEST_CASE("interpreter: --timeout stops an infinite loop") {
  runtime::RunOptions options = test::first_choice();
  options.timeout_seconds = 0.2;
  auto r = test::run_program(R"(
while true do $x = "spin"; end while
)",
                             options);
  REQUIRE_FALSE(r->outcome.ok);
  CHECK(r->message() == "timed out after 0.2 s (--timeout)");
}

TEST_CASE("interpreter: --timeout also bounds planning") {
  runtime::RunOptions options = test::first_choice();
  options.timeout_seconds = 0.8;
  options.search_max_states = 0;  // unlimited: only the clock stops it
  std::vector<runtime::SearchProgress> progress;
  options.progress = [&](const runtime::SearchProgress& p) { progress.push_back(p); };
  auto r = test::run_program(R"(
fluent f[String];
action a($x)
effect: f += {<$x>};
end action
search
  $n = "";
  while true do $n = $n + "1"; a($n); end while
end search
)",
                             options);
  REQUIRE_FALSE(r->outcome.ok);
  CHECK(r->message().rfind("search gave up: timed out after 0.8 s (--timeout)", 0) == 0);
  CHECK(r->state() == "f = {};\n");
  // Progress is reported about every 0.5 s while planning.
  REQUIRE_FALSE(progress.empty());
  CHECK(progress.front().expanded > 0);
  CHECK(progress.front().depth > 0);
  CHECK(progress.front().seconds >= 0.5);
}

TEST_CASE("interpreter: cancellation stops the run") {
  std::atomic<bool> cancel{true};
  runtime::RunOptions options = test::first_choice();
  options.cancel = &cancel;
  auto r = test::run_program("while true do $x = \"spin\"; end while\n", options);
  REQUIRE_FALSE(r->outcome.ok);
  CHECK(r->message() == "cancelled");
}

namespace {

const char* kRandomProgram = R"(
fluent out[String];
proc choices()
  pick <$x> from {"1", "2", "3", "4", "5", "6", "7", "8"} such $p = "p" + $x; out += {<$p>}; end pick
  choose out += {"c1"}; or out += {"c2"}; or out += {"c3"}; end choose
  pick <$y> from {"a", "b", "c", "d"} such $q = "q" + $y; out += {<$q>}; end pick
end proc
choices();
)";

std::string random_run(uint64_t seed) {
  runtime::RunOptions options;
  options.choice = runtime::ChoiceMode::kRandom;
  options.seed = seed;
  auto r = test::run_program(kRandomProgram, options);
  REQUIRE(r->outcome.ok);
  CHECK(r->interpreter->seed() == seed);
  return r->state();
}

}  // namespace

TEST_CASE("interpreter: the same seed makes the same choices") {
  CHECK(random_run(42) == random_run(42));
  CHECK(random_run(7) == random_run(7));
  std::set<std::string> outcomes;
  for (uint64_t seed = 0; seed < 30; ++seed) outcomes.insert(random_run(seed));
  CHECK(outcomes.size() > 5);  // 96 combinations: different seeds do choose differently
}

TEST_CASE("interpreter: search is deterministic whatever the online choice mode") {
  runtime::RunOptions options;
  options.choice = runtime::ChoiceMode::kRandom;
  options.seed = 12345;
  auto r = test::run_program(R"(
fluent f[String];
action a($x)
effect: f += {<$x>};
signal: "a " + $x;
end action
search
  pick <$x> from {"3", "1", "2"} such a($x); end pick
end search
)",
                             options);
  REQUIRE(r->outcome.ok);
  CHECK(r->system->signals() == std::vector<std::string>{"a 1"});
}
