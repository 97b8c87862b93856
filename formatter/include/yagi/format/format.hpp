#pragma once

// The YAGI formatter (docs/formatting.md): the concrete syntax tree of one file -> its text in
// the house style. Used by the `yagi-fmt` command and by the language server (whole-document
// and range formatting).
//
// Formatting only ever changes whitespace between tokens and drops redundant empty statements
// (`;`); every other token and every comment is printed exactly as written, in order (except
// that comments between `end` and its keyword, or between a section label and its `:`, move
// behind the closer or the colon). Before returning, the result is parsed again and checked:
// no syntax errors, the same AST (equal.hpp), the same comments. If a check fails the input is
// returned unchanged with status kRefused: that is a bug in the formatter, never the user's.

#include <cstdint>
#include <string>
#include <vector>

#include "yagi/diagnostics/diagnostic.hpp"
#include "yagi/source/source.hpp"
#include "yagi/syntax/syntax_tree.hpp"

namespace yagi::format {

struct FormatOptions {
  uint32_t indent = 2;           // spaces per indentation level
  uint32_t line_width = 100;     // set literals and domains break one element per line beyond it
  bool tolerate_errors = false;  // format the error-free top-level items of a broken file
  FileId file = 0;               // the file id put into the diagnostics' ranges
};

/// 1-based, inclusive line numbers, as in `--range START:END`.
struct LineRange {
  uint32_t first = 1;
  uint32_t last = 1;
};

/// Replace the input's bytes `range` with `new_text`. Ranges are in the input text.
struct Edit {
  ByteRange range;
  std::string new_text;
};

enum class Status {
  kFormatted,     // `text` is the formatted input (possibly identical to it)
  kSyntaxErrors,  // the input has syntax errors and tolerate_errors is off: nothing formatted
  kRefused,       // a safety check failed (a formatter bug) or the input is nested too deeply
};

struct FormatResult {
  Status status = Status::kFormatted;
  std::string text;            // the new text; the input itself unless kFormatted
  std::vector<Edit> edits;     // turn the input into `text`; empty when nothing changes
  DiagnosticList diagnostics;  // kSyntaxErrors: the syntax errors; kRefused: why

  bool ok() const { return status == Status::kFormatted; }
  bool changed() const { return !edits.empty(); }
};

/// Formats the whole text of `tree`.
FormatResult format_document(const syntax::SyntaxTree& tree, const FormatOptions& options);

/// Formats only the statements and top-level items that `lines` touches, widened to whole
/// statements (and further, to the enclosing statement, when a line holds more than the
/// selection). Everything outside stays byte for byte as it was.
FormatResult format_range(const syntax::SyntaxTree& tree, LineRange lines,
                          const FormatOptions& options);

/// Formats the top-level items that the bytes `range` of the input touch (an empty range: the
/// item it stands in or at either end of), through format_range() over their lines; nothing
/// when it touches none.
FormatResult format_items(const syntax::SyntaxTree& tree, ByteRange range,
                          const FormatOptions& options);

/// Convenience for callers holding text: parses it and formats the whole document.
FormatResult format_text(std::string text, const FormatOptions& options);

}  // namespace yagi::format
