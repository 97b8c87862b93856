// The protocol layer's support for long-running requests: deferred responses answered from
// another thread, `$/cancelRequest` reaching a request that is still running, server-to-client
// requests and their responses, and sending from several threads at once.

#include <doctest/doctest.h>

#include <atomic>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "protocol/dispatcher.hpp"

using yagi::lsp::protocol::Dispatcher;
using yagi::lsp::protocol::ErrorCode;
using yagi::lsp::protocol::json;
using yagi::lsp::protocol::PendingRequest;
using yagi::lsp::protocol::RequestError;

namespace {

struct Harness {
  std::mutex mutex;
  std::vector<json> sent;
  Dispatcher dispatcher{[this](const std::string& text) {
    const json m = json::parse(text);
    const std::lock_guard<std::mutex> lock(mutex);
    sent.push_back(m);
  }};

  Harness() {
    handle({{"id", 0}, {"method", "initialize"}, {"params", {{"capabilities", json::object()}}}});
    handle({{"method", "initialized"}, {"params", json::object()}});
  }
  void handle(json message) {
    message["jsonrpc"] = "2.0";
    dispatcher.handle(message);
  }
  void request(int id, const std::string& method, json params = json::object()) {
    handle({{"id", id}, {"method", method}, {"params", std::move(params)}});
  }
  void cancel(int id) { handle({{"method", "$/cancelRequest"}, {"params", {{"id", id}}}}); }
  std::vector<json> responses(int id) {
    const std::lock_guard<std::mutex> lock(mutex);
    std::vector<json> out;
    for (const json& m : sent) {
      if (m.contains("id") && m["id"] == id && !m.contains("method")) out.push_back(m);
    }
    return out;
  }
};

}  // namespace

TEST_CASE("deferred: a request answered later from another thread, exactly once") {
  Harness h;
  std::shared_ptr<PendingRequest> kept;
  h.dispatcher.on_deferred_request(
      "x/later", [&](const json&, std::shared_ptr<PendingRequest> reply) { kept = reply; });
  h.request(1, "x/later");
  CHECK(h.responses(1).empty());  // not answered yet
  REQUIRE(kept);
  std::thread worker([&] {
    CHECK(kept->respond(json{{"done", true}}));
    CHECK_FALSE(kept->respond(json{{"done", false}}));
    CHECK_FALSE(kept->fail(ErrorCode::kInternalError, "too late"));
  });
  worker.join();
  const std::vector<json> answers = h.responses(1);
  REQUIRE(answers.size() == 1);
  CHECK(answers[0]["result"] == json{{"done", true}});
}

TEST_CASE("deferred: $/cancelRequest of a running request reaches its cancel hook") {
  Harness h;
  std::shared_ptr<PendingRequest> kept;
  std::atomic<bool> stop{false};
  h.dispatcher.on_deferred_request("x/long", [&](const json&, std::shared_ptr<PendingRequest> r) {
    r->on_cancel([&stop] { stop = true; });
    kept = r;
  });
  h.request(2, "x/long");
  CHECK_FALSE(stop.load());
  h.cancel(2);
  CHECK(stop.load());
  CHECK(kept->cancelled());
  CHECK(h.responses(2).empty());  // the work still answers, as it likes
  kept->respond(json{{"cancelled", true}});
  REQUIRE(h.responses(2).size() == 1);
  // A cancel after the answer does nothing, and the id does not poison a later request.
  h.cancel(2);
  h.dispatcher.on_request("x/now", [](const json&) { return 7; });
  h.request(3, "x/now");
  CHECK(h.responses(3).at(0)["result"] == 7);
}

TEST_CASE("deferred: a hook set after the cancel runs at once") {
  Harness h;
  std::shared_ptr<PendingRequest> kept;
  h.dispatcher.on_deferred_request(
      "x/long", [&](const json&, std::shared_ptr<PendingRequest> r) { kept = r; });
  h.request(4, "x/long");
  h.cancel(4);
  bool ran = false;
  kept->on_cancel([&ran] { ran = true; });
  CHECK(ran);
  kept->respond(nullptr);
}

TEST_CASE("deferred: throwing answers the error; dropping unanswered answers InternalError") {
  Harness h;
  h.dispatcher.on_deferred_request("x/refuse", [](const json&, std::shared_ptr<PendingRequest>) {
    throw RequestError(ErrorCode::kRequestFailed, "not now");
  });
  h.dispatcher.on_deferred_request("x/drop", [](const json&, std::shared_ptr<PendingRequest>) {});
  h.request(5, "x/refuse");
  REQUIRE(h.responses(5).size() == 1);
  CHECK(h.responses(5)[0]["error"]["code"] == -32803);
  CHECK(h.responses(5)[0]["error"]["message"] == "not now");
  h.request(6, "x/drop");
  REQUIRE(h.responses(6).size() == 1);
  CHECK(h.responses(6)[0]["error"]["code"] == -32603);
}

TEST_CASE("deferred: server-to-client requests get their responses routed back") {
  Harness h;
  json got_result = "unset";
  json got_error = "unset";
  h.dispatcher.request("window/workDoneProgress/create", {{"token", "t"}},
                       [&](const json& result, const json& error) {
                         got_result = result;
                         got_error = error;
                       });
  json request;
  {
    const std::lock_guard<std::mutex> lock(h.mutex);
    request = h.sent.back();
  }
  CHECK(request["method"] == "window/workDoneProgress/create");
  CHECK(request["params"]["token"] == "t");
  REQUIRE(request["id"].is_string());
  // An answer to an id the server never used is ignored.
  h.handle({{"id", "nobody"}, {"result", 1}});
  CHECK(got_result == "unset");
  h.handle({{"id", request["id"]}, {"result", nullptr}});
  CHECK(got_result.is_null());
  CHECK(got_error.is_null());

  h.dispatcher.request("x/ask", json::object(), [&](const json& result, const json& error) {
    got_result = result;
    got_error = error;
  });
  json second;
  {
    const std::lock_guard<std::mutex> lock(h.mutex);
    second = h.sent.back();
  }
  CHECK(second["id"] != request["id"]);
  h.handle({{"id", second["id"]}, {"error", {{"code", -32601}, {"message", "no"}}}});
  CHECK(got_error["code"] == -32601);
}

TEST_CASE("deferred: notifications from several threads arrive whole and all") {
  std::atomic<int> concurrent{0};
  std::atomic<bool> overlapped{false};
  std::vector<json> sent;
  Dispatcher dispatcher([&](const std::string& text) {
    const json m = json::parse(text);
    if (concurrent.fetch_add(1) != 0) overlapped = true;
    sent.push_back(m);
    concurrent.fetch_sub(1);
  });
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&dispatcher, t] {
      for (int i = 0; i < 500; ++i) dispatcher.notify("x/tick", {{"thread", t}, {"i", i}});
    });
  }
  for (std::thread& thread : threads) thread.join();
  CHECK_FALSE(overlapped.load());  // the sender is never entered twice at once
  CHECK(sent.size() == 2000);
}
