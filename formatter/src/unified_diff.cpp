// Unified diffs. Myers' greedy algorithm finds a shortest edit script; it keeps the frontier of
// every edit distance d (2d+1 entries) to walk the path back, so memory grows with d squared.
// The common head and tail are cut off first, and past kMaxDistance edits the middle is
// reported as removed and re-added whole: still a correct diff, only not a minimal one.

#include "yagi/format/unified_diff.hpp"

#include <algorithm>
#include <vector>

namespace yagi::format {

namespace {

constexpr long kMaxDistance = 4000;

enum class Op { kKeep, kRemove, kAdd };

struct Step {
  Op op;
  size_t line;   // index into `before` (kKeep, kRemove) or `after` (kAdd)
  size_t other;  // kKeep: the index into `after`
};

/// Lines with their line break, so that a missing last line break is a difference.
std::vector<std::string_view> split(std::string_view text) {
  std::vector<std::string_view> lines;
  size_t start = 0;
  while (start < text.size()) {
    const size_t lf = text.find('\n', start);
    const size_t end = lf == std::string_view::npos ? text.size() : lf + 1;
    lines.push_back(text.substr(start, end - start));
    start = end;
  }
  return lines;
}

/// The shortest edit script from a[lo_a, hi_a) to b[lo_b, hi_b), in order.
std::vector<Step> myers(const std::vector<std::string_view>& a, size_t lo_a, size_t hi_a,
                        const std::vector<std::string_view>& b, size_t lo_b, size_t hi_b) {
  const long n = static_cast<long>(hi_a - lo_a);
  const long m = static_cast<long>(hi_b - lo_b);
  const auto same = [&](long x, long y) {
    return a[lo_a + static_cast<size_t>(x)] == b[lo_b + static_cast<size_t>(y)];
  };
  std::vector<std::vector<long>> trace;  // trace[d][k + d]: furthest x on diagonal k
  std::vector<long> v(static_cast<size_t>(2 * (n + m) + 3), 0);
  const long offset = n + m + 1;
  long found = -1;
  for (long d = 0; d <= n + m && d <= kMaxDistance && found < 0; ++d) {
    for (long k = -d; k <= d; k += 2) {
      long x = (k == -d || (k != d && v[static_cast<size_t>(offset + k - 1)] <
                                          v[static_cast<size_t>(offset + k + 1)]))
                   ? v[static_cast<size_t>(offset + k + 1)]
                   : v[static_cast<size_t>(offset + k - 1)] + 1;
      long y = x - k;
      while (x < n && y < m && same(x, y)) {
        ++x;
        ++y;
      }
      v[static_cast<size_t>(offset + k)] = x;
      if (x >= n && y >= m) {
        found = d;
      }
    }
    trace.emplace_back(v.begin() + offset - d, v.begin() + offset + d + 1);
  }
  std::vector<Step> steps;
  if (found < 0) {
    // Too different to be worth a minimal script: remove everything, add everything.
    for (size_t i = lo_a; i < hi_a; ++i) steps.push_back({Op::kRemove, i, 0});
    for (size_t j = lo_b; j < hi_b; ++j) steps.push_back({Op::kAdd, j, 0});
    return steps;
  }
  long x = n;
  long y = m;
  for (long d = found; d > 0; --d) {
    const std::vector<long>& prev = trace[static_cast<size_t>(d - 1)];
    const auto at = [&](long k) { return prev[static_cast<size_t>(k + d - 1)]; };
    const long k = x - y;
    const bool down = k == -d || (k != d && at(k - 1) < at(k + 1));
    const long prev_k = down ? k + 1 : k - 1;
    const long prev_x = at(prev_k);
    const long prev_y = prev_x - prev_k;
    while (x > prev_x + (down ? 0 : 1) && y > prev_y + (down ? 1 : 0)) {
      --x;
      --y;
      steps.push_back({Op::kKeep, lo_a + static_cast<size_t>(x), lo_b + static_cast<size_t>(y)});
    }
    if (down) {
      --y;
      steps.push_back({Op::kAdd, lo_b + static_cast<size_t>(y), 0});
    } else {
      --x;
      steps.push_back({Op::kRemove, lo_a + static_cast<size_t>(x), 0});
    }
  }
  while (x > 0 && y > 0) {
    --x;
    --y;
    steps.push_back({Op::kKeep, lo_a + static_cast<size_t>(x), lo_b + static_cast<size_t>(y)});
  }
  std::reverse(steps.begin(), steps.end());
  return steps;
}

void append_line(std::string& out, char prefix, std::string_view line) {
  out += prefix;
  if (!line.empty() && line.back() == '\n') {
    out.append(line);
  } else {
    out.append(line);
    out += "\n\\ No newline at end of file\n";
  }
}

std::string range(size_t start, size_t count) {
  // diff(1): an empty range names the line before it.
  const size_t first = count == 0 ? start : start + 1;
  return count == 1 ? std::to_string(first) : std::to_string(first) + "," + std::to_string(count);
}

}  // namespace

std::string unified_diff(std::string_view before, std::string_view after, const std::string& from,
                         const std::string& to, size_t context) {
  if (before == after) {
    return "";
  }
  const std::vector<std::string_view> a = split(before);
  const std::vector<std::string_view> b = split(after);
  size_t head = 0;
  while (head < a.size() && head < b.size() && a[head] == b[head]) ++head;
  size_t tail = 0;
  while (tail < a.size() - head && tail < b.size() - head &&
         a[a.size() - 1 - tail] == b[b.size() - 1 - tail]) {
    ++tail;
  }
  std::vector<Step> steps;
  for (size_t i = 0; i < head; ++i) steps.push_back({Op::kKeep, i, i});
  const std::vector<Step> middle = myers(a, head, a.size() - tail, b, head, b.size() - tail);
  steps.insert(steps.end(), middle.begin(), middle.end());
  for (size_t i = 0; i < tail; ++i) {
    steps.push_back({Op::kKeep, a.size() - tail + i, b.size() - tail + i});
  }

  std::string out = "--- " + from + "\n+++ " + to + "\n";
  size_t i = 0;
  while (i < steps.size()) {
    // A hunk: changes, with up to `context` kept lines around them; kept runs of at most
    // 2 * context lines between changes do not split it.
    while (i < steps.size() && steps[i].op == Op::kKeep) ++i;
    if (i == steps.size()) break;
    size_t begin = i >= context ? i - context : 0;
    size_t end = i;
    while (end < steps.size()) {
      if (steps[end].op != Op::kKeep) {
        ++end;
        continue;
      }
      size_t run = end;
      while (run < steps.size() && steps[run].op == Op::kKeep) ++run;
      if (run == steps.size() || run - end > 2 * context) {
        end = std::min(run, end + context);
        break;
      }
      end = run;
    }
    // Line numbers: where the hunk starts in each text, and how many lines of each it shows.
    size_t a_start = 0;
    size_t b_start = 0;
    for (size_t s = 0; s < begin; ++s) {
      a_start += steps[s].op != Op::kAdd ? 1 : 0;
      b_start += steps[s].op != Op::kRemove ? 1 : 0;
    }
    size_t a_count = 0;
    size_t b_count = 0;
    for (size_t s = begin; s < end; ++s) {
      a_count += steps[s].op != Op::kAdd ? 1 : 0;
      b_count += steps[s].op != Op::kRemove ? 1 : 0;
    }
    out += "@@ -" + range(a_start, a_count) + " +" + range(b_start, b_count) + " @@\n";
    for (size_t s = begin; s < end; ++s) {
      switch (steps[s].op) {
        case Op::kKeep:
          append_line(out, ' ', a[steps[s].line]);
          break;
        case Op::kRemove:
          append_line(out, '-', a[steps[s].line]);
          break;
        case Op::kAdd:
          append_line(out, '+', b[steps[s].line]);
          break;
      }
    }
    i = end;
  }
  return out;
}

}  // namespace yagi::format
