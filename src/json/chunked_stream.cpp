#include "json/chunked_stream.hpp"

#include <cstring>

namespace armlint::json {

namespace {
// Each thread keeps its chunk memory from file to file: a fresh 128 KiB block per file is an
// mmap/munmap pair, which dominates checking a pack of small files.
struct ThreadStorage {
    std::unique_ptr<char[]> bytes;
    std::size_t size = 0;
    bool in_use = false;
};
thread_local ThreadStorage tls_storage;
}  // namespace

ChunkedStream::ChunkedStream(Source& source, std::size_t chunk_size)
    : source_(source), chunk_size_(chunk_size < 16 ? 16 : chunk_size) {
    const std::size_t needed = 2 * (chunk_size_ + 1);
    if (!tls_storage.in_use) {
        if (tls_storage.size < needed) {
            tls_storage.bytes.reset(new char[needed]);
            tls_storage.size = needed;
        }
        tls_storage.in_use = borrowed_ = true;
        storage_ = tls_storage.bytes.get();
    } else {  // a second stream on this thread at the same time
        own_storage_.reset(new char[needed]);
        storage_ = own_storage_.get();
    }
    fill(0, 0);
    // Forge skips a UTF-8 byte order mark; so does the checker (it is reported separately).
    const char* b = buffer(0);
    if (data_size_[0] >= 3 && std::memcmp(b, "\xEF\xBB\xBF", 3) == 0) {
        bom_ = true;
        current_ += 3;
    }
}

ChunkedStream::~ChunkedStream() {
    if (borrowed_) tls_storage.in_use = false;
}

void ChunkedStream::fill(int which, std::size_t base) {
    char* b = buffer(which);
    std::size_t n = source_.read_at(base, b, chunk_size_);
    base_[which] = base;
    data_size_[which] = n;
    valid_[which] = true;
    active_ = which;
    current_ = active_start_ = b;
    active_offset_ = base;
    if (n < chunk_size_) {
        // RapidJSON treats '\0' as the end of input; the sentinel sits one past the data.
        b[n] = '\0';
        last_ = b + n;
        eof_ = true;
    } else {
        last_ = b + n - 1;
    }
    for (const char* p = b; (p = static_cast<const char*>(std::memchr(p, '/', b + n - p))); ++p) {
        slashes_.push_back(base + static_cast<std::size_t>(p - b));
    }
}

void ChunkedStream::refill() {
    if (eof_) return;
    fill(1 - active_, base_[active_] + data_size_[active_]);
}

bool ChunkedStream::byte_elsewhere(std::size_t offset, char& out) const {
    const int previous = 1 - active_;
    if (valid_[previous] && offset >= base_[previous] &&
        offset < base_[previous] + data_size_[previous]) {
        out = buffer(previous)[offset - base_[previous]];
        return true;
    }
    if (offset < reread_base_ || offset - reread_base_ >= reread_size_) {
        // Look-backs walk backwards and look-aheads forwards: a window that ends just past
        // `offset` serves the first, one that starts at it the second.
        constexpr std::size_t kWindow = 4096;
        if (!reread_) reread_.reset(new char[kWindow]);
        const bool behind = offset < base_[active_];
        reread_base_ = behind && offset >= kWindow - 1 ? offset - (kWindow - 1) : offset;
        if (behind && offset < kWindow - 1) reread_base_ = 0;
        reread_size_ = source_.read_at(reread_base_, reread_.get(), kWindow);
        if (offset - reread_base_ >= reread_size_) return false;
    }
    out = reread_[offset - reread_base_];
    return true;
}

}  // namespace armlint::json
