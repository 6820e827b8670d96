// same_text (core/same_text.hpp) is string equality, at every length and for a difference at
// every position: its word compares must cover each byte.
#include <gtest/gtest.h>

#include <string>

#include "core/same_text.hpp"

namespace armlint {
namespace {

TEST(SameText, IsEqualityAtEveryLengthAndPosition) {
    for (std::size_t n = 0; n <= 24; ++n) {
        std::string a;
        for (std::size_t i = 0; i < n; ++i)
            a += static_cast<char>('a' + i % 26);
        EXPECT_TRUE(same_text(a, std::string(a))) << n;
        EXPECT_FALSE(same_text(a, a + "x")) << n;
        for (std::size_t i = 0; i < n; ++i) {
            std::string b = a;
            b[i] = static_cast<char>(b[i] ^ 0x20);
            EXPECT_FALSE(same_text(a, b)) << n << " " << i;
        }
    }
}

}  // namespace
}  // namespace armlint
