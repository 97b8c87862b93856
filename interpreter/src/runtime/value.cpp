#include "yagi/runtime/value.hpp"

#include <algorithm>

namespace yagi::runtime {

bool is_decimal_integer(std::string_view text) {
  if (!text.empty() && text.front() == '-') text.remove_prefix(1);
  return !text.empty() &&
         std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
}

namespace {

/// Compares two non-negative digit strings by numeric value, of any length.
std::strong_ordering compare_magnitudes(std::string_view a, std::string_view b) {
  const auto strip = [](std::string_view s) {
    const size_t first = s.find_first_not_of('0');
    return first == std::string_view::npos ? std::string_view() : s.substr(first);
  };
  a = strip(a);
  b = strip(b);
  if (a.size() != b.size()) return a.size() <=> b.size();
  const int c = a.compare(b);
  return c < 0 ? std::strong_ordering::less
               : (c > 0 ? std::strong_ordering::greater : std::strong_ordering::equal);
}

std::strong_ordering compare_integers(std::string_view a, std::string_view b) {
  const bool a_negative = a.front() == '-';
  const bool b_negative = b.front() == '-';
  const std::string_view a_digits = a_negative ? a.substr(1) : a;
  const std::string_view b_digits = b_negative ? b.substr(1) : b;
  const bool a_zero = a_digits.find_first_not_of('0') == std::string_view::npos;
  const bool b_zero = b_digits.find_first_not_of('0') == std::string_view::npos;
  // "-0" is zero, not negative.
  const bool a_neg = a_negative && !a_zero;
  const bool b_neg = b_negative && !b_zero;
  if (a_neg != b_neg) return a_neg ? std::strong_ordering::less : std::strong_ordering::greater;
  const std::strong_ordering magnitude = compare_magnitudes(a_digits, b_digits);
  if (a_neg) return 0 <=> magnitude;  // larger magnitude is smaller when negative
  return magnitude;
}

std::strong_ordering compare_bytes(std::string_view a, std::string_view b) {
  const int c = a.compare(b);  // std::char_traits<char>::compare is unsigned-byte order
  return c < 0 ? std::strong_ordering::less
               : (c > 0 ? std::strong_ordering::greater : std::strong_ordering::equal);
}

}  // namespace

std::strong_ordering compare_values(std::string_view a, std::string_view b) {
  const bool a_int = is_decimal_integer(a);
  const bool b_int = is_decimal_integer(b);
  if (a_int != b_int) return a_int ? std::strong_ordering::less : std::strong_ordering::greater;
  if (a_int) {
    const std::strong_ordering numeric = compare_integers(a, b);
    if (numeric != 0) return numeric;
  }
  return compare_bytes(a, b);  // equal numbers by their text: "007" < "7"
}

std::strong_ordering compare_tuples(const Tuple& a, const Tuple& b) {
  const size_t n = std::min(a.size(), b.size());
  for (size_t i = 0; i < n; ++i) {
    const std::strong_ordering c = compare_values(a[i], b[i]);
    if (c != 0) return c;
  }
  return a.size() <=> b.size();
}

std::string quote(std::string_view value) { return "\"" + std::string(value) + "\""; }

std::string format_tuple(const Tuple& tuple) {
  std::string out = "<";
  for (size_t i = 0; i < tuple.size(); ++i) {
    if (i > 0) out += ", ";
    out += quote(tuple[i]);
  }
  return out + ">";
}

}  // namespace yagi::runtime
