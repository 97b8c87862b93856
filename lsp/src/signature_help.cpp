#include "signature_help.hpp"

#include "yagi/syntax/call_context.hpp"

namespace yagi::lsp {
namespace {

struct Signature {
  const std::string* name = nullptr;
  const std::vector<ast::Variable>* parameters = nullptr;
  const std::vector<ast::Variable>* externals = nullptr;  // a setting action's
  const std::string* doc = nullptr;
};

std::optional<Signature> callee(const sema::SemanticModel& model, const std::string& name) {
  if (const ast::ActionDecl* a = model.action(name)) {
    return Signature{&a->name.text, &a->parameters, a->is_setting() ? &a->externals : nullptr,
                     &a->doc};
  }
  if (const ast::ProcDecl* p = model.procedure(name)) {
    return Signature{&p->name.text, &p->parameters, nullptr, &p->doc};
  }
  // Programs cannot call events (the checker says so), but while one is typed the
  // signature still helps.
  if (const ast::EventDecl* e = model.event(name)) {
    return Signature{&e->name.text, &e->parameters, nullptr, &e->doc};
  }
  return std::nullopt;
}

}  // namespace

json signature_help_options() {
  return json{{"triggerCharacters", {"(", ","}}, {"retriggerCharacters", {","}}};
}

json signature_help(const Analysis& analysis, const Document& document, uint32_t offset) {
  const std::optional<syntax::CallContext> call = syntax::call_at(document.tree(), offset);
  if (!call) return nullptr;
  const std::optional<Signature> sig = callee(analysis.model, call->name);
  if (!sig) return nullptr;

  // Names and variables are ASCII (spec 1), so byte offsets in the label are UTF-16 and
  // code point offsets too.
  std::string label = *sig->name + "(";
  json parameters = json::array();
  for (size_t i = 0; i < sig->parameters->size(); ++i) {
    if (i > 0) label += ", ";
    const size_t begin = label.size();
    label += "$" + (*sig->parameters)[i].name;
    parameters.push_back({{"label", {begin, label.size()}}});
  }
  label += ")";
  if (sig->externals != nullptr) {
    label += " external (";
    for (size_t i = 0; i < sig->externals->size(); ++i) {
      if (i > 0) label += ", ";
      label += "$" + (*sig->externals)[i].name;
    }
    label += ")";
  }
  json signature{{"label", label}, {"parameters", parameters}};
  if (!sig->doc->empty()) {
    signature["documentation"] = {{"kind", "markdown"}, {"value", *sig->doc}};
  }
  signature["activeParameter"] = call->active_argument;
  return json{{"signatures", json::array({signature})},
              {"activeSignature", 0},
              {"activeParameter", call->active_argument}};
}

}  // namespace yagi::lsp
