// The workspace scan: the gitignore matcher, the Bison detection of `.y` files, the index and
// its include graph, and workspace symbols.

#include <doctest/doctest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "detect.hpp"
#include "gitignore.hpp"
#include "uri.hpp"
#include "workspace.hpp"
#include "workspace_index.hpp"
#include "workspace_symbols.hpp"

using namespace yagi::lsp;
using yagi::Encoding;
namespace fs = std::filesystem;

namespace {

struct TempTree {
  fs::path root;
  TempTree() {
    root = fs::temp_directory_path() / ("yagi-lsp-index-" + std::to_string(::getpid()) + "-" +
                                        std::to_string(reinterpret_cast<uintptr_t>(this)));
    fs::create_directories(root);
  }
  ~TempTree() { fs::remove_all(root); }
  std::string write(const std::string& name, const std::string& text) const {
    fs::create_directories((root / name).parent_path());
    std::ofstream(root / name, std::ios::binary) << text;
    return (root / name).string();
  }
  std::string path(const std::string& name) const { return (root / name).string(); }
};

std::vector<std::string> indexed_names(const WorkspaceIndex& index, const fs::path& root) {
  std::vector<std::string> out;
  index.visit([&](const IndexedFile& f) {
    out.push_back(fs::path(f.path).lexically_relative(root).string());
  });
  return out;
}

}  // namespace

TEST_CASE("gitignore: globs") {
  CHECK(glob_match("*.y", "a.y"));
  CHECK_FALSE(glob_match("*.y", "d/a.y"));  // `*` never crosses `/`
  CHECK_FALSE(glob_match("*.y", "a.yagi"));
  CHECK(glob_match("a?c", "abc"));
  CHECK_FALSE(glob_match("a?c", "a/c"));
  CHECK(glob_match("**/x.y", "x.y"));
  CHECK(glob_match("**/x.y", "a/b/x.y"));
  CHECK(glob_match("a/**", "a/b"));
  CHECK(glob_match("a/**", "a/b/c.y"));
  CHECK_FALSE(glob_match("a/**", "a"));
  CHECK(glob_match("a/**/b", "a/b"));
  CHECK(glob_match("a/**/b", "a/x/y/b"));
  CHECK_FALSE(glob_match("a/**/b", "a/x/c"));
  CHECK(glob_match("x**y", "xaby"));  // not a whole segment: a plain `*`
  CHECK_FALSE(glob_match("x**y", "xa/by"));
  CHECK(glob_match("[a-c]x", "bx"));
  CHECK_FALSE(glob_match("[a-c]x", "dx"));
  CHECK(glob_match("[!a]x", "bx"));
  CHECK_FALSE(glob_match("[!a]x", "ax"));
  CHECK(glob_match("\\*", "*"));
  CHECK_FALSE(glob_match("\\*", "a"));
  CHECK(glob_match("[x", "[x"));  // an unclosed class is a literal `[`
}

TEST_CASE("gitignore: rules of one file") {
  const IgnoreRules rules(
      "# comment\n"
      "\n"
      "*.y\n"
      "!keep.y\n"
      "build/\n"
      "/top.yagi\n"
      "doc/*.yagi\n"
      "trailing.y   \n"
      "\\#hash.y\r\n");
  CHECK(rules.match("a.y", false) == true);
  CHECK(rules.match("d/a.y", false) == true);    // no `/` in the pattern: any depth
  CHECK(rules.match("keep.y", false) == false);  // re-included by the later `!`
  CHECK(rules.match("build", true) == true);
  CHECK_FALSE(rules.match("build", false).has_value());  // `build/` is for directories only
  CHECK(rules.match("top.yagi", false) == true);
  CHECK_FALSE(rules.match("d/top.yagi", false).has_value());  // anchored by the leading `/`
  CHECK(rules.match("doc/x.yagi", false) == true);
  CHECK_FALSE(rules.match("a/doc/x.yagi", false).has_value());  // a middle `/` anchors too
  CHECK(rules.match("#hash.y", false) == true);
  CHECK_FALSE(rules.match("comment", false).has_value());
  CHECK(IgnoreRules("# only a comment\n\n").empty());
}

TEST_CASE("gitignore: a deeper file overrides a shallower one") {
  IgnoreStack stack;
  stack.push("", IgnoreRules("*.y\n"));
  stack.push("sub", IgnoreRules("!b.y\n"));
  CHECK(stack.ignored("a.y", false));
  CHECK(stack.ignored("b.y", false));
  CHECK_FALSE(stack.ignored("sub/b.y", false));
  CHECK(stack.ignored("sub/c.y", false));
  CHECK_FALSE(stack.ignored("sub/c.yagi", false));
  stack.pop();
  CHECK(stack.ignored("sub/b.y", false));
}

