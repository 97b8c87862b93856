#pragma once

// Which call's argument list a byte offset stands in, read from the concrete tree's tokens so
// that it also works while the call is being typed (`goto("a", ` with no `)` yet, where error
// recovery leaves ERROR nodes). Purely syntactic: whether the name is an action is for the
// caller to decide.

#include <optional>
#include <string>

#include "yagi/source/source.hpp"
#include "yagi/syntax/syntax_tree.hpp"

namespace yagi::syntax {

struct CallContext {
  std::string name;            // the called identifier
  ByteRange name_range;        // where it is written
  ByteRange open_paren;        // the `(` of the argument list
  size_t active_argument = 0;  // the number of commas between the `(` and the offset
};

/// The innermost call `name(...)` whose argument list contains `offset` (after its `(`, and
/// not after its `)` when it has one; inside a string argument too). Commas inside a nested
/// tuple, set or group do not count for the call around it. nullopt outside any call and in
/// the parameter list of a declaration.
std::optional<CallContext> call_at(const SyntaxTree& tree, uint32_t offset);

}  // namespace yagi::syntax
