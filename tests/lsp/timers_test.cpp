#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "diagnostics.hpp"
#include "protocol/timers.hpp"

using yagi::ByteRange;
using yagi::lsp::ByteEdit;
using yagi::lsp::shift_through;
using yagi::lsp::protocol::Timers;
using namespace std::chrono_literals;

TEST_CASE("timers run what is due, earliest first, and rescheduling a key replaces it") {
  Timers timers;
  std::vector<std::string> ran;
  CHECK_FALSE(timers.next_deadline());
  timers.schedule("b", 20ms, [&] { ran.push_back("b"); });
  timers.schedule("a", 10ms, [&] { ran.push_back("a"); });
  timers.schedule("late", 1h, [&] { ran.push_back("late"); });
  timers.schedule("a", 15ms, [&] { ran.push_back("a2"); });  // replaces the first "a"
  CHECK(timers.pending("a"));
  timers.run_due(Timers::Clock::now());
  CHECK(ran.empty());
  timers.run_due(Timers::Clock::now() + 30ms);
  CHECK(ran == std::vector<std::string>{"a2", "b"});
  CHECK(timers.pending("late"));
  timers.cancel("late");
  CHECK_FALSE(timers.next_deadline());
}

TEST_CASE("a due task may schedule another one, which runs when it is due") {
  Timers timers;
  int runs = 0;
  timers.schedule("x", 0ms, [&] {
    ++runs;
    timers.schedule("x", 0ms, [&] { ++runs; });
  });
  timers.run_due(Timers::Clock::now() + 1ms);
  CHECK(runs >= 1);
  timers.run_due(Timers::Clock::now() + 1ms);
  CHECK(runs == 2);
}

TEST_CASE("published diagnostics follow edits and are dropped where the edit touches them") {
  const ByteEdit insert_before{2, 2, 7};  // 5 bytes inserted at offset 2
  CHECK(shift_through(ByteRange{10, 12}, insert_before) == ByteRange{15, 17});
  CHECK(shift_through(ByteRange{0, 1}, insert_before) == ByteRange{0, 1});
  CHECK(shift_through(ByteRange{0, 2}, insert_before) == ByteRange{0, 2});  // ends where it begins
  CHECK_FALSE(shift_through(ByteRange{1, 4}, insert_before));               // straddles it
  const ByteEdit remove{4, 9, 4};                                           // bytes 4..9 deleted
  CHECK(shift_through(ByteRange{9, 11}, remove) == ByteRange{4, 6});
  CHECK_FALSE(shift_through(ByteRange{5, 6}, remove));
  CHECK_FALSE(shift_through(ByteRange{3, 5}, remove));
  CHECK_FALSE(shift_through(ByteRange{4, 4}, ByteEdit{4, 4, 6}));  // empty range at the insertion
}