TEST_CASE("detect: Bison and YAGI .y files") {
  CHECK(detect_dot_y_language("%token NUM\n%%\nexp: NUM;\n%%\n") == DotYLanguage::kBison);
  CHECK(detect_dot_y_language("%{\n#include <x.h>\n%}\n") == DotYLanguage::kBison);
  CHECK(detect_dot_y_language("%type <val> exp\n") == DotYLanguage::kBison);
  // Any Bison marker wins over YAGI evidence.
  CHECK(detect_dot_y_language("fluent f;\n%%\n") == DotYLanguage::kBison);
  CHECK(detect_dot_y_language("fluent at[String];\n") == DotYLanguage::kYagi);
  CHECK(detect_dot_y_language("  action go($to)\nend action\n") == DotYLanguage::kYagi);
  CHECK(detect_dot_y_language("@include \"lib.y\";\n") == DotYLanguage::kYagi);
  CHECK(detect_dot_y_language("$x = \"a\";\n") == DotYLanguage::kYagi);
  CHECK(detect_dot_y_language("$x == \"a\"\n") == DotYLanguage::kUnknown);
  CHECK(detect_dot_y_language("test <\"a\"> in f;\n") == DotYLanguage::kYagi);
  CHECK(detect_dot_y_language("end foreach\n") == DotYLanguage::kUnknown);
  // Markers inside comments and strings do not count.
  CHECK(detect_dot_y_language("// fluent f;\n/* proc p()\n*/ \"\nfluent g;\"\n") ==
        DotYLanguage::kUnknown);
  CHECK(detect_dot_y_language("") == DotYLanguage::kUnknown);
  CHECK(is_yagi_file("x.yagi", ""));
  CHECK_FALSE(is_yagi_file("x.y", ""));
  CHECK_FALSE(is_yagi_file("x.txt", "fluent f;\n"));
}

TEST_CASE("index: one file's declarations and includes") {
  const std::optional<IndexedFile> f = index_text(
      "/w/main.y",
      "@include \"lib/common.y\";\n// é\n/* é */ fluent ete[String];\nfact size[String];\n"
      "action go($x)\nend action\nproc p()\n  go(\"a\");\nend proc\n"
      "exogenous-event e()\n  ;\nend exogenous-event\n",
      Encoding::kUtf16);
  REQUIRE(f.has_value());
  REQUIRE(f->symbols.size() == 5);
  CHECK(f->symbols[0].name == "ete");
  CHECK(f->symbols[0].detail == "fluent");
  CHECK(f->symbols[0].start == yagi::Position{2, 15});  // UTF-16 units: `é` is one
  CHECK(f->symbols[0].end == yagi::Position{2, 18});
  CHECK(f->symbols[1].detail == "fact");
  CHECK(f->symbols[2].detail == "action");
  CHECK(f->symbols[3].detail == "proc");
  CHECK(f->symbols[4].detail == "exogenous-event");
  CHECK(f->includes == std::vector<std::string>{"/w/lib/common.y"});
  CHECK_FALSE(index_text("/w/g.y", "%token A\n%%\n", Encoding::kUtf16).has_value());
}

TEST_CASE("index: the scan honours .gitignore, skips Bison, follows subdirectories") {
  TempTree t;
  t.write(".gitignore", "out/\n*.tmp.y\n!keep.tmp.y\n");
  t.write("a.y", "@include \"lib/common.y\";\ngo();\n");
  t.write("lib/common.y", "action go()\nend action\n");
  t.write("lib/.gitignore", "old.yagi\n");
  t.write("lib/old.yagi", "fluent old;\n");
  t.write("deep/er/x.yagi", "fluent x;\n");
  t.write("out/gen.y", "fluent generated;\n");
  t.write("scratch.tmp.y", "fluent scratch;\n");
  t.write("keep.tmp.y", "fluent keep;\n");
  t.write("grammar.y", "%token NUM\n%%\nexp: NUM;\n");
  t.write("notes.txt", "fluent notes;\n");
  t.write(".git/HEAD.y", "fluent git;\n");

  WorkspaceIndex index;
  ScanSummary summary;
  index.start({t.root.string()}, Encoding::kUtf16, [&](const ScanSummary& s) { summary = s; });
  index.wait();
  CHECK_FALSE(index.scanning());
  CHECK(summary.files == 4);
  CHECK(summary.skipped == 1);  // grammar.y
  CHECK_FALSE(summary.capped);
  CHECK(indexed_names(index, t.root) ==
        std::vector<std::string>{"a.y", "deep/er/x.yagi", "keep.tmp.y", "lib/common.y"});
  CHECK(index.includers(t.path("lib/common.y"), {}) == std::vector<std::string>{t.path("a.y")});

  // Watched-file events: an ignored file stays out, a new file comes in, a deleted one goes.
  t.write("out/more.y", "fluent more;\n");
  index.update(t.path("out/more.y"));
  t.write("lib/new.y", "fluent newer;\n");
  index.update(t.path("lib/new.y"));
  index.remove(t.path("keep.tmp.y"));
  CHECK(indexed_names(index, t.root) ==
        std::vector<std::string>{"a.y", "deep/er/x.yagi", "lib/common.y", "lib/new.y"});
  // A file that became Bison leaves the index.
  t.write("lib/new.y", "%%\n");
  index.update(t.path("lib/new.y"));
  CHECK(index.size() == 3);
  // Outside every root: not indexed.
  index.update("/nonexistent-root/x.y");
  CHECK(index.size() == 3);
}

