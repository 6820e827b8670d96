// Equality of two short texts (a key against a grammar's field names, a value against an
// enumeration's), without a library call for the lengths keys have: the checker compares every
// key and enumeration value of a file this way.
#pragma once

#include <cstdint>
#include <cstring>
#include <string_view>

namespace armlint {

// Whether the first and the last sizeof(Word) bytes of x and y agree (n >= sizeof(Word)).
template <typename Word>
bool same_ends(const char* x, const char* y, std::size_t n) {
    Word x0, y0, x1, y1;
    std::memcpy(&x0, x, sizeof(Word));
    std::memcpy(&y0, y, sizeof(Word));
    std::memcpy(&x1, x + n - sizeof(Word), sizeof(Word));
    std::memcpy(&y1, y + n - sizeof(Word), sizeof(Word));
    return ((x0 ^ y0) | (x1 ^ y1)) == 0;
}

inline bool same_text(std::string_view a, std::string_view b) {
    const std::size_t n = a.size();
    if (n != b.size()) return false;
    // Two overlapping words cover a text of 4 to 16 bytes: its first and its last 8 (or 4).
    if (n >= 8 && n <= 16) return same_ends<std::uint64_t>(a.data(), b.data(), n);
    if (n >= 4 && n < 8) return same_ends<std::uint32_t>(a.data(), b.data(), n);
    return std::memcmp(a.data(), b.data(), n) == 0;
}

}  // namespace armlint
