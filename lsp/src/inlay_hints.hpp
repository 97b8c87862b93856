#pragma once

// textDocument/inlayHint: the parameter names of actions and procedures at their call sites
// (`goto(/*$from:*/ "a", …)`), for the arguments in the requested range.

#include "analysis.hpp"
#include "convert.hpp"

namespace yagi::lsp {

/// Hints (label `$name:`, kind Parameter, paddingRight) before every argument of a call of a
/// declared action or procedure in the document of `analysis` that starts inside the byte
/// range `range` (its end included); none for an argument that is the variable of the
/// parameter's name already.
json inlay_hints(const Analysis& analysis, ByteRange range, Encoding encoding);

}  // namespace yagi::lsp
