// Equality of two short texts (a key against a grammar's field names, a value against an
// enumeration's), without a library call for the lengths keys have: the checker compares every
// key and enumeration value of a file this way.
#pragma once

#include <cstdint>
#include <cstring>
#include <string_view>

namespace armlint {

inline bool same_text(std::string_view a, std::string_view b) {
    const std::size_t n = a.size();
    if (n != b.size()) return false;
    const char* x = a.data();
    const char* y = b.data();
    // Two overlapping words cover the text: its first and its last 8 (or 4) bytes.
    if (n >= 8 && n <= 16) {
        std::uint64_t x0, y0, x1, y1;
        std::memcpy(&x0, x, 8);
        std::memcpy(&y0, y, 8);
        std::memcpy(&x1, x + n - 8, 8);
        std::memcpy(&y1, y + n - 8, 8);
        return ((x0 ^ y0) | (x1 ^ y1)) == 0;
    }
    if (n >= 4 && n < 8) {
        std::uint32_t x0, y0, x1, y1;
        std::memcpy(&x0, x, 4);
        std::memcpy(&y0, y, 4);
        std::memcpy(&x1, x + n - 4, 4);
        std::memcpy(&y1, y + n - 4, 4);
        return ((x0 ^ y0) | (x1 ^ y1)) == 0;
    }
    return std::memcmp(x, y, n) == 0;
}

}  // namespace armlint
