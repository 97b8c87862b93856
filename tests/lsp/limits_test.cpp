// The cap on published diagnostics (limit_diagnostics): errors are kept first, the order of
// the document stays, and one summary says how many were left out.

#include <doctest/doctest.h>

#include "diagnostics.hpp"

using namespace yagi::lsp;

namespace {

LspDiagnostic at(uint32_t offset, int severity) {
  return LspDiagnostic{yagi::ByteRange{offset, offset + 1}, false,
                       json{{"range",
                             {{"start", {{"line", offset}, {"character", 0}}},
                              {"end", {{"line", offset}, {"character", 1}}}}},
                            {"severity", severity},
                            {"message", "d" + std::to_string(offset)}},
                       ""};
}

}  // namespace

TEST_CASE("limit_diagnostics leaves a short list alone") {
  std::vector<LspDiagnostic> list{at(0, 2), at(1, 1)};
  limit_diagnostics(list, 2);
  REQUIRE(list.size() == 2);
  CHECK(list[0].item["message"] == "d0");
  CHECK(list[1].item["message"] == "d1");
}

TEST_CASE("limit_diagnostics keeps errors first, in document order, and adds a summary") {
  // warnings at 0..3, errors at 4 and 6, a hint at 5
  std::vector<LspDiagnostic> list{at(0, 2), at(1, 2), at(2, 2), at(3, 2),
                                  at(4, 1), at(5, 4), at(6, 1)};
  limit_diagnostics(list, 3);
  REQUIRE(list.size() == 4);
  CHECK(list[0].item["message"] == "d0");  // the first warning
  CHECK(list[1].item["message"] == "d4");  // both errors
  CHECK(list[2].item["message"] == "d6");
  const LspDiagnostic& summary = list[3];
  CHECK(summary.item["message"] == "4 more diagnostics not shown (at most 3 per document)");
  CHECK(summary.item["severity"] == 3);
  CHECK(summary.item["range"]["start"]["line"] == 1);  // the first one left out
  CHECK(summary.syntax);  // not carried through edits as a semantic finding
  CHECK(summary.body.find("\"message\":\"4 more diagnostics not shown") != std::string::npos);
}

TEST_CASE("limit_diagnostics: one left out is singular") {
  std::vector<LspDiagnostic> list{at(0, 1), at(1, 1)};
  limit_diagnostics(list, 1);
  REQUIRE(list.size() == 2);
  CHECK(list[1].item["message"] == "1 more diagnostic not shown (at most 1 per document)");
}
