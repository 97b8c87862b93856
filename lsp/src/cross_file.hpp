#pragma once

// The programs a symbol lives in, across the workspace: the document's own program, and the
// program of every workspace file that includes the file declaring the symbol (directly or
// through other includes; from the workspace index and the open buffers, which win over the
// disk). References and rename search them all, so a fluent declared in `common.y` is found
// in `a.y` and `b.y` that both `@include "common.y"`.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "analysis.hpp"
#include "convert.hpp"
#include "workspace.hpp"
#include "workspace_index.hpp"

namespace yagi::lsp {

/// The identity of a symbol in every program that holds it: its kind, name and declaring
/// range (path and bytes). Globals are the same variable in every program by name.
struct SymbolKey {
  sema::SymbolKind kind = sema::SymbolKind::kFluent;
  std::string name;
  std::string path;
  ByteRange bytes;
};

SymbolKey key_of(const Analysis& analysis, const sema::Symbol& symbol);
/// The symbol of `analysis` that `key` names.
std::optional<sema::SymbolId> find_symbol(const Analysis& analysis, const SymbolKey& key);

struct ProgramSet {
  std::vector<const Analysis*> analyses;  // the document's first
  std::vector<std::unique_ptr<Analysis>> owned;
};

/// The document's program, then the programs of the workspace files that include the file
/// declaring `key` (at most `max_programs` in all; reaching it is logged).
ProgramSet programs_sharing(Workspace& workspace, const WorkspaceIndex& index,
                            const Document& document, const SymbolKey& key,
                            size_t max_programs = SIZE_MAX);

struct SymbolOccurrence {
  const SourceFile* file = nullptr;
  ByteRange bytes;
  bool declaration = false;
};

/// Every occurrence of `key` in `programs`, each once: the document's program first, in its
/// order (document order, includes where they stand), then what the other programs add.
std::vector<SymbolOccurrence> occurrences(const ProgramSet& programs, const SymbolKey& key);

/// textDocument/references over the workspace (`context.includeDeclaration` honoured), in at
/// most 1,000 programs. (Rename searches every program: a partial rename would break code.)
json workspace_references(Workspace& workspace, const WorkspaceIndex& index,
                          const Document& document, uint32_t offset, bool include_declaration,
                          Encoding encoding);

}  // namespace yagi::lsp
