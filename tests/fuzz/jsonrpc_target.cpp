// Fuzz target `jsonrpc`: bytes -> the language server's JSON-RPC reader and dispatcher, with
// the YAGI server registered, so that messages reach the real handlers.
//
// Input, by its first byte:
//  - even: the rest is a client's byte stream, fed to the FrameReader in two pieces (split
//    where the second byte says); every complete body is parsed and dispatched as the message
//    loop does. The seeds are the protocol transcripts, framed (scripts/fuzz.sh).
//  - odd: a scripted client session. The harness initializes (position encoding from the
//    second byte), opens a document (a built-in program, or a text from the input when the
//    third byte is 255: a 2-byte length and the text) and then sends up to 64 requests and
//    notifications chosen by the bytes, at positions and ranges from the bytes.
//
// Invariants: nothing escapes the dispatcher; every message the server sends is valid JSON; in a
// scripted session every request is answered exactly once (a yagi.run at most once: it may
// still be running) and never with InternalError
// (the harness sends only well-formed params, so an internal error is a handler's bug).
//
// Workspace roots (rootUri, rootPath, workspaceFolders) are removed from `initialize`: the
// workspace scan would read the machine's directories on a background thread. Every
// `backend` other than console or sim:... in any message becomes console (tame_backends).

#include <chrono>
#include <map>
#include <mutex>
#include <set>
#include <string>

#include "protocol/dispatcher.hpp"
#include "protocol/framing.hpp"
#include "server.hpp"
#include "support.hpp"
#include "targets.hpp"

namespace yagi::fuzz {
namespace {

using lsp::protocol::json;

const char* const kDocuments[] = {
    "// The hello sample, grown a little.\n"
    "fluent greeted[{\"alice\", \"bob\"}];\n"
    "greeted = {};\n"
    "exogenous-event arrived($who)\n  greeted += <$who>;\nend exogenous-event\n"
    "// Greets $who, once.\n"
    "action greet($who)\nprecondition: not (<$who> in greeted);\neffect: greeted += <$who>;\n"
    "signal: \"hello \" + $who;\nend action\n"
    "proc main()\n  foreach <$p> in {<\"alice\">, <\"bob\">} do\n"
    "    if not (<$p> in greeted) then\n      greet($p);\n    end if\n  end foreach\nend proc\n"
    "main();\n"
    "test exists <$x> in greeted such true;\n",
    "fact f[{\"a\", \"b\", \"c\"}][{\"x1\", ..., \"x3\"}];\nfluent g[String];\n"
    "action look($l) external ($obs)\neffect: g += <$obs>;\nsignal: \"look \" + $l;\nend action\n"
    "search\n  pick <$a, $b> from f such\n    look($a);\n  end pick\nend search\n",
    "fluent broken[String]\nif (true then\n  x = ;\nend while\n",
    "// 😀 ä 漢字\nfluent u[{\"ä\", \"漢字\", \"😀\"}];\r\nu = {<\"😀\">};\r\n",
};

const char* const kInsertions[] = {"x",         "\n",     "(",
                                   ")",         "end if", "\"",
                                   "$v",        "😀",      "fluent n[String];\n",
                                   ";",         " ",      "greet(\"alice\");\n",
                                   "{<\"a\">}", "/*",     "// c\n",
                                   ""};

const char* const kEvaluations[] = {"greeted",
                                    "exists <$x> in greeted such true",
                                    "<\"alice\"> in greeted",
                                    "f",
                                    "g == {}",
                                    "(",
                                    "$x",
                                    "u"};

const char* const kPositionMethods[] = {
    "textDocument/hover",         "textDocument/definition",
    "textDocument/references",    "textDocument/documentHighlight",
    "textDocument/completion",    "textDocument/signatureHelp",
    "textDocument/prepareRename", "textDocument/rename",
    "textDocument/selectionRange"};
const char* const kRangeMethods[] = {"textDocument/codeAction", "textDocument/rangeFormatting",
                                     "textDocument/inlayHint", "textDocument/semanticTokens/range"};
const char* const kDocumentMethods[] = {
    "textDocument/formatting", "textDocument/foldingRange", "textDocument/documentSymbol",
    "textDocument/semanticTokens/full", "textDocument/semanticTokens/full/delta"};

void strip_roots(json& message) {
  if (!message.is_object() || message.value("method", json()) != "initialize") return;
  const auto params = message.find("params");
  if (params == message.end() || !params->is_object()) return;
  params->erase("rootUri");
  params->erase("rootPath");
  params->erase("workspaceFolders");
}

/// Every `backend` (yagi.run arguments, run settings) other than console or sim becomes
/// console: a fuzzed `process:COMMAND` would run a command, `plugin:PATH` load a library.
void tame_backends(json& value) {
  if (value.is_object()) {
    for (auto& [key, item] : value.items()) {
      if (key == "backend" && item.is_string()) {
        const std::string spec = item.get<std::string>();
        if (spec != "console" && !spec.starts_with("sim:")) item = "console";
      } else {
        tame_backends(item);
      }
    }
  } else if (value.is_array()) {
    for (json& item : value) tame_backends(item);
  }
}

class Session {
 public:
  Session()
      : dispatcher_([this](const std::string& message) { sent(message); }), server_(dispatcher_) {}

