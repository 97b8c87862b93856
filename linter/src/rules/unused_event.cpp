// L304: an exogenous event whose occurrence the program can never notice: its body assigns no
// relation, or only relations that nothing outside event bodies reads. The robot may report
// it, but nothing the program does depends on it, which usually means the program forgot to
// wait for it or reads the wrong relation.

#include <algorithm>

#include "rules.hpp"

namespace yagi::lint::rules {

namespace {

void check(const RuleContext& cx, Reporter& out) {
  for (const ast::Item* item : cx.program.items) {
    const auto* event = std::get_if<ast::EventDecl>(&item->node);
    if (event == nullptr || cx.model.event(event->name.text) != event) continue;
    std::vector<std::string> written;
    bool observed = false;
    for (const auto& [relation, writes] : cx.facts.writes) {
      bool by_this = false;
      for (const auto& w : writes) by_this = by_this || w.place.event == event;
      if (!by_this) continue;
      written.push_back(relation);
      const auto reads = cx.facts.reads.find(relation);
      if (reads == cx.facts.reads.end()) continue;
      for (const auto& r : reads->second) observed = observed || r.place.event == nullptr;
    }
    if (observed) continue;
    std::sort(written.begin(), written.end());
    std::string what = "changes no relation";
    if (!written.empty()) {
      what = "changes only ";
      for (size_t i = 0; i < written.size(); ++i) {
        what += (i == 0 ? "" : ", ") + quoted(written[i]);
      }
      what += ", which nothing outside event bodies reads";
    }
    out.report(event->name.range, "exogenous event " + quoted(event->name.text) + " " + what +
                                      ": the program can never notice that it happened");
  }
}

const FunctionRule kRule{{"L304", "unused-event", Level::kWarning, Category::kNames,
                          "an exogenous event changes nothing that the program reads", "", true},
                         check};

}  // namespace

const Rule& unused_event() { return kRule; }

}  // namespace yagi::lint::rules
