#include "yagi/ast/domain.hpp"

namespace yagi::ast {

bool domain_contains(const Domain& domain, std::string_view value) {
  if (domain.is_string) return true;
  for (const DomainValue& v : domain.values) {
    if (v.text == value) return true;
  }
  return false;
}

std::string domain_text(const Domain& domain, size_t max_values) {
  if (domain.is_string) return "String";
  std::string out = "{";
  for (size_t i = 0; i < domain.values.size(); ++i) {
    if (i == max_values) {
      out += ", … (" + std::to_string(domain.values.size()) + " values)";
      break;
    }
    if (i > 0) out += ", ";
    out += "\"" + domain.values[i].text + "\"";
  }
  return out + "}";
}

}  // namespace yagi::ast
