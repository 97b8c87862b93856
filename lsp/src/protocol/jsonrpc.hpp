#pragma once

// JSON-RPC 2.0 message shapes and the error codes the LSP uses.

#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>

namespace yagi::lsp::protocol {

using json = nlohmann::json;

enum class ErrorCode : int {
  kParseError = -32700,
  kInvalidRequest = -32600,
  kMethodNotFound = -32601,
  kInvalidParams = -32602,
  kInternalError = -32603,
  kServerNotInitialized = -32002,
  kRequestFailed = -32803,
  kRequestCancelled = -32800,
};

/// Thrown by a request handler to answer that request with an error.
class RequestError : public std::runtime_error {
 public:
  RequestError(ErrorCode code, const std::string& message)
      : std::runtime_error(message), code_(code) {}
  ErrorCode code() const { return code_; }

 private:
  ErrorCode code_;
};

struct Message {
  enum class Kind { kRequest, kNotification, kResponse, kInvalid };
  Kind kind = Kind::kInvalid;
  json id;  // requests and responses
  std::string method;
  json params;        // null when absent
  std::string error;  // kInvalid: why
};

/// Classifies a parsed JSON value as a request, notification or response.
Message classify(const json& value);

json make_response(const json& id, json result);
json make_error(const json& id, ErrorCode code, const std::string& message);
json make_notification(const std::string& method, json params);

}  // namespace yagi::lsp::protocol
