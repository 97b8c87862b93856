// `yagi run FILE`: check the program, then execute it online against a system interface.

#include <boost/program_options.hpp>
#include <iostream>
#include <optional>

#include "commands.hpp"
#include "diagnostic_output.hpp"
#include "execution_options.hpp"
#include "interrupt.hpp"
#include "yagi/frontend/program.hpp"
#include "yagi/runtime/interpreter.hpp"
#include "yagi/sema/model.hpp"

namespace po = boost::program_options;

namespace yagi::cli {

namespace {

struct RunArguments {
  std::string file;
  std::string procedure;
  bool print_state = false;
  ExecutionSettings execution;
};

/// Parses the options; returns an exit code when the command should stop now.
std::optional<int> parse_arguments(const std::vector<std::string>& args, RunArguments& out) {
  po::options_description options("yagi run [options] FILE");
  options.add_options()("help,h", "show this help")(
      "proc", po::value(&out.procedure), "call this procedure after the top-level items");
  add_execution_options(options, out.execution);
  options.add_options()("print-state", po::bool_switch(&out.print_state),
                        "print every relation after the run, also after a failure")(
      "file", po::value(&out.file), "the program");
  po::variables_map vm;
  if (auto exit = parse_options("run", options, 1, args, vm)) return *exit;
  if (out.file.empty()) {
    std::cerr << "yagi run: no program given\n" << options;
    return kUsageOrIo;
  }
  return finish_execution_options("run", vm, out.execution);
}

}  // namespace

int run_run(const std::vector<std::string>& args) {
  RunArguments run;
  if (auto exit = parse_arguments(args, run)) return *exit;

  frontend::FileSystemLoader loader;
  frontend::Program program = frontend::load_program(run.file, loader);
  if (!program.loaded) {
    std::cerr << "yagi run: " << program.load_error << "\n";
    return kUsageOrIo;
  }
  DiagnosticList diagnostics = program.diagnostics;
  const sema::SemanticModel model = sema::analyze(program, diagnostics);
  diagnostics.sort();
  for (const LocatedDiagnostic& d : locate(program.sources, diagnostics)) print_text(std::cerr, d);
  if (diagnostics.has_errors()) {
    std::cerr << "yagi run: " << run.file << " has errors; nothing was run\n";
    return kUsageOrIo;
  }

  if (!run.procedure.empty() && model.procedure(run.procedure) == nullptr &&
      model.action(run.procedure) == nullptr) {
    std::cerr << "yagi run: --proc " << run.procedure << ": " << run.file
              << " declares no procedure or action of that name\n";
    return kUsageOrIo;
  }

  std::optional<ExecutionEnvironment> environment;
  try {
    environment.emplace("run", run.execution);
  } catch (const std::exception& error) {
    std::cerr << "yagi run: " << error.what() << "\n";
    return kUsageOrIo;
  }
  runtime::RunOptions& options = run.execution.options;
  options.cancel = &interrupted();

  std::cerr << "yagi run " << run.file << " (" << describe(run.execution) << ")\n";
  runtime::Outcome outcome;
  std::optional<runtime::Interpreter> interpreter;
  {
    InterruptGuard guard;
    interpreter.emplace(program, model, environment->system(), options);
    outcome = interpreter->run();
    if (outcome.ok && !run.procedure.empty()) outcome = interpreter->call(run.procedure, {});
  }
  if (!outcome.ok && outcome.failure) print_failure(std::cerr, program.sources, *outcome.failure);
  if (run.print_state) std::cout << interpreter->format_state() << std::flush;
  return outcome.ok ? kOk : kFindings;
}

}  // namespace yagi::cli
