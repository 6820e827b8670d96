// Where a string or scalar token starts, found by scanning back from its end. The checker does
// this in its chunk buffers and the locator in bytes read back from the source, so the scan is
// written once over a `byte_at(offset, char&) -> bool` accessor.
#pragma once

#include <cstddef>
#include <optional>

namespace armlint::json {

// Bytes that can be part of a number or a bare literal (`-1.5e3`, `true`, `NaN`).
inline bool is_scalar_byte(char c) {
    switch (c) {
        case '\0':
        case ' ':
        case '\t':
        case '\n':
        case '\r':
        case ',':
        case ':':
        case '[':
        case ']':
        case '{':
        case '}':
        case '"':
        case '/':
            return false;
        default:
            return true;
    }
}

// The opening quote of the string whose closing quote is at `close`: the first quote before it
// not preceded by an odd number of backslashes (an escaped quote cannot end a string). Scans no
// lower than `lowest`; nullopt when a byte cannot be read or no quote is found.
// Gson's lenient syntax (json/lenient.hpp) has two more string tokens, read here from the byte
// at `close`: a string in single quotes (the same scan, for `'`), and an unquoted word (back to
// the first byte that cannot be part of one).
template <typename ByteAt>
std::optional<std::size_t> string_token_start(std::size_t close, std::size_t lowest,
                                              ByteAt byte_at) {
    char c;
    char quote = '"';
    // (A string cut short by a line break ends at the break: a `"` string.)
    if (byte_at(close, c) && c != '"' && is_scalar_byte(c)) {
        if (c != '\'') {
            std::size_t begin = close;
            while (begin > lowest && byte_at(begin - 1, c) && is_scalar_byte(c) && c != '\'' &&
                   c != ';' && c != '=' && c != '#') {
                --begin;
            }
            return begin;
        }
        quote = '\'';
    }
    for (std::size_t i = close; i > lowest;) {
        --i;
        if (!byte_at(i, c)) return std::nullopt;
        if (c != quote) continue;
        std::size_t backslashes = 0;
        while (i - backslashes > lowest && byte_at(i - backslashes - 1, c) && c == '\\') {
            ++backslashes;
        }
        if (backslashes % 2 == 0) return i;
    }
    return std::nullopt;
}

// The first byte of the number or literal that ends at `end`, scanning no lower than `lowest`.
template <typename ByteAt>
std::size_t scalar_token_start(std::size_t end, std::size_t lowest, ByteAt byte_at) {
    char c;
    std::size_t begin = end;
    while (begin > lowest && byte_at(begin - 1, c) && is_scalar_byte(c))
        --begin;
    return begin;
}

}  // namespace armlint::json
