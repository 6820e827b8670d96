// The server's output: whole framed messages, one at a time (the dispatching thread answers
// requests while the checking thread publishes diagnostics).
#pragma once

#include <mutex>
#include <string>

#include "lsp/json.hpp"

namespace armlint::lsp {

// JSON-RPC error codes (JSON-RPC 2.0 and LSP 3.17).
enum class ErrorCode : int {
    parse_error = -32700,
    invalid_request = -32600,
    method_not_found = -32601,
    invalid_params = -32602,
    internal_error = -32603,
    server_not_initialized = -32002,
    request_cancelled = -32800,
};

class Transport {
  public:
    explicit Transport(int fd) : fd_(fd) {}
    // Sends one message; once the other end is gone, nothing more is sent.
    void send(const std::string& body);
    // A response: `result` is JSON text. `id` is the request's id (a JSON value; null when the
    // request's id could not be read).
    void reply(const Value& id, const std::string& result);
    void reply_error(const Value& id, ErrorCode code, std::string_view message);
    void notify(std::string_view method, const std::string& params);

  private:
    std::mutex mutex_;
    int fd_;
    bool broken_ = false;
};

// The JSON text of `id`, as it came.
std::string json_of(const Value& v);

}  // namespace armlint::lsp
