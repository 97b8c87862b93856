#include "code_lens.hpp"

#include <variant>

namespace yagi::lsp {
namespace {

json lens(const Analysis& analysis, const SourceRange& range, Encoding encoding,
          const std::string& title, const std::string& command, json argument) {
  // A lens sits on the first line of what it is about.
  const ByteRange start{range.bytes.begin, range.bytes.begin};
  return json{{"range", to_range(analysis.source(), start, encoding)},
              {"command",
               {{"title", title}, {"command", command}, {"arguments", json::array({argument})}}}};
}

}  // namespace

json code_lenses(const Analysis& analysis, const std::string& uri, Encoding encoding) {
  json out = json::array();
  if (!analysis.program.loaded) return out;
  bool program_lens = false;
  for (const ast::Item* item : analysis.program.items) {
    if (const auto* statement = std::get_if<ast::Statement>(&item->node)) {
      if (statement->range.file != analysis.file) continue;
      if (!program_lens) {
        out.push_back(lens(analysis, statement->range, encoding, "▶ Run program", "yagi.run",
                           {{"uri", uri}}));
        program_lens = true;
      }
      if (statement->kind == ast::Statement::Kind::kTest && statement->condition) {
        const ByteRange& r = statement->condition->range.bytes;
        const std::string& text = analysis.source().text;
        if (r.end <= text.size() && r.begin <= r.end) {
          out.push_back(
              lens(analysis, statement->range, encoding, "Evaluate", "yagi.evaluate",
                   {{"uri", uri}, {"expression", text.substr(r.begin, r.end - r.begin)}}));
        }
      }
    } else if (const auto* proc = std::get_if<ast::ProcDecl>(&item->node)) {
      if (proc->range.file != analysis.file) continue;
      json parameters = json::array();
      for (const ast::Variable& p : proc->parameters) parameters.push_back("$" + p.name);
      out.push_back(
          lens(analysis, proc->range, encoding, "▶ Run", "yagi.run",
               {{"uri", uri}, {"procedure", proc->name.text}, {"parameters", parameters}}));
    }
  }
  return out;
}

}  // namespace yagi::lsp
