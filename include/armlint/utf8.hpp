// UTF-8 validation, the way Java's decoder (and so Gson) treats invalid bytes.
#pragma once

#include <fmt/format.h>

#include <string>
#include <string_view>

namespace armlint {

bool is_valid_utf8(std::string_view text);
// Whether every byte is below 0x80 (so the text is valid UTF-8): inline, for the checker's
// keys and enumeration values.
inline bool is_ascii(std::string_view text) {
    unsigned char any = 0;
    for (char c : text)
        any |= static_cast<unsigned char>(c);
    return any < 0x80;
}

// Replaces each maximal invalid subsequence with U+FFFD, as Java's UTF-8 decoder does, so
// every output is valid UTF-8 and names match what Forge sees.
std::string valid_utf8(std::string_view text);

// Text copied from a file (a key, a value, an event text, a path) made safe to print anywhere:
// valid UTF-8 with no control characters. Invalid bytes become `\xFF`, `\n` `\r` `\t` stay
// readable as such, other control characters become `\x1B` or `\u009B`, and the characters
// that reorder text on screen (bidirectional overrides) become `\u202E`. Made once, where a
// diagnostic is made, so that every reporter prints it as it is.
std::string printable(std::string_view text);

// A source line to show under a diagnostic: like valid_utf8, and each control character but tab
// becomes its visible symbol (U+2400 and up), so the line cannot move the terminal's cursor and
// every character still takes the one column the caret line counts.
std::string printable_excerpt(std::string_view line);

// A piece of input text to format into a message: `fmt::format("key `{}`", shown(key))`.
struct Shown {
    std::string_view text;
};
inline Shown shown(std::string_view text) {
    return {text};
}

}  // namespace armlint

template <>
struct fmt::formatter<armlint::Shown> : fmt::formatter<std::string_view> {
    auto format(const armlint::Shown& s, fmt::format_context& ctx) const {
        return fmt::formatter<std::string_view>::format(armlint::printable(s.text), ctx);
    }
};
