// A language-server client for the protocol tests: runs `armlint lsp` with pipes, writes framed
// messages and reads framed ones. Waiting is bounded by a generous guard (kWaitSeconds), never
// asserted on: a message that does not come fails the test that waits for it.
#pragma once

#include <rapidjson/document.h>
#include <sys/types.h>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace armlint::testing {

inline constexpr int kWaitSeconds = 120;

using Message = std::shared_ptr<rapidjson::Document>;

class LspClient {
  public:
    explicit LspClient(const std::string& cwd = "");
    ~LspClient();
    LspClient(const LspClient&) = delete;
    LspClient& operator=(const LspClient&) = delete;

    void send_raw(std::string_view bytes);
    void send(const std::string& json);  // framed
    // Writes without reading the server's output meanwhile: once the server's output pipe is
    // full, it waits to write while its reading thread still takes this in.
    void send_without_reading(const std::string& json);
    void notify(const std::string& method, const std::string& params);
    int request(const std::string& method, const std::string& params);  // returns the id
    // The next message (oldest first, of those not taken yet) for which `wanted` holds; null
    // when the server ended or the guard ran out first.
    Message wait_for(const std::function<bool(const rapidjson::Document&)>& wanted);
    Message response(int id);
    // The next publishDiagnostics for `uri`.
    Message diagnostics(const std::string& uri);
    // initialize and initialized.
    Message initialize(const std::string& root_uri = "");
    // Closes the server's input, reads to its end; the exit status (-1: killed).
    int finish();
    std::size_t messages_read() const { return seen_; }

  private:
    bool read_more();  // false at the end or when the guard ran out
    bool parse_buffered();
    pid_t pid_ = -1;
    int in_ = -1, out_ = -1, err_fd_ = -1;
    std::string buffer_;
    std::string err_;  // the server's standard error, read so that its pipe never fills
    std::vector<Message> pending_;
    std::size_t seen_ = 0;
    int next_id_ = 1;
    bool ended_ = false;
};

// A JSON string literal of `text`.
std::string json_string(std::string_view text);
// A didOpen notification's params.
std::string open_params(const std::string& uri, const std::string& text, int version = 1);
std::string position_params(const std::string& uri, int line, int character);

// The diagnostics array's codes of a publishDiagnostics message.
std::vector<std::string> codes_of(const rapidjson::Document& publish);

}  // namespace armlint::testing
