#pragma once

// workspace/executeCommand: yagi.run, yagi.stop, yagi.evaluate and yagi.state (the shapes are
// in docs/lsp.md), the run settings (initializationOptions.run, workspaceTrusted) and the
// state features show (the last run's final state, else the initial state).

#include <memory>
#include <optional>
#include <string>

#include "program_state.hpp"
#include "protocol/dispatcher.hpp"
#include "run_manager.hpp"
#include "workspace.hpp"

namespace yagi::lsp {

struct RunSettings {
  std::string backend;           // "" = the scenario beside the file, else console
  std::optional<uint64_t> seed;  // absent: a random seed per run
  bool choose_first = false;
  bool trusted = true;
  bool client_progress = false;  // capabilities.window.workDoneProgress
};

class Commands {
 public:
  /// Registers workspace/executeCommand on `dispatcher`.
  Commands(protocol::Dispatcher& dispatcher, Workspace& workspace);

  /// The command names, for executeCommandProvider.commands.
  static json names();

  /// Reads initializationOptions.run and .workspaceTrusted and the client's capabilities.
  void initialize(const json& params, Encoding encoding);
  /// Applies settings in the initializationOptions shape (workspace/didChangeConfiguration).
  void configure(const json& settings);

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
  RunSettings settings_;
  Encoding encoding_ = Encoding::kUtf16;
  ProgramStates states_;
  RunManager runs_;  // last member: its worker is joined first on destruction
};

}  // namespace yagi::lsp
