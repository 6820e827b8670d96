#include "support/lsp_client.hpp"

#include <poll.h>
#include <rapidjson/stringbuffer.h>
#include <rapidjson/writer.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>

#include "support/process.hpp"

namespace armlint::testing {

LspClient::LspClient(const std::string& cwd) {
    int in_pipe[2], out_pipe[2], err_pipe[2];
    if (pipe(in_pipe) || pipe(out_pipe) || pipe(err_pipe)) return;
    pid_ = fork();
    if (pid_ == 0) {
        dup2(in_pipe[0], 0), dup2(out_pipe[1], 1), dup2(err_pipe[1], 2);
        for (int fd : {in_pipe[0], in_pipe[1], out_pipe[0], out_pipe[1], err_pipe[0], err_pipe[1]})
            close(fd);
        if (chdir(cwd.empty() ? ARMLINT_SOURCE_DIR : cwd.c_str()) != 0) _exit(127);
        alarm(kHangGuardSeconds);
        execl(ARMLINT_BINARY, ARMLINT_BINARY, "lsp", static_cast<char*>(nullptr));
        _exit(127);
    }
    close(in_pipe[0]), close(out_pipe[1]), close(err_pipe[1]);
    in_ = in_pipe[1], out_ = out_pipe[0], err_fd_ = err_pipe[0];
    signal(SIGPIPE, SIG_IGN);
}

LspClient::~LspClient() {
    if (pid_ > 0) finish();
}

void LspClient::send_raw(std::string_view bytes) {
    // The server reads on a thread of its own while it writes: a large write is taken as it
    // comes. Its output is read in between, so that neither side waits on a full pipe.
    while (!bytes.empty() && in_ >= 0) {
        pollfd fds[3] = {{in_, POLLOUT, 0}, {out_, POLLIN, 0}, {err_fd_, POLLIN, 0}};
        if (poll(fds, 3, kWaitSeconds * 1000) <= 0) return;
        if (fds[0].revents & (POLLERR | POLLHUP)) return;
        if (fds[0].revents & POLLOUT) {
            const ssize_t n =
                write(in_, bytes.data(), std::min<std::size_t>(bytes.size(), 1 << 16));
            if (n <= 0) return;
            bytes.remove_prefix(static_cast<std::size_t>(n));
        }
        char chunk[1 << 16];
        if (fds[1].revents & POLLIN) {
            const ssize_t n = read(out_, chunk, sizeof chunk);
            if (n > 0) buffer_.append(chunk, static_cast<std::size_t>(n));
        }
        if (fds[2].revents & POLLIN) {
            const ssize_t n = read(err_fd_, chunk, sizeof chunk);
            if (n > 0) err_.append(chunk, static_cast<std::size_t>(n));
        }
    }
    parse_buffered();
}

void LspClient::send(const std::string& json) {
    send_raw("Content-Length: " + std::to_string(json.size()) + "\r\n\r\n" + json);
}

void LspClient::send_without_reading(const std::string& json) {
    const std::string message =
        "Content-Length: " + std::to_string(json.size()) + "\r\n\r\n" + json;
    for (std::size_t done = 0; done < message.size() && in_ >= 0;) {
        const ssize_t n = write(in_, message.data() + done, message.size() - done);
        if (n <= 0) return;
        done += static_cast<std::size_t>(n);
    }
}

void LspClient::notify(const std::string& method, const std::string& params) {
    send(R"({"jsonrpc":"2.0","method":)" + json_string(method) + R"(,"params":)" + params + "}");
}

int LspClient::request(const std::string& method, const std::string& params) {
    const int id = next_id_++;
    send(R"({"jsonrpc":"2.0","id":)" + std::to_string(id) + R"(,"method":)" + json_string(method) +
         R"(,"params":)" + params + "}");
    return id;
}

bool LspClient::parse_buffered() {
    bool any = false;
    for (;;) {
        const std::size_t end = buffer_.find("\r\n\r\n");
        if (end == std::string::npos) return any;
        const std::size_t at = buffer_.find("Content-Length: ");
        if (at == std::string::npos || at > end) return any;
        const std::size_t length = std::strtoull(buffer_.c_str() + at + 16, nullptr, 10);
        if (buffer_.size() < end + 4 + length) return any;
        auto doc = std::make_shared<rapidjson::Document>();
        doc->Parse(buffer_.data() + end + 4, length);
        buffer_.erase(0, end + 4 + length);
        ++seen_;
        pending_.push_back(std::move(doc));
        any = true;
    }
}

bool LspClient::read_more() {
    if (ended_) return false;
    pollfd fds[2] = {{out_, POLLIN, 0}, {err_fd_, POLLIN, 0}};
    if (poll(fds, 2, kWaitSeconds * 1000) <= 0) return false;
    char chunk[1 << 16];
    if (fds[1].revents & (POLLIN | POLLHUP)) {
        const ssize_t n = read(err_fd_, chunk, sizeof chunk);
        if (n > 0) err_.append(chunk, static_cast<std::size_t>(n));
    }
    if (fds[0].revents & (POLLIN | POLLHUP)) {
        const ssize_t n = read(out_, chunk, sizeof chunk);
        if (n <= 0) {
            ended_ = true;
            return false;
        }
        buffer_.append(chunk, static_cast<std::size_t>(n));
        parse_buffered();
    }
    return true;
}

Message LspClient::wait_for(const std::function<bool(const rapidjson::Document&)>& wanted) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(kWaitSeconds);
    for (std::size_t checked = 0;;) {
        for (; checked < pending_.size(); ++checked) {
            if (!pending_[checked]->HasParseError() && wanted(*pending_[checked])) {
                Message m = pending_[checked];
                pending_.erase(pending_.begin() + static_cast<std::ptrdiff_t>(checked));
                return m;
            }
        }
        if (std::chrono::steady_clock::now() > deadline || !read_more()) return nullptr;
    }
}

