#include "yagi/lint/glob.hpp"

#include <vector>

namespace yagi::lint {

namespace {

/// Matches a `[...]` class at p[0] against c; `length` gets the class's length in the
/// pattern (0 if it is not a well-formed class, so `[` is literal).
bool class_match(std::string_view p, char c, size_t& length) {
  size_t i = 1;
  bool negate = false;
  if (i < p.size() && (p[i] == '!' || p[i] == '^')) {
    negate = true;
    ++i;
  }
  bool matched = false;
  bool first = true;
  for (; i < p.size() && (first || p[i] != ']'); ++i, first = false) {
    if (i + 2 < p.size() && p[i + 1] == '-' && p[i + 2] != ']') {
      matched = matched || (p[i] <= c && c <= p[i + 2]);
      i += 2;
    } else {
      matched = matched || p[i] == c;
    }
  }
  if (i >= p.size()) {
    length = 0;
    return false;
  }
  length = i + 1;
  return matched != negate;
}

/// Iterative matcher with one backtracking point per star kind, memoised on (pattern,
/// path) positions so that patterns with many stars stay linear-ish.
bool match(std::string_view p, std::string_view s, size_t pi, size_t si,
           std::vector<signed char>& memo) {
  const size_t width = s.size() + 1;
  signed char& cached = memo[pi * width + si];
  if (cached >= 0) return cached != 0;
  bool result = false;
  if (pi == p.size()) {
    result = si == s.size();
  } else if (p[pi] == '*') {
    // `**` is a whole segment (at the start or after `/`, and before `/` or the end), as in
    // .gitignore; anywhere else consecutive stars are one `*`.
    const bool double_star = pi + 1 < p.size() && p[pi + 1] == '*' &&
                             (pi == 0 || p[pi - 1] == '/') &&
                             (pi + 2 == p.size() || p[pi + 2] == '/');
    if (double_star) {
      size_t next = pi + 2;
      // `**/` also matches zero directories.
      if (next < p.size() && p[next] == '/' && match(p, s, next + 1, si, memo)) {
        result = true;
      } else {
        for (size_t k = si; k <= s.size() && !result; ++k) result = match(p, s, next, k, memo);
      }
    } else {
      size_t next = pi + 1;
      while (next < p.size() && p[next] == '*') ++next;
      for (size_t k = si; k <= s.size() && !result; ++k) {
        result = match(p, s, next, k, memo);
        if (k < s.size() && s[k] == '/') break;
      }
    }
  } else if (si < s.size()) {
    if (p[pi] == '?') {
      result = s[si] != '/' && match(p, s, pi + 1, si + 1, memo);
    } else if (p[pi] == '[') {
      size_t length = 0;
      const bool ok = class_match(p.substr(pi), s[si], length);
      if (length == 0) {
        result = s[si] == '[' && match(p, s, pi + 1, si + 1, memo);
      } else {
        result = ok && s[si] != '/' && match(p, s, pi + length, si + 1, memo);
      }
    } else if (p[pi] == '\\' && pi + 1 < p.size()) {
      result = p[pi + 1] == s[si] && match(p, s, pi + 2, si + 1, memo);  // an escaped character
    } else {
      result = p[pi] == s[si] && match(p, s, pi + 1, si + 1, memo);
    }
  }
  cached = result ? 1 : 0;
  return result;
}

}  // namespace

bool glob_match(std::string_view pattern, std::string_view path) {
  std::vector<signed char> memo((pattern.size() + 1) * (path.size() + 1), -1);
  return match(pattern, path, 0, 0, memo);
}

}  // namespace yagi::lint