  void handle(json message) {
    if (dispatcher_.exited()) return;
    strip_roots(message);
    tame_backends(message);
    dispatcher_.handle(message);
    // Deferred work (debounced diagnostics) runs as if its time had come.
    dispatcher_.timers().run_due(lsp::protocol::Timers::Clock::now() + std::chrono::hours(1));
  }

  /// Sends a request with the next id; remembers it must be answered.
  void request(const std::string& method, json params, bool answered_later = false) {
    const int id = ++last_id_;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      answers_[id] = 0;
      methods_[id] = method;
      if (answered_later) later_.insert(id);
    }
    handle(json{{"jsonrpc", "2.0"}, {"id", id}, {"method", method}, {"params", std::move(params)}});
  }
  void notify(const std::string& method, json params) {
    handle(json{{"jsonrpc", "2.0"}, {"method", method}, {"params", std::move(params)}});
  }

  bool exited() const { return dispatcher_.exited(); }
  int last_id() const { return last_id_; }

  /// Every message the server sent was valid JSON.
  void check_sent() {
    const std::lock_guard<std::mutex> lock(mutex_);
    require(invalid_json_.empty(), "the server sent invalid JSON: " + invalid_json_);
  }

  /// Every request answered once (unless `exit` came first, or it is a run still going),
  /// none with InternalError.
  void check_answers() {
    const std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [id, count] : answers_) {
      require(count == 1 || (count == 0 && (dispatcher_.exited() || later_.count(id) != 0)),
              "request " + std::to_string(id) + " (" + methods_[id] + ") was answered " +
                  std::to_string(count) + " times");
    }
    require(internal_error_.empty(), "a well-formed request failed: " + internal_error_);
  }

 private:
  /// The sender: called on the message thread, and on a run's worker thread.
  void sent(const std::string& text) {
    const json message = json::parse(text, nullptr, false);
    const std::lock_guard<std::mutex> lock(mutex_);
    if (message.is_discarded() && invalid_json_.empty()) invalid_json_ = excerpt(text);
    if (!message.is_object() || message.contains("method")) return;
    const auto id = message.find("id");
    if (id != message.end() && id->is_number_integer()) {
      const auto it = answers_.find(id->get<int>());
      if (it != answers_.end()) ++it->second;
    }
    if (message.contains("error") && message["error"].is_object() &&
        message["error"].value("code", 0) == -32603 && internal_error_.empty()) {
      internal_error_ = message["error"].value("message", std::string());
    }
  }

  // What the sender records comes first: a run's worker may still send while the server
  // (and so its worker) is being destroyed.
  std::mutex mutex_;
  std::map<int, int> answers_;
  std::map<int, std::string> methods_;
  std::set<int> later_;  // yagi.run: answered when the run ends, on its worker thread
  std::string internal_error_;
  std::string invalid_json_;  // the first message sent that does not parse
  int last_id_ = 0;
  lsp::protocol::Dispatcher dispatcher_;
  lsp::Server server_;
};

void raw_stream(ByteReader& in) {
  const uint8_t split = in.u8();
  const std::string bytes = in.rest();
  const size_t at = bytes.empty() ? 0 : split % (bytes.size() + 1);
  Session session;
  lsp::protocol::FrameReader reader;
  const std::string_view all(bytes);
  for (const std::string_view piece : {all.substr(0, at), all.substr(at)}) {
    reader.feed(piece);
    while (std::optional<std::string> body = reader.next()) {
      json value = json::parse(*body, nullptr, false);
      if (value.is_discarded()) continue;
      session.handle(std::move(value));
    }
  }
  session.check_sent();
}

json position(ByteReader& in) {
  const uint8_t line = in.u8();
  const uint8_t character = in.u8();
  // Mostly inside a short document; sometimes far past its end.
  const int l = line >= 240 ? 1000 * (line - 239) : line % 24;
  return json{{"line", l}, {"character", character >= 250 ? 100000 : character % 40}};
}

json range(ByteReader& in) {
  json start = position(in);
  return json{{"start", start}, {"end", position(in)}};
}

