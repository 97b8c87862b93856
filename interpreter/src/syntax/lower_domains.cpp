// Lowering of column domains (spec 3), with `...` ranges expanded and malformed ones reported
// (E060).
//
// A range `p+i, ..., p+j` stands for p+k for every integer i < k < j; the endpoints are
// ordinary elements written by the user. Decisions the spec leaves open:
// * Suffixes are the longest run of ASCII digits at the end of the value; the prefix is the
//   rest and may be empty: `"9", ..., "12"` is allowed and yields "10", "11".
// * Padding follows the start only: when i has leading zeros (`"M01"`), every generated
//   suffix is padded with zeros to i's width, so `"M01", ..., "M10"` yields M02..M09 and
//   `"M08", ..., "M11"` yields M09, M10. A single `0` is no leading zero (`"M0"` pads nothing).
// * Suffixes may be arbitrarily long: they are compared and counted as decimal strings, never
//   converted to machine integers, so nothing overflows.
// * i + 1 == j is a valid range that generates nothing.
// * A range may generate at most kMaxRangeValues values; a larger one is an E060, because
//   every later stage (and the SQLite store) would have to hold the whole domain.

#include <algorithm>
#include <iterator>
#include <string>
#include <string_view>

#include "lower_context.hpp"
#include "yagi/diagnostics/codes.hpp"

namespace yagi::syntax::lowering {

namespace {

constexpr size_t kMaxRangeValues = 100000;

struct Element {
  bool ellipsis = false;
  std::string text;  // the value, for strings
  SourceRange range;
};

struct Split {
  std::string_view prefix;
  std::string_view digits;  // empty when the value does not end in a digit
};

Split split_suffix(std::string_view value) {
  size_t start = value.size();
  while (start > 0 && value[start - 1] >= '0' && value[start - 1] <= '9') {
    --start;
  }
  return {value.substr(0, start), value.substr(start)};
}

std::string_view strip_zeros(std::string_view digits) {
  const size_t first = digits.find_first_not_of('0');
  return first == std::string_view::npos ? digits.substr(digits.size() - 1) : digits.substr(first);
}

/// Numeric order of two digit strings without leading zeros.
bool less(std::string_view a, std::string_view b) {
  return a.size() != b.size() ? a.size() < b.size() : a < b;
}

void increment(std::string& digits) {
  for (size_t i = digits.size(); i-- > 0;) {
    if (digits[i] != '9') {
      ++digits[i];
      return;
    }
    digits[i] = '0';
  }
  digits.insert(digits.begin(), '1');
}

std::string quoted(std::string_view value) { return "\"" + std::string(value) + "\""; }

SourceRange span(const Element& from, const Element& to) {
  return {from.range.file, {from.range.bytes.begin, to.range.bytes.end}};
}

class RangeExpander {
 public:
  RangeExpander(DiagnosticList& diagnostics, std::vector<ast::DomainValue>& out)
      : diagnostics_(diagnostics), out_(out) {}

  /// Appends the values strictly between `start` and `end` (range of `dots`), or reports why
  /// the range is malformed.
  void expand(const Element& start, const Element& dots, const Element& end) {
    const Split from = split_suffix(start.text);
    const Split to = split_suffix(end.text);
    if (from.digits.empty() || to.digits.empty()) {
      const Element& bad = from.digits.empty() ? start : end;
      fail(span(start, end), "range " + std::string(from.digits.empty() ? "start " : "end ") +
                                 quoted(bad.text) + " does not end in a decimal number");
      return;
    }
    if (from.prefix != to.prefix) {
      fail(span(start, end), "range endpoints " + quoted(start.text) + " and " + quoted(end.text) +
                                 " have different prefixes");
      return;
    }
    std::string k(strip_zeros(from.digits));
    const std::string_view last = strip_zeros(to.digits);
    if (!less(k, last)) {
      fail(span(start, end), "range " + quoted(start.text) + ", ..., " + quoted(end.text) +
                                 " is empty: the end must be greater than the start");
      return;
    }
    const bool padded = from.digits.size() > 1 && from.digits.front() == '0';
    std::vector<ast::DomainValue> generated;
    for (increment(k); k != last; increment(k)) {
      if (generated.size() == kMaxRangeValues) {
        fail(span(start, end), "range " + quoted(start.text) + ", ..., " + quoted(end.text) +
                                   " is too large: more than " + std::to_string(kMaxRangeValues) +
                                   " values");
        return;
      }
      const size_t zeros =
          padded && k.size() < from.digits.size() ? from.digits.size() - k.size() : 0;
      generated.push_back({std::string(from.prefix) + std::string(zeros, '0') + k, dots.range,
                           /*from_range=*/true});
    }
    std::move(generated.begin(), generated.end(), std::back_inserter(out_));
  }

  void fail(SourceRange range, std::string message) {
    report(diagnostics_, Code::kBadRange, range, std::move(message));
  }

 private:
  DiagnosticList& diagnostics_;
  std::vector<ast::DomainValue>& out_;
};

std::vector<Element> elements(Context& cx, TSNode finite_domain) {
  std::vector<Element> out;
  for_each_field(finite_domain, "element", [&](TSNode node) {
    const NodeKind kind = kind_of(node);
    if (kind == NodeKind::kEllipsis) {
      out.push_back({true, "", cx.range(node)});
    } else if (kind == NodeKind::kString) {
      out.push_back({false, string_value(cx.text(node)), cx.range(node)});
    }
  });
  return out;
}

/// The values of a finite domain in written order, each `...` replaced by what it stands
/// for. A malformed `...` contributes nothing; its neighbours stay ordinary elements.
std::vector<ast::DomainValue> expand(const std::vector<Element>& elements,
                                     DiagnosticList& diagnostics) {
  std::vector<ast::DomainValue> out;
  RangeExpander expander(diagnostics, out);
  for (size_t i = 0; i < elements.size(); ++i) {
    const Element& e = elements[i];
    if (!e.ellipsis) {
      out.push_back({e.text, e.range, false});
      continue;
    }
    const bool first = i == 0;
    const bool last = i + 1 == elements.size();
    if (!first && elements[i - 1].ellipsis) {
      expander.fail(e.range, "two `...` in a row: each `...` needs a value on both sides");
    } else if (first || last) {
      expander.fail(e.range, "`...` needs a value on both sides");
    } else if (!elements[i + 1].ellipsis) {
      expander.expand(elements[i - 1], e, elements[i + 1]);
    }
    // A `...` directly followed by another is reported once, at the second one.
  }
  return out;
}

}  // namespace

ast::Domain domain(Context& cx, TSNode node) {
  auto out = cx.make<ast::Domain>(node);
  const TSNode type = field(node, "type");
  switch (kind_of(type)) {
    case NodeKind::kStringDomain:
      out.is_string = true;
      break;
    case NodeKind::kFiniteDomain:
      out.values = expand(elements(cx, type), cx.diagnostics());
      break;
    default:
      break;  // the parse lost the type: an empty finite domain
  }
  return out;
}

}  // namespace yagi::syntax::lowering