Message LspClient::response(int id) {
    return wait_for([id](const rapidjson::Document& m) {
        return m.IsObject() && m.HasMember("id") && m["id"].IsInt() && m["id"].GetInt() == id &&
               !m.HasMember("method");
    });
}

Message LspClient::diagnostics(const std::string& uri) {
    return wait_for([&uri](const rapidjson::Document& m) {
        return m.IsObject() && m.HasMember("method") &&
               std::string_view(m["method"].GetString()) == "textDocument/publishDiagnostics" &&
               m["params"]["uri"].GetString() == uri;
    });
}

Message LspClient::initialize(const std::string& root_uri) {
    const int id = request("initialize", R"({"processId":null,"rootUri":)" +
                                             (root_uri.empty() ? "null" : json_string(root_uri)) +
                                             R"(,"capabilities":{}})");
    Message m = response(id);
    notify("initialized", "{}");
    return m;
}

int LspClient::finish() {
    if (pid_ <= 0) return -1;
    if (in_ >= 0) close(in_), in_ = -1;
    while (read_more()) {
    }
    close(out_), close(err_fd_);
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string json_string(std::string_view text) {
    rapidjson::StringBuffer buffer;
    rapidjson::Writer<rapidjson::StringBuffer> w(buffer);
    w.String(text.data(), static_cast<rapidjson::SizeType>(text.size()));
    return {buffer.GetString(), buffer.GetSize()};
}

std::string open_params(const std::string& uri, const std::string& text, int version) {
    return R"({"textDocument":{"uri":)" + json_string(uri) + R"(,"languageId":"json","version":)" +
           std::to_string(version) + R"(,"text":)" + json_string(text) + "}}";
}

std::string position_params(const std::string& uri, int line, int character) {
    return R"({"textDocument":{"uri":)" + json_string(uri) + R"(},"position":{"line":)" +
           std::to_string(line) + R"(,"character":)" + std::to_string(character) + "}}";
}

std::vector<std::string> codes_of(const rapidjson::Document& publish) {
    std::vector<std::string> codes;
    for (const auto& d : publish["params"]["diagnostics"].GetArray()) {
        if (d.HasMember("code")) codes.emplace_back(d["code"].GetString());
    }
    return codes;
}

}  // namespace armlint::testing