void scripted(ByteReader& in) {
  Session session;
  const uint8_t encoding = in.u8();
  const char* encodings[] = {"utf-16", "utf-8", "utf-32"};
  json capabilities = {{"general", {{"positionEncodings", {encodings[encoding % 3]}}}},
                       {"workspace", {{"workspaceEdit", {{"documentChanges", encoding >= 128}}}}}};
  session.request("initialize",
                  json{{"capabilities", capabilities},
                       {"initializationOptions", {{"diagnosticsDelay", encoding % 2 ? 0 : 150}}}});
  session.notify("initialized", json::object());

  const uint8_t which = in.u8();
  std::string text;
  if (which == 255) {
    text = in.bytes(in.u16());
  } else {
    text = kDocuments[which % std::size(kDocuments)];
  }
  const std::string uri = "file:///fuzz/main.y";
  int version = 1;
  const auto document = [&] { return json{{"uri", uri}}; };
  const auto open = [&] {
    session.notify(
        "textDocument/didOpen",
        json{{"textDocument",
              {{"uri", uri}, {"languageId", "yagi"}, {"version", version}, {"text", text}}}});
  };
  // Client strings must be valid UTF-8 to be sent at all (a real client's JSON encoder would
  // refuse them, and so does ours); keep the text only when it is.
  try {
    (void)json(text).dump();
  } catch (const json::exception&) {
    text = kDocuments[0];
  }
  open();

  for (int op = 0; op < 64 && !in.empty() && !session.exited(); ++op) {
    const uint8_t kind = in.u8();
    switch (kind % 16) {
      case 0:
      case 1:
      case 2: {
        const char* method = kPositionMethods[in.u8() % std::size(kPositionMethods)];
        json params{{"textDocument", document()}, {"position", position(in)}};
        const std::string m(method);
        if (m == "textDocument/references") params["context"] = {{"includeDeclaration", true}};
        if (m == "textDocument/rename") params["newName"] = kind >= 128 ? "renamed" : "$w";
        if (m == "textDocument/selectionRange") {
          params["positions"] = json::array({params["position"], position(in)});
        }
        session.request(method, std::move(params));
        break;
      }
      case 3:
      case 4: {
        const char* method = kRangeMethods[in.u8() % std::size(kRangeMethods)];
        json params{{"textDocument", document()}, {"range", range(in)}};
        const std::string m(method);
        if (m == "textDocument/codeAction") {
          params["context"] = {{"diagnostics", json::array()}};
          if (kind >= 128) params["context"]["only"] = {"source.fixAll"};
        }
        if (m == "textDocument/rangeFormatting") {
          params["options"] = {{"tabSize", 1 + kind % 8}, {"insertSpaces", true}};
        }
        session.request(method, std::move(params));
        break;
      }
      case 5: {
        const char* method = kDocumentMethods[in.u8() % std::size(kDocumentMethods)];
        json params{{"textDocument", document()}};
        const std::string m(method);
        if (m == "textDocument/formatting") {
          params["options"] = {{"tabSize", 1 + kind % 8}, {"insertSpaces", true}};
        }
        if (m == "textDocument/semanticTokens/full/delta") {
          params["previousResultId"] = std::to_string(kind % 4);
        }
        session.request(method, std::move(params));
        break;
      }
      case 6:
      case 7:
      case 8: {
        const json r = range(in);
        const std::string inserted = kInsertions[in.u8() % std::size(kInsertions)];
        json change =
            kind >= 250 ? json{{"text", inserted}} : json{{"range", r}, {"text", inserted}};
        session.notify("textDocument/didChange",
                       json{{"textDocument", {{"uri", uri}, {"version", ++version}}},
                            {"contentChanges", json::array({change})}});
        break;
      }
      case 9:
        session.request("workspace/symbol", json{{"query", kind >= 128 ? "" : "gr"}});
        break;
      case 10:
        if (kind >= 128) {
          session.notify("textDocument/didClose", json{{"textDocument", document()}});
        } else {
          open();
        }
        break;
      case 11:
        session.notify("workspace/didChangeConfiguration",
                       json{{"settings",
                             {{"yagi",
                               {{"inlayHints", {{"enabled", kind >= 128}}},
                                {"lint", {{"configPath", nullptr}}}}}}}});
        break;
      case 12:
        session.notify("$/cancelRequest", json{{"id", session.last_id() + (kind >= 128 ? 1 : 0)}});
        break;
      case 13:
        if (kind >= 192) {
          session.request("textDocument/hover",
                          json{{"textDocument", {{"uri", "file:///fuzz/not-open.y"}}},
                               {"position", position(in)}});
        } else if (kind >= 128) {
          session.request(
              "workspace/executeCommand",
              json{{"command", "yagi.evaluate"},
                   {"arguments",
                    {{{"uri", uri},
                      {"expression", kEvaluations[in.u8() % std::size(kEvaluations)]}}}}});
        } else if (kind >= 64) {
          session.request("workspace/executeCommand",
                          json{{"command", kind >= 96 ? "yagi.state" : "yagi.stop"},
                               {"arguments", {{{"uri", uri}}}}});
        } else if (kind >= 32) {
          session.request("workspace/executeCommand",
                          json{{"command", "yagi.run"},
                               {"arguments",
                                {{{"uri", uri},
                                  {"backend", "console"},
                                  {"choice", "first"},
                                  {"maxSteps", 50}}}}},
                          true);
        } else {
          session.request("yagi/unknown", json::object());
        }
        break;
      case 14:
        session.notify("textDocument/didSave", json{{"textDocument", document()}});
        break;
      default:
        if (kind >= 240) {
          session.request("shutdown", nullptr);
          if (kind >= 250) session.notify("exit", nullptr);
        }
        break;
    }
  }
  session.check_sent();
  session.check_answers();
}

}  // namespace

void run_jsonrpc(const uint8_t* data, size_t size) {
  ByteReader in(data, size);
  if (in.u8() % 2 == 0) {
    raw_stream(in);
  } else {
    scripted(in);
  }
}

}  // namespace yagi::fuzz
