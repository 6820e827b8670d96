// One open JSON container, as the generic walker sees it: which grammar node it is, how its
// members are read, and where its current key and value are. The walker keeps a stack of these
// (never deeper than the grammar: anything below a value nobody reads is one skip frame with a
// counter), so memory does not grow with nesting or file size.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string_view>

#include "armlint/grammar.hpp"

namespace armlint::json {

enum class JsonKind : std::uint8_t { null, boolean, number, string, object, array };
std::string_view kind_name(JsonKind kind);

enum class FrameMode : std::uint8_t {
    object,      // a fixed-key object
    map,         // an object with free keys
    list,        // an array of the node's element
    pair_list,   // a map written as [[key, value], ...]
    pair_entry,  // one [key, value] of a pair_list
    tagged,      // ["head", argument, ...]: `field` is the form the head picked (-1: none)
    skip,        // a value Forge does not bind, or one of the wrong kind
};

inline constexpr std::uint32_t kNoEntry = std::numeric_limits<std::uint32_t>::max();

struct Frame {
    NodeId node = 0;
    FrameMode mode = FrameMode::skip;
    std::size_t begin = 0;         // offset of '{' or '['
    std::uint32_t count = 0;       // members or elements so far
    std::uint32_t skip_depth = 0;  // containers open inside a skip frame
    std::size_t key_base = 0;      // where this frame's current key starts in the key buffer
    std::size_t key_size = 0;
    bool has_key = false;
    std::size_t key_end = 0;  // offset one past the current key's closing quote
    NodeId child = 0;         // node of the value after the current key
    // object: which fields were seen (bit per field index) and the current one (-1: unknown)
    std::uint32_t present = 0;
    int field = -1;
    std::uint32_t first_field_slot = 0;  // object: its fields' entries in the walker's stack
    // map and pair_list (and pair_entry, sharing its list's): the key set and current entry
    std::uint32_t key_set = kNoEntry;
    std::uint32_t entry = kNoEntry;
    bool entry_is_duplicate = false;
    // A list of plain numbers: numbers inside the element's range take the walker's fast path,
    // up to fast_limit of them (the list's max_items; past it, the slow path says so). The
    // range as two inclusive bounds (NaN is inside neither). A list without a length limit is
    // also read a run at a time (fast_runs). A list without a range is fast only for a
    // handler that reads none of its numbers (KindHandler::reads_number_lists).
    bool fast_numbers = false;
    std::uint32_t fast_limit = 0;
    double fast_lowest = 0;
    double fast_highest = 0;

    bool fast_runs() const { return fast_numbers && fast_limit == kUnbounded; }
    bool has_field(int index) const { return index >= 0 && (present >> index) & 1u; }
};

}  // namespace armlint::json
