#include <doctest/doctest.h>

#include <vector>

#include "protocol/dispatcher.hpp"

using yagi::lsp::protocol::Dispatcher;
using yagi::lsp::protocol::json;
using yagi::lsp::protocol::PositionEncoding;

namespace {

struct Harness {
  std::vector<json> sent;
  Dispatcher dispatcher{[this](const std::string& text) {
    const json m = json::parse(text);
    sent.push_back(m);
  }};

  json request(int id, const std::string& method, json params = json::object()) {
    dispatcher.handle({{"jsonrpc", "2.0"}, {"id", id}, {"method", method}, {"params", params}});
    REQUIRE_FALSE(sent.empty());
    return sent.back();
  }
  void notify(const std::string& method, json params = json::object()) {
    dispatcher.handle({{"jsonrpc", "2.0"}, {"method", method}, {"params", params}});
  }
  void initialize(json params = json::object()) {
    params["capabilities"] = params.value("capabilities", json::object());
    CHECK(request(0, "initialize", params).contains("result"));
    notify("initialized");
  }
};

int error_code(const json& response) { return response.at("error").at("code").get<int>(); }

}  // namespace

TEST_CASE("dispatcher: requests before initialize answer ServerNotInitialized") {
  Harness h;
  h.dispatcher.on_request("x/echo", [](const json& p) { return p; });
  CHECK(error_code(h.request(1, "x/echo")) == -32002);
  h.initialize();
  CHECK(h.request(2, "x/echo", {{"a", 1}})["result"] == json{{"a", 1}});
}

TEST_CASE("dispatcher: unknown requests are MethodNotFound, unknown notifications ignored") {
  Harness h;
  h.initialize();
  CHECK(error_code(h.request(1, "x/unknown")) == -32601);
  const size_t before = h.sent.size();
  h.notify("x/unknown");
  CHECK(h.sent.size() == before);
}

TEST_CASE("dispatcher: bad params are InvalidParams, a throwing handler does not stop it") {
  Harness h;
  h.dispatcher.on_request("x/need", [](const json& p) { return p.at("n").get<int>() + 1; });
  h.dispatcher.on_request("x/boom", [](const json&) -> json { throw std::runtime_error("boom"); });
  h.initialize();
  CHECK(error_code(h.request(1, "x/need", {{"n", "text"}})) == -32602);
  CHECK(error_code(h.request(2, "x/need", json::object())) == -32602);
  CHECK(error_code(h.request(3, "x/boom")) == -32603);
  CHECK(h.request(4, "x/need", {{"n", 41}})["result"] == 42);
}

TEST_CASE("dispatcher: a cancelled request answers RequestCancelled and does not run") {
  Harness h;
  int runs = 0;
  h.dispatcher.on_request("x/count", [&runs](const json&) { return ++runs; });
  h.initialize();
  h.notify("$/cancelRequest", {{"id", 7}});
  CHECK(error_code(h.request(7, "x/count")) == -32800);
  CHECK(runs == 0);
  CHECK(h.request(7, "x/count")["result"] == 1);  // the cancellation applied once
}

TEST_CASE("dispatcher: shutdown, then requests are InvalidRequest and exit codes 0") {
  Harness h;
  h.initialize();
  CHECK(h.request(1, "shutdown")["result"].is_null());
  CHECK(error_code(h.request(2, "textDocument/hover")) == -32600);
  CHECK_FALSE(h.dispatcher.exited());
  h.notify("exit");
  CHECK(h.dispatcher.exited());
  CHECK(h.dispatcher.exit_code() == 0);
}

TEST_CASE("dispatcher: exit without shutdown exits with code 1") {
  Harness h;
  h.initialize();
  h.notify("exit");
  CHECK(h.dispatcher.exited());
  CHECK(h.dispatcher.exit_code() == 1);
}

TEST_CASE("dispatcher: a second initialize is InvalidRequest") {
  Harness h;
  h.initialize();
  CHECK(error_code(h.request(1, "initialize", {{"capabilities", json::object()}})) == -32600);
}

TEST_CASE("dispatcher: position encoding is UTF-16 unless the client offers UTF-8") {
  {
    Harness h;
    const json r = h.request(1, "initialize", {{"capabilities", json::object()}});
    CHECK(r["result"]["capabilities"]["positionEncoding"] == "utf-16");
    CHECK(h.dispatcher.encoding() == PositionEncoding::kUtf16);
  }
  {
    Harness h;
    const json r =
        h.request(1, "initialize",
                  {{"capabilities", {{"general", {{"positionEncodings", {"utf-16", "utf-8"}}}}}}});
    CHECK(r["result"]["capabilities"]["positionEncoding"] == "utf-8");
    CHECK(h.dispatcher.encoding() == PositionEncoding::kUtf8);
  }
}

TEST_CASE("dispatcher: the server's capabilities come from the initialize handler") {
  Harness h;
  h.dispatcher.on_initialize([](const json&, PositionEncoding) {
    return json{{"hoverProvider", true}};
  });
  const json r = h.request(1, "initialize", {{"capabilities", json::object()}});
  CHECK(r["result"]["capabilities"]["hoverProvider"] == true);
  CHECK(r["result"]["serverInfo"]["name"] == "yagi-lsp");
}

TEST_CASE("dispatcher: a message that is not JSON-RPC is answered InvalidRequest if it has an id") {
  Harness h;
  h.dispatcher.handle({{"id", 3}, {"method", "x"}});
  REQUIRE(h.sent.size() == 1);
  CHECK(error_code(h.sent[0]) == -32600);
  h.dispatcher.handle(json::array());
  CHECK(h.sent.size() == 1);
}
