#pragma once

// textDocument/hover: the declaration's signature, the domain of each column, the doc comment;
// with a state (program_state.hpp), a relation's current value as a table and the truth value
// of the condition under the cursor (if, while, test, precondition) with its witnesses.

#include "analysis.hpp"
#include "convert.hpp"
#include "program_state.hpp"

namespace yagi::lsp {

/// The Hover result (null when the cursor is on nothing resolved and on no condition).
/// `state` null: no values (as `--check` without a state).
json hover(const Analysis& analysis, uint32_t offset, Encoding encoding,
           const StateLookup* state = nullptr);

/// A relation's tuples as a Markdown table (at most `max_rows` rows, then a count).
std::string value_table(const runtime::TupleSet& tuples, size_t arity, size_t max_rows = 50);

}  // namespace yagi::lsp
