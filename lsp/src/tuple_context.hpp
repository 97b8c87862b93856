#pragma once

// Which relation column a cursor inside a tuple literal stands for: `<"a", |>` in
// `... in on`, `on += <...>`, `foreach <...> in on`. Drives the completion of domain values.

#include <optional>

#include "analysis.hpp"

namespace yagi::lsp {

struct TupleColumn {
  const ast::Tuple* tuple = nullptr;
  const ast::Name* relation = nullptr;
  size_t column = 0;
  /// The element the cursor is in, if any (its range is replaced by a chosen value).
  const ast::Atom* element = nullptr;
};

/// The innermost tuple of the document around `offset` whose relation is known.
std::optional<TupleColumn> tuple_column_at(const Analysis& analysis, uint32_t offset);

}  // namespace yagi::lsp
