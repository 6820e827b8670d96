// The keys seen so far in one open map, for duplicate keys: an open-addressing table over an
// arena of key bytes, reused from map to map so that a file of many maps allocates once.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "armlint/sink.hpp"

namespace armlint::json {

// What the walker remembers about one key: where it is, and which diagnostics its value made
// (so that a later duplicate can discard them). `user` is the kind handler's own (an index into
// what it builds).
struct KeyEntry {
    std::size_t key_end = 0;  // one past the key token's closing quote
    // The latest copy of the key so far, and the key that followed its member (0: none yet):
    // deleting the copy means deleting from one to the other.
    std::size_t copy_key_end = 0;
    std::size_t follower_key_end = 0;
    DiagnosticSink::Mark diag_begin;
    DiagnosticSink::Mark diag_end;
    std::size_t user = SIZE_MAX;
};

class KeySet {
  public:
    void clear();
    // The entry of `key`, and whether it is new.
    std::pair<std::uint32_t, bool> insert(std::string_view key);
    KeyEntry& entry(std::uint32_t index) { return entries_[index]; }
    std::size_t size() const { return entries_.size(); }

  private:
    struct Slot {
        std::uint64_t hash = 0;
        std::size_t offset = 0;
        std::size_t length = 0;
        std::uint32_t entry = 0;  // index + 1; 0 is an empty slot
    };
    void grow();
    std::string_view key_of(const Slot& slot) const {
        return std::string_view(arena_).substr(slot.offset, slot.length);
    }

    std::string arena_;
    std::vector<Slot> slots_;  // a power of two, at most half full
    std::vector<KeyEntry> entries_;
};

}  // namespace armlint::json
