#pragma once

// One document analysed as the root of a program: loaded through an overlay of every open
// buffer (then the disk), resolved by the core and linted. Features and diagnostics read it.

#include <map>
#include <memory>
#include <optional>
#include <string>

#include "document.hpp"
#include "yagi/frontend/program.hpp"
#include "yagi/lint/lint.hpp"
#include "yagi/sema/model.hpp"

namespace yagi::lsp {

struct Analysis {
  frontend::Program program;
  sema::SemanticModel model;
  lint::LintResult lint;
  FileId file = 0;  // the document's file (the root)
  /// The lint configuration used (the given one, the nearest one, or the defaults).
  lint::LintConfig config;
  /// Why the configuration that should apply could not be used (the defaults were), or "".
  std::string config_error;
  const SourceFile& source() const { return program.sources.file(file); }
};

/// Analyses `document`; `open` are all open documents by path (the overlay).
/// `lint_config`: a configuration file to use instead of the nearest one (absolute path).
std::unique_ptr<Analysis> analyze(const Document& document,
                                  const std::map<std::string, const Document*>& open,
                                  const std::optional<std::string>& lint_config = std::nullopt);

}  // namespace yagi::lsp
