#include "commands.hpp"

#include <filesystem>
#include <random>

#include "yagi/frontend/expression.hpp"
#include "yagi/runtime/system_interface.hpp"

namespace yagi::lsp {
namespace {

using protocol::ErrorCode;
using protocol::RequestError;

const json& argument_object(const json& params) {
  static const json empty = json::object();
  if (!params.contains("arguments")) return empty;
  const json& arguments = params["arguments"];
  if (!arguments.is_array() || arguments.size() > 1 ||
      (!arguments.empty() && !arguments[0].is_object())) {
    throw RequestError(ErrorCode::kInvalidParams, "arguments must be [ {…} ]: one object");
  }
  return arguments.empty() ? empty : arguments[0];
}

json tuples_json(const runtime::TupleSet& tuples) {
  json out = json::array();
  for (const runtime::Tuple& tuple : tuples) out.push_back(tuple);
  return out;
}

/// `sim:relative.json` names a file beside the program.
std::string resolve_backend(const std::string& spec, const std::string& program_path) {
  if (!spec.starts_with("sim:")) return spec;
  const std::filesystem::path file(spec.substr(4));
  if (file.is_absolute() || program_path.empty() || program_path.front() != '/') return spec;
  return "sim:" + (std::filesystem::path(program_path).parent_path() / file).string();
}

}  // namespace

Commands::Commands(protocol::Dispatcher& dispatcher, Workspace& workspace)
    : dispatcher_(dispatcher), workspace_(workspace), runs_(dispatcher) {
  dispatcher_.on_deferred_request(
      "workspace/executeCommand",
      [this](const json& params, std::shared_ptr<protocol::PendingRequest> reply) {
        execute(params, reply);
      });
}

json Commands::names() {
  return json::array({"yagi.run", "yagi.stop", "yagi.evaluate", "yagi.state"});
}

void Commands::initialize(const json& params, Encoding encoding) {
  encoding_ = encoding;
  const json capabilities = params.value("capabilities", json::object());
  if (capabilities.is_object() && capabilities.contains("window") &&
      capabilities["window"].is_object()) {
    client_progress_ = capabilities["window"].value("workDoneProgress", false) == true;
  }
}

Document& Commands::document(const json& arguments) {
  if (!arguments.contains("uri") || !arguments["uri"].is_string()) {
    throw RequestError(ErrorCode::kInvalidParams, "arguments.uri is missing");
  }
  const std::string uri = arguments["uri"].get<std::string>();
  Document* doc = workspace_.find(uri);
  if (doc == nullptr) throw RequestError(ErrorCode::kInvalidParams, "document not open: " + uri);
  return *doc;
}

StateLookup Commands::state_for(const Document& document) {
  const Analysis& analysis = workspace_.analysis(document);
  return states_.state(document.uri(), analysis, workspace_.generation(),
                       runs_.last_run(document.uri()));
}

void Commands::execute(const json& params, const std::shared_ptr<protocol::PendingRequest>& reply) {
  if (!params.is_object() || !params.contains("command") || !params["command"].is_string()) {
    throw RequestError(ErrorCode::kInvalidParams, "params.command is missing");
  }
  const std::string command = params["command"].get<std::string>();
  const json& arguments = argument_object(params);
  if (command == "yagi.run") {
    run(arguments, params, reply);
  } else if (command == "yagi.stop") {
    std::optional<int> run_id;
    if (arguments.contains("runId")) run_id = arguments.at("runId").get<int>();
    reply->respond({{"stopped", runs_.stop(run_id)}});
  } else if (command == "yagi.evaluate") {
    reply->respond(evaluate(arguments));
  } else if (command == "yagi.state") {
    reply->respond(state(arguments));
  } else {
    throw RequestError(ErrorCode::kInvalidParams, "unknown command " + command);
  }
}

void Commands::run(const json& arguments, const json& params,
                   const std::shared_ptr<protocol::PendingRequest>& reply) {
  if (!settings_.workspace_trusted) {
    throw RequestError(ErrorCode::kRequestFailed,
                       "the workspace is not trusted: running programs is disabled "
                       "(initializationOptions.workspaceTrusted is false)");
  }
  const Document& doc = document(arguments);
  const Analysis& analysis = workspace_.analysis(doc);
  if (has_program_errors(analysis)) {
    throw RequestError(ErrorCode::kRequestFailed, "the program has errors; nothing was run");
  }
  RunJob job;
  job.uri = doc.uri();
  job.path = doc.path();
  job.texts = workspace_.open_texts();
  job.encoding = encoding_;
  if (arguments.contains("procedure")) {
    const std::string name = arguments["procedure"].get<std::string>();
    const ast::ProcDecl* proc = analysis.model.procedure(name);
    const ast::ActionDecl* action = analysis.model.action(name);
    if (proc == nullptr && action == nullptr) {
      throw RequestError(ErrorCode::kInvalidParams,
                         "the program declares no procedure or action " + name);
    }
    job.procedure = name;
    if (arguments.contains("arguments")) {
      job.arguments = arguments["arguments"].get<std::vector<std::string>>();
    }
    const size_t expected = proc != nullptr ? proc->parameters.size() : action->parameters.size();
    if (job.arguments.size() != expected) {
      throw RequestError(ErrorCode::kInvalidParams,
                         name + " takes " + std::to_string(expected) + " argument" +
                             (expected == 1 ? "" : "s") + ", " +
                             std::to_string(job.arguments.size()) + " given");
    }
  }
  std::string backend = arguments.contains("backend") ? arguments["backend"].get<std::string>()
                                                      : settings_.run.backend;
  if (backend.empty()) {
    const std::optional<std::string> scenario = runtime::scenario_beside(doc.path());
    backend = scenario ? "sim:" + *scenario : "console";
  }
  job.backend = resolve_backend(backend, doc.path());
  if (arguments.contains("seed")) {
    job.seed = arguments["seed"].get<uint64_t>();
  } else {
    job.seed =
        settings_.run.seed ? static_cast<uint64_t>(*settings_.run.seed) : std::random_device{}();
  }
  job.choose_first = settings_.run.choice == "first";
  if (arguments.contains("choice")) {
    const std::string choice = arguments["choice"].get<std::string>();
    if (choice != "random" && choice != "first") {
      throw RequestError(ErrorCode::kInvalidParams, "choice must be \"random\" or \"first\"");
    }
    job.choose_first = choice == "first";
  }
  if (arguments.contains("maxSteps")) job.max_steps = arguments["maxSteps"].get<uint64_t>();
  if (params.contains("workDoneToken")) job.progress_token = params["workDoneToken"];
  job.create_progress = job.progress_token.is_null() && client_progress_;
  runs_.start(std::move(job), reply);
}

json Commands::evaluate(const json& arguments) {
  const Document& doc = document(arguments);
  if (!arguments.contains("expression") || !arguments["expression"].is_string()) {
    throw RequestError(ErrorCode::kInvalidParams, "arguments.expression is missing");
  }
  const std::string text = arguments["expression"].get<std::string>();
  std::string error;
  const std::optional<frontend::Expression> expression = frontend::parse_expression(text, error);
  if (!expression) throw RequestError(ErrorCode::kInvalidParams, error);
  const StateLookup lookup = state_for(doc);
  if (!lookup.view) {
    throw RequestError(ErrorCode::kRequestFailed, "no value: " + lookup.unavailable);
  }
  const StateView& view = *lookup.view;
  json out{{"expression", text}, {"state", view.kind_name()}};
  try {
    switch (expression->kind) {
      case frontend::Expression::Kind::kFormula: {
        const runtime::FormulaValue value =
            view.inspector->formula(view.snapshot, *expression->formula);
        out["kind"] = "formula";
        out["value"] = value.value;
        json witnesses = json::array();
        for (const runtime::Witness& witness : value.witnesses) {
          json one = json::object();
          for (const auto& [name, v] : witness) one[name] = v;
          witnesses.push_back(std::move(one));
        }
        if (value.value) out["witnesses"] = std::move(witnesses);
        break;
      }
      case frontend::Expression::Kind::kSet:
        out["kind"] = "set";
        out["value"] = tuples_json(view.inspector->set(view.snapshot, *expression->set));
        break;
      case frontend::Expression::Kind::kValue:
        out["kind"] = "value";
        out["value"] = view.inspector->value(view.snapshot, *expression->value);
        break;
    }
  } catch (const runtime::EvaluationError& e) {
    throw RequestError(ErrorCode::kRequestFailed, std::string("cannot evaluate: ") + e.what());
  }
  return out;
}

json Commands::state(const json& arguments) {
  const Document& doc = document(arguments);
  const StateLookup lookup = state_for(doc);
  if (!lookup.view) {
    throw RequestError(ErrorCode::kRequestFailed, "no state: " + lookup.unavailable);
  }
  const StateView& view = *lookup.view;
  json relations = json::array();
  const std::vector<runtime::RelationSchema>& schema = view.inspector->relations();
  for (size_t i = 0; i < schema.size(); ++i) {
    relations.push_back({{"name", schema[i].name},
                         {"kind", schema[i].is_fact ? "fact" : "fluent"},
                         {"arity", schema[i].arity},
                         {"tuples", tuples_json(view.snapshot.state.relation(i))}});
  }
  return json{{"state", view.kind_name()}, {"relations", relations}};
}

}  // namespace yagi::lsp
