#pragma once

// The YAGI side of the language server: registers the document and feature methods on a
// protocol dispatcher and maps each request onto the core, the formatter and the linter.

#include <chrono>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "commands.hpp"
#include "diagnostics.hpp"
#include "protocol/dispatcher.hpp"
#include "semantic_tokens.hpp"
#include "settings.hpp"
#include "workspace.hpp"
#include "workspace_index.hpp"

namespace yagi::lsp {

class Server {
 public:
  explicit Server(protocol::Dispatcher& dispatcher);

 private:
  json capabilities(const json& params, protocol::PositionEncoding encoding);
  void did_open(const json& params);
  void did_change(const json& params);
  void did_close(const json& params);
  /// Publishes every diagnostic of `document` (analysing it if needed).
  void publish(const Document& document);
  /// Publishes the syntax diagnostics of `document`'s current tree with the last published
  /// semantic and lint findings moved through the edits since, unless the syntax errors are
  /// the ones already shown (and no shown finding was `touched` by the edits); the full set follows
  /// after the debounce delay.
  void publish_syntax_now(const Document& document, bool touched);
  /// Sends `diagnostics` (in `document`'s current bytes) with the document's version.
  void send_diagnostics(const Document& document, const std::vector<LspDiagnostic>& diagnostics);
  /// Publishes `document` in full after the debounce delay (at once when the delay is 0).
  void schedule_publish(const Document& document);
  /// `initialized`: starts the workspace scan of the roots `initialize` named.
  void start_workspace_scan();
  /// workspace/didChangeWatchedFiles: updates the workspace index.
  void did_change_watched_files(const json& params);
  /// Republishes the open documents that include the file at `path` (it changed).
  void publish_dependents(const std::string& path);

  /// The open document a request names (InvalidParams when it is not open).
  Document& document(const json& params);
  /// The byte offset of params.position in `document`.
  uint32_t offset(const Document& document, const json& params) const;
  /// The bytes of params.range in `document`.
  ByteRange byte_range(const Document& document, const json& params) const;

  /// Applies settings (initializationOptions, didChangeConfiguration) and warns about keys
  /// that were ignored.
  void apply_settings(const SettingsUpdate& update);
  void did_change_configuration(const json& params);
  /// A window/showMessage warning, once per distinct lint configuration error.
  void report_config_error(const Analysis& analysis);

  protocol::Dispatcher& dispatcher_;
  Workspace workspace_;
  DocsLinks links_;
  Encoding encoding_ = Encoding::kUtf16;
  /// Debounce of semantic and lint diagnostics after an edit (initializationOptions
  /// `diagnosticsDelay`, in ms).
  std::chrono::milliseconds diagnostics_delay_{150};
  /// The diagnostics last published for each open document (by URI), kept in step with its
  /// edits.
  std::map<std::string, std::vector<LspDiagnostic>> published_;
  SemanticTokensCache semantic_tokens_;
  Settings settings_;
  std::string root_path_;                // the workspace root, for a relative lint.configPath
  std::set<std::string> config_errors_;  // the ones already shown
  Commands commands_{dispatcher_, workspace_};  // runs, evaluation, the shown state
  std::vector<std::string> workspace_roots_;    // from rootUri / workspaceFolders
  bool client_document_changes_ = false;        // WorkspaceEdit.documentChanges supported
  WorkspaceIndex index_;                        // last: its scan thread stops first
};

}  // namespace yagi::lsp
