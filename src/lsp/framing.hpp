// The base protocol of LSP: messages are a header (`Content-Length: N`, other fields ignored,
// each line ending in CRLF, an empty line last) followed by N bytes of JSON. Reading is done
// on a file descriptor, so that a broken or hostile stream (a bad header, a length larger than
// memory should hold, an end in the middle) is reported and survived, never trusted.
#pragma once

#include <cstddef>
#include <string>

namespace armlint::lsp {

// The largest message body read: larger ones are skipped (read and dropped, never held).
inline constexpr std::size_t kMaxMessageBytes = std::size_t{512} << 20;
// The longest header block accepted before its empty line.
inline constexpr std::size_t kMaxHeaderBytes = 64 * 1024;

enum class ReadStatus {
    message,    // `body` holds one message
    bad_frame,  // a header without a usable Content-Length, or a body too large: `error` says
                // what; the stream goes on after it
    end,        // the stream ended (cleanly or in the middle of a message)
};

class MessageReader {
  public:
    // Once `stop_fd` (when not -1) is readable, the stream is over: another thread's way to
    // end a read that would otherwise wait for the client.
    explicit MessageReader(int fd, std::size_t max_body = kMaxMessageBytes, int stop_fd = -1)
        : fd_(fd), stop_fd_(stop_fd), max_body_(max_body) {}
    ReadStatus next(std::string& body, std::string& error);

  private:
    bool fill();  // reads more into buffer_; false at the end of the stream
    enum class Header { found, too_long, end };
    Header read_header(std::string& header);
    bool skip(std::size_t bytes);
    int fd_;
    int stop_fd_;
    std::size_t max_body_;
    std::string buffer_;
    std::size_t at_ = 0;  // the first unread byte of buffer_
};

// The Content-Length of a header block; none when it has no valid one.
bool content_length(const std::string& header, std::size_t& length, std::string& error);

// `body` framed as one message.
std::string frame(const std::string& body);

}  // namespace armlint::lsp
