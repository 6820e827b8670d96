#include "armlint/utf8.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>

namespace armlint {

namespace {
// Length of the longest prefix of s[i..] that is a valid start of a UTF-8 sequence, and whether
// it is a complete one. Unicode's "maximal subpart" rule (which Java's decoder follows) replaces
// each maximal invalid prefix by one U+FFFD.
std::pair<std::size_t, bool> utf8_prefix(std::string_view s, std::size_t i) {
    const auto b0 = static_cast<unsigned char>(s[i]);
    if (b0 < 0x80) return {1, true};
    std::size_t need;
    unsigned char lo = 0x80, hi = 0xBF;  // allowed range of the second byte
    if (b0 >= 0xC2 && b0 <= 0xDF) {
        need = 2;
    } else if (b0 >= 0xE0 && b0 <= 0xEF) {
        need = 3;
        if (b0 == 0xE0) lo = 0xA0;
        if (b0 == 0xED) hi = 0x9F;
    } else if (b0 >= 0xF0 && b0 <= 0xF4) {
        need = 4;
        if (b0 == 0xF0) lo = 0x90;
        if (b0 == 0xF4) hi = 0x8F;
    } else {
        return {1, false};
    }
    std::size_t n = 1;
    for (; n < need && i + n < s.size(); ++n) {
        const auto b = static_cast<unsigned char>(s[i + n]);
        const bool ok = n == 1 ? (b >= lo && b <= hi) : (b & 0xC0) == 0x80;
        if (!ok) break;
    }
    return {n, n == need};
}
}  // namespace

bool is_valid_utf8(std::string_view text) {
    std::size_t i = 0;
    while (i < text.size() && static_cast<unsigned char>(text[i]) < 0x80)
        ++i;
    while (i < text.size()) {
        const auto [n, complete] = utf8_prefix(text, i);
        if (!complete) return false;
        i += n;
    }
    return true;
}

std::string valid_utf8(std::string_view text) {
    if (is_valid_utf8(text)) return std::string(text);
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size();) {
        const auto [n, complete] = utf8_prefix(text, i);
        if (complete) {
            out.append(text.substr(i, n));
        } else {
            out += "\xEF\xBF\xBD";
        }
        i += n;
    }
    return out;
}

namespace {
// The code point of the complete sequence of n bytes at s[i].
char32_t decode(std::string_view s, std::size_t i, std::size_t n) {
    const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[i + k]); };
    if (n == 1) return b(0);
    if (n == 2) return (char32_t(b(0) & 0x1F) << 6) | (b(1) & 0x3F);
    if (n == 3) return (char32_t(b(0) & 0x0F) << 12) | (char32_t(b(1) & 0x3F) << 6) | (b(2) & 0x3F);
    return (char32_t(b(0) & 0x07) << 18) | (char32_t(b(1) & 0x3F) << 12) |
           (char32_t(b(2) & 0x3F) << 6) | (b(3) & 0x3F);
}

bool reorders_text(char32_t c) {
    return (c >= 0x202A && c <= 0x202E) || (c >= 0x2066 && c <= 0x2069) || c == 0x200E ||
           c == 0x200F || c == 0x061C;
}

void append_hex(std::string& out, const char* prefix, unsigned value, int digits) {
    static constexpr char kHex[] = "0123456789ABCDEF";
    out += prefix;
    for (int shift = (digits - 1) * 4; shift >= 0; shift -= 4)
        out += kHex[(value >> shift) & 0xF];
}
}  // namespace

std::string printable_excerpt(std::string_view line) {
    std::string out;
    out.reserve(line.size());
    for (char c : valid_utf8(line)) {
        const auto b = static_cast<unsigned char>(c);
        if (b < 0x20 && c != '\t') {
            out += "\xE2\x90";  // U+2400 + b
            out += static_cast<char>(0x80 + b);
        } else if (b == 0x7F) {
            out += "\xE2\x90\xA1";  // U+2421 SYMBOL FOR DELETE
        } else {
            out += c;
        }
    }
    return out;
}

std::string printable(std::string_view text) {
    const bool plain = std::all_of(text.begin(), text.end(), [](char c) {
        return static_cast<unsigned char>(c) >= 0x20 && static_cast<unsigned char>(c) < 0x7F;
    });
    if (plain) return std::string(text);
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size();) {
        const auto [n, complete] = utf8_prefix(text, i);
        if (!complete) {  // each byte of an invalid sequence, as the bytes it was
            for (std::size_t k = 0; k < n; ++k)
                append_hex(out, "\\x", static_cast<unsigned char>(text[i + k]), 2);
            i += n;
            continue;
        }
        const char32_t c = decode(text, i, n);
        if (c == '\n') {
            out += "\\n";
        } else if (c == '\r') {
            out += "\\r";
        } else if (c == '\t') {
            out += "\\t";
        } else if (c < 0x20 || c == 0x7F) {
            append_hex(out, "\\x", static_cast<unsigned>(c), 2);
        } else if ((c >= 0x80 && c < 0xA0) || reorders_text(c) || c == 0xFFFE || c == 0xFFFF) {
            append_hex(out, "\\u", static_cast<unsigned>(c), 4);
        } else {
            out.append(text.substr(i, n));
        }
        i += n;
    }
    return out;
}

}  // namespace armlint
