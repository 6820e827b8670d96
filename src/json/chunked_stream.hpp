// A RapidJSON input stream over a Source, read in fixed-size chunks. It keeps the previous
// chunk too, so the checker can look back (to find a trailing comma or the start of a string)
// without keeping the file in memory; a byte further back, or ahead, is read again from the
// Source, so what the checker finds never depends on the chunk size. It notes every '/' it loads
// so comments can be found without a per-byte lexer.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "armlint/source.hpp"

namespace armlint::json {

class ChunkedStream {
  public:
    using Ch = char;

    ChunkedStream(Source& source, std::size_t chunk_size);
    ~ChunkedStream();
    ChunkedStream(const ChunkedStream&) = delete;
    ChunkedStream& operator=(const ChunkedStream&) = delete;

    Ch Peek() const { return *current_; }
    Ch Take() {
        Ch c = *current_;
        advance();
        return c;
    }
    std::size_t Tell() const {
        return base_[active_] + static_cast<std::size_t>(current_ - buffer(active_));
    }

    // The bytes RapidJSON may read next without a refill: from the cursor to `window_last()`
    // inclusive. A scanner that reads a run of tokens in place (the walker's number lists)
    // moves the cursor forward within them with `skip_to`.
    const char* cursor() const { return current_; }
    const char* window_last() const { return last_; }
    void skip_to(const char* p) { current_ += p - current_; }

    // Output-stream half of RapidJSON's stream concept; never used for non-insitu parsing.
    Ch* PutBegin() { return nullptr; }
    void Put(Ch) {}
    void Flush() {}
    std::size_t PutEnd(Ch*) { return 0; }

    // The byte at `offset` of the file; false past its end. From the chunks held when they have
    // it, else read back from the Source.
    bool byte_at(std::size_t offset, char& out) const {
        const std::size_t in_active = offset - base_[active_];
        if (offset >= base_[active_] && in_active < data_size_[active_]) [[likely]] {
            out = buffer(active_)[in_active];
            return true;
        }
        return byte_elsewhere(offset, out);
    }
    // The bytes [begin, end) if the active chunk holds all of them, else nullptr.
    const char* bytes_in_active(std::size_t begin, std::size_t end) const {
        if (begin < active_offset_ || end < begin || end - active_offset_ > data_size_[active_]) {
            return nullptr;
        }
        return active_start_ + (begin - active_offset_);
    }
    // Bytes of the file read so far (the file's size once the end is reached).
    std::size_t bytes_loaded() const { return base_[active_] + data_size_[active_]; }
    bool at_end() const { return eof_ && current_ == last_; }
    bool starts_with_bom() const { return bom_; }
    // Offsets of the '/' bytes loaded so far that the checker has not looked at yet, in order.
    bool has_pending_slashes() const { return slash_head_ < slashes_.size(); }
    std::size_t next_slash() const { return slashes_[slash_head_]; }
    void pop_slash() {
        if (++slash_head_ == slashes_.size()) slashes_.clear(), slash_head_ = 0;
    }

  private:
    char* buffer(int i) const { return storage_ + static_cast<std::size_t>(i) * (chunk_size_ + 1); }
    void advance() {
        if (current_ < last_) {
            ++current_;
        } else {
            refill();
        }
    }
    void refill();
    bool byte_elsewhere(std::size_t offset, char& out) const;
    void fill(int which, std::size_t base);

    Source& source_;
    std::size_t chunk_size_;
    char* storage_ = nullptr;  // two chunks (and their sentinels), see chunk_storage()
    std::unique_ptr<char[]> own_storage_;
    bool borrowed_ = false;
    int active_ = 0;
    std::size_t base_[2] = {0, 0};       // file offset of each buffer's first byte
    std::size_t data_size_[2] = {0, 0};  // real bytes in each buffer (without the sentinel)
    bool valid_[2] = {false, false};
    char* current_ = nullptr;
    char* active_start_ = nullptr;   // buffer(active_), for a cheap Tell()
    std::size_t active_offset_ = 0;  // base_[active_]
    char* last_ = nullptr;
    bool eof_ = false;
    bool bom_ = false;
    // Bytes read again from the Source for byte_at, a small window at a time.
    mutable std::unique_ptr<char[]> reread_;
    mutable std::size_t reread_base_ = 0;
    mutable std::size_t reread_size_ = 0;
    std::vector<std::size_t> slashes_;
    std::size_t slash_head_ = 0;
};

}  // namespace armlint::json
