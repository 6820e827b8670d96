#include "lsp/framing.hpp"

#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <string_view>

namespace armlint::lsp {

namespace {

constexpr std::size_t kChunk = 1 << 16;

bool equals_ignoring_case(std::string_view a, std::string_view b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return (x | 0x20) == (y | 0x20);
           });
}

std::string_view trimmed(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
        s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
        s.remove_suffix(1);
    return s;
}

}  // namespace

bool content_length(const std::string& header, std::size_t& length, std::string& error) {
    bool found = false;
    std::string_view rest = header;
    while (!rest.empty()) {
        const std::size_t eol = rest.find('\n');
        const std::string_view line = rest.substr(0, eol);
        rest = eol == std::string_view::npos ? std::string_view{} : rest.substr(eol + 1);
        const std::size_t colon = line.find(':');
        if (colon == std::string_view::npos) {
            if (trimmed(line).empty()) continue;
            error = "a header line without a colon";
            return false;
        }
        if (!equals_ignoring_case(trimmed(line.substr(0, colon)), "content-length")) continue;
        const std::string_view value = trimmed(line.substr(colon + 1));
        std::size_t n = 0;
        const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), n);
        if (ec != std::errc{} || end != value.data() + value.size() || value.empty()) {
            error = "Content-Length is not a number of bytes";
            return false;
        }
        length = n;
        found = true;
    }
    if (!found) error = "a header without Content-Length";
    return found;
}

bool MessageReader::fill() {
    buffer_.erase(0, at_);  // what was consumed is never looked at again
    at_ = 0;
    char chunk[kChunk];
    for (;;) {
        if (stop_fd_ >= 0) {
            pollfd fds[2] = {{fd_, POLLIN, 0}, {stop_fd_, POLLIN, 0}};
            if (::poll(fds, 2, -1) < 0) {
                if (errno == EINTR) continue;
                return false;
            }
            if (fds[1].revents != 0) return false;
        }
        const ssize_t n = ::read(fd_, chunk, sizeof chunk);
        if (n > 0) {
            buffer_.append(chunk, static_cast<std::size_t>(n));
            return true;
        }
        if (n < 0 && errno == EINTR) continue;
        return false;
    }
}

MessageReader::Header MessageReader::read_header(std::string& header) {
    for (;;) {
        const std::size_t end = buffer_.find("\r\n\r\n", at_);
        if (end != std::string::npos) {
            header = buffer_.substr(at_, end - at_);
            at_ = end + 4;
            return Header::found;
        }
        if (buffer_.size() - at_ > kMaxHeaderBytes) {
            // No header is this long: drop what was read but the last bytes, which may start
            // the end of one.
            at_ = buffer_.size() - 3;
            return Header::too_long;
        }
        if (!fill()) return Header::end;
    }
}

bool MessageReader::skip(std::size_t bytes) {
    while (bytes > 0) {
        if (at_ == buffer_.size() && !fill()) return false;
        const std::size_t n = std::min(bytes, buffer_.size() - at_);
        at_ += n;
        bytes -= n;
    }
    return true;
}

ReadStatus MessageReader::next(std::string& body, std::string& error) {
    std::string header;
    const Header found = read_header(header);
    if (found == Header::end) return ReadStatus::end;
    if (found == Header::too_long) {
        error = "more than " + std::to_string(kMaxHeaderBytes) + " bytes without a header's end";
        return ReadStatus::bad_frame;
    }
    std::size_t length = 0;
    if (!content_length(header, length, error)) return ReadStatus::bad_frame;
    if (length > max_body_) {
        error = "a message of " + std::to_string(length) + " bytes, more than the " +
                std::to_string(max_body_) + " accepted (skipped)";
        return skip(length) ? ReadStatus::bad_frame : ReadStatus::end;
    }
    body.clear();
    body.reserve(std::min(length, kChunk));  // the header alone does not get 512 MiB
    while (body.size() < length) {
        if (at_ == buffer_.size() && !fill()) return ReadStatus::end;
        const std::size_t n = std::min(length - body.size(), buffer_.size() - at_);
        body.append(buffer_, at_, n);
        at_ += n;
    }
    return ReadStatus::message;
}

std::string frame(const std::string& body) {
    return "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
}

}  // namespace armlint::lsp
