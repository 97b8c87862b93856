#include "signal_template.hpp"

#include <algorithm>

namespace yagi::runtime::backends {

std::string substitute_groups(const std::string& text, const std::smatch& groups) {
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    const char next = i + 1 < text.size() ? text[i + 1] : '\0';
    if (text[i] == '$' && next >= '0' && next <= '9') {
      const auto group = static_cast<size_t>(next - '0');
      if (group < groups.size()) out += groups[group].str();
      ++i;
    } else if (text[i] == '$' && next == '$') {
      out += '$';
      ++i;
    } else {
      out += text[i];
    }
  }
  return out;
}

int highest_group(const std::string& text) {
  int highest = -1;
  for (size_t i = 0; i + 1 < text.size(); ++i) {
    if (text[i] != '$') continue;
    const char next = text[i + 1];
    if (next >= '0' && next <= '9') highest = std::max(highest, next - '0');
    ++i;  // `$$` and `$N` consume two characters
  }
  return highest;
}

}  // namespace yagi::runtime::backends
