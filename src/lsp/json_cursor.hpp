// Where an offset is in a JSON text that may be half typed: the keys and indices from the root
// to the key or value under it, read by a forgiving scan (no parser: the buffer is often not
// valid JSON while it is edited). Hover, completion and definition start from here.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace armlint::lsp {

struct PathStep {
    bool is_index = false;
    std::string key;  // of an object member
    std::size_t index = 0;
    friend bool operator==(const PathStep&, const PathStep&) = default;
};

struct Cursor {
    enum class On {
        nothing,     // whitespace, punctuation, or outside the text
        key,         // a member's key (path's last step is that key)
        value,       // a scalar value (path leads to it)
        key_slot,    // where a key may be typed (in an object, before a key or after a comma)
        value_slot,  // where a value may be typed (after a colon, in an array)
    };
    On on = On::nothing;
    std::vector<PathStep> path;
    std::size_t begin = 0, end = 0;  // the token under the cursor (key or value), bytes
    std::string text;                // the string's decoded text, or the scalar's bytes
    bool is_string = false;
    // The keys of the object the cursor is in (for a key or a key slot), also those after it.
    std::vector<std::string> sibling_keys;
};

Cursor cursor_at(std::string_view text, std::size_t offset);

// Every string token of the text with the path to it (keys included, as key steps), down to
// `max_depth` containers deep (deeper ones are skipped, so a large file's tokens are not all
// held); for document symbols, completion and references.
struct Token {
    std::vector<PathStep> path;
    bool is_key = false;
    std::size_t begin = 0, end = 0;
    std::string text;
};
std::vector<Token> string_tokens(std::string_view text, std::size_t max_depth = SIZE_MAX);

// The bytes of the key (`key`) or the value (else: a scalar, or a container's opening bracket)
// at `path`, the first one met.
std::optional<std::pair<std::size_t, std::size_t>> find_at(std::string_view text,
                                                           const std::vector<PathStep>& path,
                                                           bool key);

// A JSON string's decoded text, from its bytes between the quotes (escapes resolved; a broken
// escape is kept as written).
std::string decode_string(std::string_view inside);

}  // namespace armlint::lsp
