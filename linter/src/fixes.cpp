#include "yagi/lint/fixes.hpp"

#include <algorithm>

#include "yagi/frontend/overlay_loader.hpp"

namespace yagi::lint {

std::string apply_edits(const std::string& text, std::vector<TextEdit> edits) {
  std::sort(edits.begin(), edits.end(), [](const TextEdit& a, const TextEdit& b) {
    return a.range.bytes.begin > b.range.bytes.begin;
  });
  std::string out = text;
  for (const TextEdit& e : edits) {
    const uint32_t begin =
        std::min<uint32_t>(e.range.bytes.begin, static_cast<uint32_t>(out.size()));
    const uint32_t end =
        std::clamp<uint32_t>(e.range.bytes.end, begin, static_cast<uint32_t>(out.size()));
    out.replace(begin, end - begin, e.new_text);
  }
  return out;
}

FixPass apply_fixes(const frontend::Program& program, const std::vector<Finding>& findings,
                    bool include_unsafe) {
  std::map<FileId, std::vector<TextEdit>> taken;
  size_t applied = 0;
  auto overlaps = [&](const TextEdit& e) {
    for (const TextEdit& t : taken[e.range.file]) {
      const ByteRange& a = e.range.bytes;
      const ByteRange& b = t.range.bytes;
      // Touching edits are fine; two insertions at one point would race for the order.
      if (a.begin < b.end && b.begin < a.end) return true;
      if (a.begin == b.begin && (a.begin == a.end || b.begin == b.end)) return true;
    }
    return false;
  };
  for (const Finding& f : findings) {
    if (!f.diagnostic.fix || !f.applicability) continue;
    if (*f.applicability == Applicability::kUnsafe && !include_unsafe) continue;
    const auto& edits = f.diagnostic.fix->edits;
    const bool usable =
        !edits.empty() && std::none_of(edits.begin(), edits.end(), [&](const TextEdit& e) {
          return !e.range.valid() || overlaps(e);
        });
    if (!usable) continue;
    for (const TextEdit& e : edits) taken[e.range.file].push_back(e);
    ++applied;
  }
  FixPass pass;
  pass.applied = applied;
  for (auto& [file, edits] : taken) {
    const SourceFile& source = program.sources.file(file);
    pass.texts[source.path] = apply_edits(source.text, std::move(edits));
  }
  return pass;
}

namespace {

bool has_syntax_errors(const frontend::Program& program) {
  for (const Diagnostic& d : program.diagnostics.all()) {
    if (d.code >= "E001" && d.code <= "E005") return true;
  }
  return false;
}

size_t core_errors(const LintResult& result) {
  return static_cast<size_t>(std::count_if(
      result.findings.begin(), result.findings.end(),
      [](const Finding& f) { return f.core && f.diagnostic.severity == Severity::kError; }));
}

}  // namespace

FixResult fix_program(const std::string& root, frontend::SourceLoader& loader,
                      const LintConfig& config, bool include_unsafe, int max_passes) {
  FixResult out;
  frontend::OverlayLoader overlay(loader);
  LintedProgram current = lint_file(root, overlay, config);
  if (!current.program.loaded) {
    out.stopped = current.program.load_error;
    return out;
  }
  if (has_syntax_errors(current.program)) {
    out.stopped = "the program has syntax errors; fix them first (no fixes applied)";
    out.result = std::move(current.result);
    return out;
  }
  for (int pass = 0; pass < max_passes; ++pass) {
    // A program-scoped finding in an included file may not hold for the other programs that
    // include it, so its fix waits until that file is linted (or fixed) as a root.
    std::vector<Finding> eligible;
    for (const Finding& f : current.result.findings) {
      if (!f.program_scoped || f.diagnostic.range.file == 0) eligible.push_back(f);
    }
    FixPass fixes = apply_fixes(current.program, eligible, include_unsafe);
    if (fixes.applied == 0) break;
    std::map<std::string, std::string> before;
    for (const auto& [path, text] : fixes.texts) {
      for (FileId id = 0; id < current.program.sources.size(); ++id) {
        if (current.program.sources.file(id).path == path) {
          before[path] = current.program.sources.file(id).text;
        }
      }
      overlay.set(path, text);
    }
    LintedProgram next = lint_file(root, overlay, config);
    if (!next.program.loaded || has_syntax_errors(next.program) ||
        core_errors(next.result) > core_errors(current.result)) {
      // Never hand back a program that is worse than the one we were given.
      for (const auto& [path, text] : before) overlay.set(path, text);
      out.stopped = "a fix pass would have produced errors; it was not applied";
      break;
    }
    for (const auto& [path, text] : fixes.texts) {
      out.original.emplace(path, before[path]);  // keeps the first pass's original
      out.fixed[path] = text;
    }
    out.applied += fixes.applied;
    current = std::move(next);
  }
  out.result = std::move(current.result);
  return out;
}

namespace {

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  size_t start = 0;
  while (start < text.size()) {
    const size_t end = text.find('\n', start);
    if (end == std::string::npos) {
      lines.push_back(text.substr(start));
      break;
    }
    lines.push_back(text.substr(start, end - start + 1));
    start = end + 1;
  }
  return lines;
}

enum class Op { kEqual, kDelete, kInsert };

/// Myers' O(ND) shortest edit script over lines.
std::vector<Op> edit_script(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  const int n = static_cast<int>(a.size());
  const int m = static_cast<int>(b.size());
  const int max = n + m;
  std::vector<int> v(2 * static_cast<size_t>(max) + 2, 0);
  std::vector<std::vector<int>> trace;
  auto at = [&](int k) -> int& { return v[static_cast<size_t>(k + max + 1)]; };
  int found = -1;
  for (int d = 0; d <= max && found < 0; ++d) {
    trace.push_back(v);
    for (int k = -d; k <= d; k += 2) {
      int x = (k == -d || (k != d && at(k - 1) < at(k + 1))) ? at(k + 1) : at(k - 1) + 1;
      int y = x - k;
      while (x < n && y < m && a[static_cast<size_t>(x)] == b[static_cast<size_t>(y)]) {
        ++x;
        ++y;
      }
      at(k) = x;
      if (x >= n && y >= m) {
        found = d;
        break;
      }
    }
  }
  std::vector<Op> ops;
  int x = n;
  int y = m;
  for (int d = found; d > 0; --d) {
    const std::vector<int>& prev = trace[static_cast<size_t>(d)];
    auto pv = [&](int k) { return prev[static_cast<size_t>(k + max + 1)]; };
    const int k = x - y;
    const int prev_k = (k == -d || (k != d && pv(k - 1) < pv(k + 1))) ? k + 1 : k - 1;
    const int prev_x = pv(prev_k);
    const int prev_y = prev_x - prev_k;
    while (x > prev_x && y > prev_y) {
      ops.push_back(Op::kEqual);
      --x;
      --y;
    }
    ops.push_back(x == prev_x ? Op::kInsert : Op::kDelete);
    x = prev_x;
    y = prev_y;
  }
  while (x > 0 && y > 0) {
    ops.push_back(Op::kEqual);
    --x;
    --y;
  }
  std::reverse(ops.begin(), ops.end());
  return ops;
}

std::string with_newline(const std::string& line) {
  if (!line.empty() && line.back() == '\n') return line;
  return line + "\n\\ No newline at end of file\n";
}

}  // namespace

