#pragma once

// workspace/executeCommand: yagi.run, yagi.stop, yagi.evaluate and yagi.state (the shapes are
// in docs/lsp.md), with the run settings (`run`, `workspaceTrusted` of settings.hpp), and the
// state features show (the last run's final state, else the initial state).

#include <memory>
#include <optional>
#include <string>

#include "program_state.hpp"
#include "protocol/dispatcher.hpp"
#include "run_manager.hpp"
#include "settings.hpp"
#include "workspace.hpp"

namespace yagi::lsp {

class Commands {
 public:
  /// Registers workspace/executeCommand on `dispatcher`.
  Commands(protocol::Dispatcher& dispatcher, Workspace& workspace);

  /// The command names, for executeCommandProvider.commands.
  static json names();

  /// Reads the client's capabilities (window.workDoneProgress).
  void initialize(const json& params, Encoding encoding);
  /// The server's settings changed: `run` and `workspaceTrusted` are read from them.
  void configure(const Settings& settings) { settings_ = settings; }

  /// The state hover shows for `document`.
  StateLookup state_for(const Document& document);

 private:
  void execute(const json& params, const std::shared_ptr<protocol::PendingRequest>& reply);
  void run(const json& arguments, const json& params,
           const std::shared_ptr<protocol::PendingRequest>& reply);
  json evaluate(const json& arguments);
  json state(const json& arguments);
  Document& document(const json& arguments);

  protocol::Dispatcher& dispatcher_;
  Workspace& workspace_;
  Settings settings_;
  bool client_progress_ = false;  // capabilities.window.workDoneProgress
  Encoding encoding_ = Encoding::kUtf16;
  ProgramStates states_;
  RunManager runs_;  // last member: its worker is joined first on destruction
};

}  // namespace yagi::lsp
