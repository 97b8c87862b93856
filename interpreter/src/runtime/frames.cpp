#include "frames.hpp"

#include "hashing.hpp"

namespace yagi::runtime::engine {

size_t Activation::hash() const {
  size_t h = std::hash<const void*>()(owner);
  for (const auto& [name, value] : locals) h = hash_combine(hash_combine(h, name), value);
  for (const auto& [name, value] : binders) h = hash_combine(hash_combine(h, name), value);
  return h;
}

const Value* Scope::lookup(std::string_view name) const {
  const Bindings& binders = activation_.binders;
  for (auto it = binders.rbegin(); it != binders.rend(); ++it) {
    if (it->first == name) return &it->second;
  }
  if (!activation_.top_level()) {
    const auto local = activation_.locals.find(name);
    if (local != activation_.locals.end()) return &local->second;
  }
  const auto global = globals_.find(name);
  return global == globals_.end() ? nullptr : &global->second;
}

void Scope::assign(const std::string& name, Value value) {
  Bindings& binders = activation_.binders;
  for (auto it = binders.rbegin(); it != binders.rend(); ++it) {
    if (it->first == name) {
      it->second = std::move(value);
      return;
    }
  }
  // In a body the assignment binds in the current frame (spec 8.2), shadowing a global of the
  // same name rather than changing it; at top level it is the global.
  auto& target = activation_.top_level() ? globals_ : activation_.locals;
  target.insert_or_assign(name, std::move(value));
}

void Scope::bind(const Bindings& bindings) {
  activation_.binders.insert(activation_.binders.end(), bindings.begin(), bindings.end());
}

void Scope::unbind(size_t count) { activation_.binders.resize(activation_.binders.size() - count); }

std::string describe_call(const std::string& name, const std::vector<Value>& arguments) {
  std::string text = name + "(";
  for (size_t i = 0; i < arguments.size(); ++i) {
    if (i > 0) text += ", ";
    text += quote(arguments[i]);
  }
  return text + ")";
}

}  // namespace yagi::runtime::engine