std::string unified_diff(const std::string& path, const std::string& before,
                         const std::string& after) {
  if (before == after) return "";
  const auto a = split_lines(before);
  const auto b = split_lines(after);
  // Only the part between the common first and last lines needs the (quadratic-memory)
  // search for the shortest edit script.
  size_t prefix = 0;
  while (prefix < a.size() && prefix < b.size() && a[prefix] == b[prefix]) ++prefix;
  size_t suffix = 0;
  while (suffix < a.size() - prefix && suffix < b.size() - prefix &&
         a[a.size() - 1 - suffix] == b[b.size() - 1 - suffix]) {
    ++suffix;
  }
  const std::vector<std::string> a_mid(a.begin() + static_cast<long>(prefix),
                                       a.end() - static_cast<long>(suffix));
  const std::vector<std::string> b_mid(b.begin() + static_cast<long>(prefix),
                                       b.end() - static_cast<long>(suffix));
  std::vector<Op> ops(prefix, Op::kEqual);
  const std::vector<Op> middle = edit_script(a_mid, b_mid);
  ops.insert(ops.end(), middle.begin(), middle.end());
  ops.insert(ops.end(), suffix, Op::kEqual);
  constexpr size_t kContext = 3;
  std::string out = "--- a/" + path + "\n+++ b/" + path + "\n";
  size_t i = 0;
  // Positions in a and b at each op.
  std::vector<std::pair<size_t, size_t>> pos;
  size_t x = 0;
  size_t y = 0;
  for (Op op : ops) {
    pos.emplace_back(x, y);
    if (op != Op::kInsert) ++x;
    if (op != Op::kDelete) ++y;
  }
  while (i < ops.size()) {
    if (ops[i] == Op::kEqual) {
      ++i;
      continue;
    }
    // A hunk: from kContext equal lines before the change to kContext after the last change
    // that is separated from the next one by at most 2 * kContext equal lines.
    size_t start = i >= kContext ? i - kContext : 0;
    while (start < i && ops[start] != Op::kEqual) ++start;
    size_t end = i;
    while (true) {
      while (end < ops.size() && ops[end] != Op::kEqual) ++end;
      size_t equal = end;
      while (equal < ops.size() && ops[equal] == Op::kEqual) ++equal;
      if (equal < ops.size() && equal - end <= 2 * kContext) {
        end = equal;
        continue;
      }
      end = std::min(end + kContext, equal);
      break;
    }
    size_t a_count = 0;
    size_t b_count = 0;
    std::string body;
    for (size_t j = start; j < end; ++j) {
      const auto [ax, by] = pos[j];
      if (ops[j] == Op::kEqual) {
        body += " " + with_newline(a[ax]);
        ++a_count;
        ++b_count;
      } else if (ops[j] == Op::kDelete) {
        body += "-" + with_newline(a[ax]);
        ++a_count;
      } else {
        body += "+" + with_newline(b[by]);
        ++b_count;
      }
    }
    const size_t a_start = a_count == 0 ? pos[start].first : pos[start].first + 1;
    const size_t b_start = b_count == 0 ? pos[start].second : pos[start].second + 1;
    out += "@@ -" + std::to_string(a_start) + "," + std::to_string(a_count) + " +" +
           std::to_string(b_start) + "," + std::to_string(b_count) + " @@\n" + body;
    i = end;
  }
  return out;
}

}  // namespace yagi::lint
