#pragma once

// Whether a `.y` file is YAGI or Yacc/Bison (spec 1: `.y` collides with Yacc). The same
// heuristics as the VS Code extension (editors/vscode/src/detect.ts), reimplemented: any
// Bison marker at a line start (`%%`, `%{`, `%}`, `%token`, `%type`, ...) wins; otherwise a
// line that starts a YAGI declaration, directive, closer or YAGI-only statement (outside
// comments and strings) makes it YAGI. Only the first 64 KiB are looked at.

#include <string_view>

namespace yagi::lsp {

enum class DotYLanguage { kYagi, kBison, kUnknown };

DotYLanguage detect_dot_y_language(std::string_view text);

/// A file the workspace scan indexes: `.yagi` always, `.y` when detected as YAGI.
bool is_yagi_file(std::string_view path, std::string_view text);

}  // namespace yagi::lsp