TEST_CASE("index: caps on files and bytes") {
  TempTree t;
  for (int i = 0; i < 5; ++i) t.write("f" + std::to_string(i) + ".yagi", "fluent f;\n");
  t.write("z_big.yagi", std::string(2000, ' ') + "fluent big;\n");
  {
    WorkspaceIndex index(IndexLimits{3, 1u << 20, 50u << 20, 64});
    ScanSummary summary;
    index.start({t.root.string()}, Encoding::kUtf16, [&](const ScanSummary& s) { summary = s; });
    index.wait();
    CHECK(summary.capped);
    CHECK(summary.files == 3);
    CHECK(index.size() == 3);
  }
  {
    WorkspaceIndex index(IndexLimits{100, 1000, 50u << 20, 64});  // z_big.yagi is over 1000 bytes
    ScanSummary summary;
    index.start({t.root.string()}, Encoding::kUtf16, [&](const ScanSummary& s) { summary = s; });
    index.wait();
    CHECK_FALSE(summary.capped);
    CHECK(summary.files == 5);
    CHECK(summary.skipped == 1);
  }
  {
    WorkspaceIndex index(IndexLimits{100, 1u << 20, 25, 64});  // 25 bytes: two small files
    ScanSummary summary;
    index.start({t.root.string()}, Encoding::kUtf16, [&](const ScanSummary& s) { summary = s; });
    index.wait();
    CHECK(summary.capped);
    CHECK(summary.files == 2);
  }
}

TEST_CASE("index: includers are transitive, open buffers override the disk") {
  TempTree t;
  t.write("c.y", "fluent c;\n");
  t.write("b.y", "@include \"c.y\";\n");
  t.write("a.y", "@include \"b.y\";\n");
  t.write("other.y", "fluent o;\n");
  WorkspaceIndex index;
  index.start({t.root.string()}, Encoding::kUtf16, nullptr);
  index.wait();
  CHECK(index.includers(t.path("c.y"), {}) ==
        std::vector<std::string>{t.path("a.y"), t.path("b.y")});
  // b.y's buffer no longer includes c.y; other.y's buffer does.
  const std::map<std::string, std::vector<std::string>> overrides = {
      {t.path("b.y"), {}}, {t.path("other.y"), {t.path("c.y")}}};
  CHECK(index.includers(t.path("c.y"), overrides) == std::vector<std::string>{t.path("other.y")});
}

TEST_CASE("workspace symbols: subsequence query, open buffers win over the disk") {
  CHECK(subsequence_match("", "anything"));
  CHECK(subsequence_match("gRt", "greet"));
  CHECK_FALSE(subsequence_match("tg", "greet"));

  TempTree t;
  t.write("lib.y", "fluent greeted[String];\naction greet($who)\nend action\n");
  t.write("main.y", "proc say_greeting()\n  ;\nend proc\nfluent g_r_e_e_t;\nfluent unrelated;\n");
  WorkspaceIndex index;
  index.start({t.root.string()}, Encoding::kUtf16, nullptr);
  index.wait();
  Workspace ws;
  json all = workspace_symbols(ws, index, "greet", Encoding::kUtf16);
  REQUIRE(all.size() == 4);
  CHECK(all[0]["name"] == "greet");         // equal
  CHECK(all[1]["name"] == "greeted");       // a prefix
  CHECK(all[2]["name"] == "say_greeting");  // a substring
  CHECK(all[3]["name"] == "g_r_e_e_t");     // a subsequence only
  CHECK(all[3]["location"]["uri"] == uri_of_path(t.path("main.y")));
  CHECK(all[3]["containerName"] == "main.y");
  CHECK(all[3]["kind"] == 13);
  CHECK(workspace_symbols(ws, index, "GREET", Encoding::kUtf16).size() == 4);
  CHECK(workspace_symbols(ws, index, "zz", Encoding::kUtf16).empty());
  CHECK(workspace_symbols(ws, index, "", Encoding::kUtf16).size() == 5);
  CHECK(workspace_symbols(ws, index, "", Encoding::kUtf16, 2).size() == 2);  // the limit

  // The open buffer of main.y declares something else: the disk's symbols are gone.
  ws.open(uri_of_path(t.path("main.y")), 1, "fluent greetings;\n");
  all = workspace_symbols(ws, index, "greet", Encoding::kUtf16);
  REQUIRE(all.size() == 3);
  CHECK(all[2]["name"] == "greetings");
  CHECK(all[2]["location"]["range"]["start"] == json{{"line", 0}, {"character", 7}});
}
