#pragma once

// The printed form of relations (`F;` and --print-state): a valid YAGI assignment with the
// tuples in ascending order, `at = {<"Pk1", "Out">};`, `done = {};`, `door_open = {<>};`.

#include <string>

#include "program_info.hpp"
#include "yagi/runtime/state.hpp"

namespace yagi::runtime::engine {

std::string format_relation(const std::string& name, const TupleSet& tuples);
/// Every relation, one line each (newline-terminated), in declaration order.
std::string format_state(const ProgramInfo& info, const State& state);

}  // namespace yagi::runtime::engine
