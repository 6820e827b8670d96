#include "armlint/utf8.hpp"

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

}  // namespace armlint
