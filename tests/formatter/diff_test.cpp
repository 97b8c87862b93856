// Unified diffs: the format, and that applying a diff gives the new text.

#include <doctest/doctest.h>

#include <random>
#include <sstream>
#include <vector>

#include "yagi/format/unified_diff.hpp"

using namespace yagi::format;

namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  size_t start = 0;
  while (start < text.size()) {
    const size_t lf = text.find('\n', start);
    const size_t end = lf == std::string::npos ? text.size() : lf + 1;
    lines.push_back(text.substr(start, end - start));
    start = end;
  }
  return lines;
}

/// Applies a unified diff the way patch(1) would, checking every context and removed line.
std::string apply(const std::string& before, const std::string& diff) {
  const std::vector<std::string> old_lines = lines_of(before);
  std::vector<std::string> out;
  size_t next = 0;  // the next old line not yet copied
  std::istringstream in(diff);
  std::string line;
  std::getline(in, line);  // ---
  std::getline(in, line);  // +++
  char last_op = 0;        // of the line before a `\ No newline` marker
  while (std::getline(in, line)) {
    if (line.starts_with("@@ -")) {
      size_t start = std::stoul(line.substr(4));
      const size_t count_at = line.find(',');
      const size_t space = line.find(' ', 4);
      const bool empty = count_at != std::string::npos && count_at < space &&
                         std::stoul(line.substr(count_at + 1)) == 0;
      const size_t first = empty ? start : start - 1;
      while (next < first) out.push_back(old_lines.at(next++));
      continue;
    }
    if (line == "\\ No newline at end of file") {
      // Context and removed lines were copied from the old text as they are.
      if (last_op == '+') out.back().pop_back();
      continue;
    }
    const char op = line.front();
    const std::string body = line.substr(1) + "\n";
    if (op == ' ' || op == '-') {
      REQUIRE(next < old_lines.size());
      const std::string& old = old_lines[next++];
      CHECK((old == body || old + "\n" == body));
      if (op == ' ') out.push_back(old);
    } else {
      REQUIRE(op == '+');
      out.push_back(body);
    }
    last_op = op;
  }
  while (next < old_lines.size()) out.push_back(old_lines[next++]);
  std::string result;
  for (const std::string& l : out) result += l;
  return result;
}

}  // namespace

TEST_CASE("diff: equal texts give nothing") {
  CHECK(unified_diff("a\nb\n", "a\nb\n", "x", "y").empty());
}

TEST_CASE("diff: the unified format") {
  const std::string before = "1\n2\n3\n4\n5\n6\n7\n8\n9\n";
  const std::string after = "1\n2\n3\n4\nfive\n6\n7\n8\n9\n";
  CHECK(unified_diff(before, after, "a/f.y", "b/f.y") ==
        "--- a/f.y\n+++ b/f.y\n@@ -2,7 +2,7 @@\n 2\n 3\n 4\n-5\n+five\n 6\n 7\n 8\n");
  CHECK(unified_diff("a", "b", "x", "y") ==
        "--- x\n+++ y\n@@ -1 +1 @@\n-a\n\\ No newline at end of file\n+b\n"
        "\\ No newline at end of file\n");
  CHECK(unified_diff("", "new\n", "x", "y") == "--- x\n+++ y\n@@ -0,0 +1 @@\n+new\n");
  CHECK(unified_diff("a\n", "a", "x", "y") ==
        "--- x\n+++ y\n@@ -1 +1 @@\n-a\n+a\n\\ No newline at end of file\n");
}

TEST_CASE("diff: distant changes make separate hunks, near ones one") {
  std::string before;
  for (int i = 1; i <= 30; ++i) before += std::to_string(i) + "\n";
  std::string after = before;
  after.replace(after.find("3\n"), 2, "three\n");
  after.replace(after.find("25\n"), 3, "twenty-five\n");
  const std::string diff = unified_diff(before, after, "x", "y");
  CHECK(diff.find("@@ -1,6 +1,6 @@") != std::string::npos);
  CHECK(diff.find("@@ -22,7 +22,7 @@") != std::string::npos);
  CHECK(apply(before, diff) == after);
}

TEST_CASE("diff: applying the diff of random edits gives the new text") {
  std::mt19937 random(7);
  for (int round = 0; round < 200; ++round) {
    std::string before;
    const int count = static_cast<int>(random() % 40);
    for (int i = 0; i < count; ++i)
      before += std::string(1, static_cast<char>('a' + random() % 4)) + "\n";
    if (random() % 3 == 0 && !before.empty()) before.pop_back();
    std::vector<std::string> lines = lines_of(before);
    for (int edit = 0; edit < 5; ++edit) {
      const size_t at = lines.empty() ? 0 : random() % (lines.size() + 1);
      if (random() % 2 == 0 && at < lines.size()) {
        lines.erase(lines.begin() + static_cast<long>(at));
      } else {
        lines.insert(lines.begin() + static_cast<long>(at),
                     std::string(1, static_cast<char>('a' + random() % 4)) + "\n");
      }
    }
    std::string after;
    for (const std::string& l : lines) after += l;
    if (random() % 4 == 0 && !after.empty() && after.back() == '\n') after.pop_back();
    CAPTURE(before);
    CAPTURE(after);
    const std::string diff = unified_diff(before, after, "x", "y");
    CHECK(diff.empty() == (before == after));
    if (!diff.empty()) CHECK(apply(before, diff) == after);
  }
}
