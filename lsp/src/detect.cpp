#include "detect.hpp"

#include <array>
#include <string>

namespace yagi::lsp {
namespace {

constexpr size_t kLimit = 64 * 1024;

bool is_word(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}
bool is_alpha(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool is_blank(char c) { return c == ' ' || c == '\t'; }

std::string_view skip_blanks(std::string_view s) {
  while (!s.empty() && is_blank(s[0])) s.remove_prefix(1);
  return s;
}

bool starts_with(std::string_view s, std::string_view prefix) {
  return s.substr(0, prefix.size()) == prefix;
}

/// Consumes an identifier `[A-Za-z][A-Za-z0-9_]*`; false when there is none.
bool take_identifier(std::string_view& s) {
  if (s.empty() || !is_alpha(s[0])) return false;
  while (!s.empty() && is_word(s[0])) s.remove_prefix(1);
  return true;
}

/// `%` directives of Yacc/Bison (a prefix match, as in the extension's expression).
constexpr std::array<std::string_view, 44> kBisonDirectives = {
    "token",          "type",       "union",       "start",
    "left",           "right",      "nonassoc",    "precedence",
    "define",         "code",       "require",     "skeleton",
    "expect-rr",      "expect",     "prec",        "glr-parser",
    "defines",        "header",     "output",      "file-prefix",
    "name-prefix",    "language",   "locations",   "pure-parser",
    "pure_parser",    "debug",      "verbose",     "error-verbose",
    "error_verbose",  "param",      "lex-param",   "parse-param",
    "initial-action", "destructor", "printer",     "empty",
    "nterm",          "no-lines",   "token-table", "yacc",
    "api.",           "%",          "{",           "}"};

bool bison_line(std::string_view line) {
  line = skip_blanks(line);
  if (line.empty() || line[0] != '%') return false;
  line.remove_prefix(1);
  for (std::string_view directive : kBisonDirectives) {
    if (starts_with(line, directive)) {
      // `%api.` needs a name after the dot, like `api\.[a-z.]+`.
      if (directive == "api.")
        return line.size() > 4 && ((line[4] >= 'a' && line[4] <= 'z') || line[4] == '.');
      return true;
    }
  }
  // `%name <...>`: a `\w+\s*<` directive with a type tag.
  if (line.empty() || !is_word(line[0])) return false;
  while (!line.empty() && is_word(line[0])) line.remove_prefix(1);
  line = skip_blanks(line);
  return !line.empty() && line[0] == '<';
}

bool yagi_line(std::string_view line) {
  line = skip_blanks(line);
  std::string_view s = line;
  for (std::string_view word : {"fluent", "fact"}) {
    s = line;
    if (!starts_with(s, word)) continue;
    s.remove_prefix(word.size());
    if (s.empty() || !is_blank(s[0])) continue;
    s = skip_blanks(s);
    if (!take_identifier(s)) continue;
    s = skip_blanks(s);
    if (!s.empty() && (s[0] == '[' || s[0] == ';')) return true;
  }
  for (std::string_view word : {"action", "proc", "exogenous-event", "sense"}) {
    s = line;
    if (!starts_with(s, word)) continue;
    s.remove_prefix(word.size());
    if (s.empty() || !is_blank(s[0])) continue;
    s = skip_blanks(s);
    if (!take_identifier(s)) continue;
    s = skip_blanks(s);
    if (!s.empty() && s[0] == '(') return true;
  }
  if (starts_with(line, "@include")) {
    s = line.substr(8);
    if (!s.empty() && is_blank(s[0]) && starts_with(skip_blanks(s), "\"")) return true;
  }
  if (starts_with(line, "end")) {
    s = line.substr(3);
    if (!s.empty() && is_blank(s[0])) {
      s = skip_blanks(s);
      for (std::string_view closer : {"action", "proc", "exogenous-event", "sense", "if", "while",
                                      "for", "pick", "choose", "search"}) {
        if (starts_with(s, closer) && (s.size() == closer.size() || !is_word(s[closer.size()]))) {
          return true;
        }
      }
    }
  }
  if (starts_with(line, "test") && line.size() > 4 &&
      (is_blank(line[4]) || line[4] == '(' || line[4] == '<')) {
    return true;
  }
  for (std::string_view word : {"foreach", "pick"}) {
    if (starts_with(line, word) && starts_with(skip_blanks(line.substr(word.size())), "<")) {
      return true;
    }
  }
  if (starts_with(line, "$")) {
    s = line.substr(1);
    if (take_identifier(s)) {
      s = skip_blanks(s);
      if (!s.empty() && s[0] == '=' && (s.size() == 1 || s[1] != '=')) return true;
    }
  }
  return false;
}

/// The text with comments and string contents blanked (line breaks kept), as in the
/// extension's stripCommentsAndStrings.
std::string strip_comments_and_strings(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  size_t i = 0;
  const size_t n = text.size();
  while (i < n) {
    const char c = text[i];
    const char d = i + 1 < n ? text[i + 1] : '\0';
    if (c == '/' && d == '/') {
      while (i < n && text[i] != '\n') ++i;
    } else if (c == '/' && d == '*') {
      const size_t end = text.find("*/", i + 2);
      const size_t stop = end == std::string_view::npos ? n : end + 2;
      for (; i < stop; ++i) out.push_back(text[i] == '\n' ? '\n' : ' ');
    } else if (c == '"') {
      const size_t end = text.find('"', i + 1);
      const size_t stop = end == std::string_view::npos ? n : end + 1;
      out.push_back('"');
      for (++i; i < stop; ++i) out.push_back(text[i] == '\n' || text[i] == '"' ? text[i] : ' ');
    } else {
      out.push_back(c);
      ++i;
    }
  }
  return out;
}

template <typename Predicate>
bool any_line(std::string_view text, Predicate predicate) {
  while (true) {
    const size_t newline = text.find('\n');
    if (predicate(text.substr(0, newline))) return true;
    if (newline == std::string_view::npos) return false;
    text.remove_prefix(newline + 1);
  }
}

}  // namespace

DotYLanguage detect_dot_y_language(std::string_view text) {
  const std::string_view head = text.substr(0, kLimit);
  if (any_line(head, bison_line)) return DotYLanguage::kBison;
  const std::string stripped = strip_comments_and_strings(head);
  if (any_line(stripped, yagi_line)) return DotYLanguage::kYagi;
  return DotYLanguage::kUnknown;
}

bool is_yagi_file(std::string_view path, std::string_view text) {
  if (path.size() >= 5 && path.substr(path.size() - 5) == ".yagi") return true;
  if (path.size() >= 2 && path.substr(path.size() - 2) == ".y") {
    return detect_dot_y_language(text) == DotYLanguage::kYagi;
  }
  return false;
}

}  // namespace yagi::lsp
