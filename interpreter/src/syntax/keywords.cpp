#include "yagi/syntax/keywords.hpp"

#include <algorithm>

namespace yagi::syntax {

namespace {

constexpr std::string_view kKeywords[] = {"fluent",
                                          "fact",
                                          "String",
                                          "action",
                                          "external",
                                          "precondition",
                                          "effect",
                                          "signal",
                                          "end",
                                          "proc",
                                          "exogenous-event",
                                          "sense",
                                          "if",
                                          "then",
                                          "else",
                                          "while",
                                          "do",
                                          "foreach",
                                          "in",
                                          "pick",
                                          "from",
                                          "such",
                                          "choose",
                                          "or",
                                          "search",
                                          "test",
                                          "not",
                                          "exists",
                                          "all",
                                          "implies",
                                          "and",
                                          "true",
                                          "false"};

}  // namespace

std::span<const std::string_view> keywords() { return kKeywords; }

bool is_keyword(std::string_view word) {
  return std::find(std::begin(kKeywords), std::end(kKeywords), word) != std::end(kKeywords);
}

}  // namespace yagi::syntax
