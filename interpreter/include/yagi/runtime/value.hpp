#pragma once

// Values and tuples (spec 6, 7): every value is a string; the value order is a total order in
// which decimal integers come first, by numeric value (any length), then every other string
// by bytes. Sorting (printing, foreach, search order) uses the same order.

#include <compare>
#include <string>
#include <string_view>
#include <vector>

namespace yagi::runtime {

using Value = std::string;
using Tuple = std::vector<Value>;

/// An optional leading `-` and one or more digits, nothing else.
bool is_decimal_integer(std::string_view text);

/// The value order of spec 6: `"9" < "10"`, `"-3" < "2"`, `"10" < "a"`, `"007" < "7"`.
std::strong_ordering compare_values(std::string_view a, std::string_view b);

/// Element-wise by compare_values; a shorter tuple that is a prefix comes first.
std::strong_ordering compare_tuples(const Tuple& a, const Tuple& b);

struct ValueLess {
  bool operator()(std::string_view a, std::string_view b) const { return compare_values(a, b) < 0; }
};
struct TupleLess {
  bool operator()(const Tuple& a, const Tuple& b) const { return compare_tuples(a, b) < 0; }
};

/// `"text"` as YAGI source (there are no escapes: the text is printed as it is).
std::string quote(std::string_view value);
/// `<"a", "b">`
std::string format_tuple(const Tuple& tuple);

}  // namespace yagi::runtime
