#pragma once

// The YAGI side of the language server: registers the document and feature methods on a
// protocol dispatcher and maps each request onto the core, the formatter and the linter.

#include "commands.hpp"
#include "diagnostics.hpp"
#include "protocol/dispatcher.hpp"
#include "workspace.hpp"

namespace yagi::lsp {

class Server {
 public:
  explicit Server(protocol::Dispatcher& dispatcher);

 private:
  json capabilities(const json& params, protocol::PositionEncoding encoding);
  void did_open(const json& params);
  void did_change(const json& params);
  void did_close(const json& params);
  void publish(const Document& document);
  /// Republishes the open documents that include the file at `path` (it changed).
  void publish_dependents(const std::string& path);

  /// The open document a request names (InvalidParams when it is not open).
  Document& document(const json& params);
  /// The byte offset of params.position in `document`.
  uint32_t offset(const Document& document, const json& params) const;

  protocol::Dispatcher& dispatcher_;
  Workspace workspace_;
  DocsLinks links_;
  Encoding encoding_ = Encoding::kUtf16;
  Commands commands_{dispatcher_, workspace_};  // runs, evaluation, the shown state
};

}  // namespace yagi::lsp
