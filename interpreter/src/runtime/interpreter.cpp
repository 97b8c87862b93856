#include "yagi/runtime/interpreter.hpp"

#include "format.hpp"
#include "online.hpp"

namespace yagi::runtime {

struct Interpreter::Impl {
  engine::OnlineDriver driver;
  Impl(const frontend::Program& program, const sema::SemanticModel& model, SystemInterface& system,
       RunOptions options)
      : driver(program, model, system, std::move(options)) {}
};

Interpreter::Interpreter(const frontend::Program& program, const sema::SemanticModel& model,
                         SystemInterface& system, RunOptions options)
    : impl_(std::make_unique<Impl>(program, model, system, std::move(options))) {}

Interpreter::~Interpreter() = default;

Outcome Interpreter::run() { return impl_->driver.run(); }

Outcome Interpreter::call(const std::string& name, const std::vector<Value>& arguments) {
  return impl_->driver.call(name, arguments);
}

Outcome Interpreter::run_extension(const frontend::Program& program,
                                   const sema::SemanticModel& model, size_t first_item) {
  return impl_->driver.run_extension(program, model, first_item);
}

const State& Interpreter::state() const { return impl_->driver.state(); }

const std::map<std::string, Value, std::less<>>& Interpreter::globals() const {
  return impl_->driver.globals();
}

std::string Interpreter::format_state() const {
  return engine::format_state(impl_->driver.info(), impl_->driver.state());
}

uint64_t Interpreter::steps() const { return impl_->driver.steps(); }

uint64_t Interpreter::search_states() const { return impl_->driver.search_states(); }

uint64_t Interpreter::seed() const { return impl_->driver.seed(); }

}  // namespace yagi::runtime
