#pragma once

// Syntactic structure around a byte offset, read from the concrete tree: the chain of
// enclosing nodes an editor's "expand selection" walks. Knows nothing of names' meaning.

#include <vector>

#include "yagi/source/source.hpp"
#include "yagi/syntax/syntax_tree.hpp"

namespace yagi::syntax {

/// The byte ranges of the nodes enclosing `offset`, innermost first: the token (name,
/// variable, literal, keyword or punctuation) at the offset, then each enclosing node, the
/// top-level item and finally the whole text. Each range strictly contains the one before it
/// (nodes with equal ranges appear once); zero-width (MISSING) nodes are skipped. A cursor
/// right behind a name or literal (`goto|(`) selects that name. An offset past the end of the
/// text is clamped to it.
std::vector<ByteRange> enclosing_ranges(const SyntaxTree& tree, uint32_t offset);

}  // namespace yagi::syntax
