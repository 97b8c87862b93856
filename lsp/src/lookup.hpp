#pragma once

// What the cursor stands on: the innermost resolved occurrence at a byte offset of the
// analysed document, and small helpers over the AST the features share.

#include <optional>
#include <string>

#include "analysis.hpp"
#include "yagi/ast/domain.hpp"

namespace yagi::lsp {

struct OccurrenceAt {
  ast::NodeId node = ast::kNoNode;
  SourceRange range;
  const sema::Symbol* symbol = nullptr;
  sema::SymbolId symbol_id = 0;
};

/// The occurrence covering `offset` (its end counts too, for a cursor right behind a name).
std::optional<OccurrenceAt> occurrence_at(const Analysis& analysis, uint32_t offset);

/// The range of a top-level item.
SourceRange item_range(const ast::Item& item);

}  // namespace yagi::lsp
