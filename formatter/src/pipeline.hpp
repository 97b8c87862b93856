#pragma once

// The steps every formatting request takes (format.cpp, range.cpp): decide whether the input
// may be formatted, print it, and accept an output only after the safety checks.

#include <optional>
#include <string>
#include <vector>

#include "comments.hpp"
#include "verify.hpp"
#include "writer.hpp"
#include "yagi/format/format.hpp"

namespace yagi::format {

struct Prepared {
  const syntax::SyntaxTree* tree;
  FormatOptions options;
  CommentTable comments;
  Snapshot before;
};

/// Analyses the input; nothing (and `result` filled in) when it must not be formatted.
std::optional<Prepared> prepare(const syntax::SyntaxTree& tree, const FormatOptions& options,
                                FormatResult& result);

struct Printed {
  std::string text;
  std::vector<Span> spans;  // with `record_spans` only
};

/// The whole input, formatted; nothing (and `result` filled in) when it nests too deeply.
std::optional<Printed> print(const Prepared& input, bool record_spans, FormatResult& result);

/// Runs the safety checks on `text`; on success makes it the result, with its edits.
void accept(const Prepared& input, std::string text, FormatResult& result);

/// One edit turning `before` into `after` (their common start and end left out), or none.
std::vector<Edit> minimal_edits(std::string_view before, std::string_view after);

}  // namespace yagi::format
