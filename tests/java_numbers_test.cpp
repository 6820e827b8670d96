// Java's number parsing as Forge meets it (forge-behaviour.md, "Numbers", "Element blending",
// "Clip init").
#include "armlint/java_numbers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

namespace armlint {
namespace {

TEST(JavaParseInt, AcceptsWhatIntegerParseIntAccepts) {
    EXPECT_EQ(java_parse_int("0"), 0);
    EXPECT_EQ(java_parse_int("01"), 1);
    EXPECT_EQ(java_parse_int("-1"), -1);
    EXPECT_EQ(java_parse_int("+2"), 2);
    EXPECT_EQ(java_parse_int("2147483647"), 2147483647);
    EXPECT_EQ(java_parse_int("-2147483648"), std::numeric_limits<std::int32_t>::min());
}

TEST(JavaParseInt, RejectsWhatIntegerParseIntRejects) {
    for (const char* bad :
         {"1.0", " 1", "1 ", "abc", "99999999999", "2147483648", "", "+", "-", "0x1", "1e2"}) {
        EXPECT_FALSE(java_parse_int(bad).has_value()) << bad;
    }
}

TEST(JavaParseDouble, AcceptsJavaFloatingLiterals) {
    EXPECT_EQ(java_parse_double("0.5"), 0.5);
    EXPECT_EQ(java_parse_double(" 2 "), 2.0);
    EXPECT_EQ(java_parse_double("1e1"), 10.0);
    EXPECT_EQ(java_parse_double("0x1p-1"), 0.5);
    EXPECT_EQ(java_parse_double("1f"), 1.0);
    EXPECT_EQ(java_parse_double("2D"), 2.0);
    EXPECT_EQ(java_parse_double(".5"), 0.5);
    EXPECT_EQ(java_parse_double("+1"), 1.0);
    EXPECT_EQ(java_parse_double("1."), 1.0);
    EXPECT_EQ(java_parse_double("01"), 1.0);
    EXPECT_EQ(java_parse_double("-Infinity"), -std::numeric_limits<double>::infinity());
    EXPECT_TRUE(std::isnan(*java_parse_double("NaN")));
}

TEST(JavaParseDouble, RejectsWhatDoubleParseDoubleRejects) {
    for (const char* bad :
         {"abc", "0x10", "1e", "e5", "", ".", "NaNf", "inf", "1,5", "--1", "Infinityd", "0x.p1"}) {
        EXPECT_FALSE(java_parse_double(bad).has_value()) << bad;
    }
}

TEST(JavaDoubleToFloat, RoundsOnceFromTheDouble) {
    // forge-behaviour.md: this literal gives 1.0f through double, 1.0000001f through strtof.
    const char* literal = "1.00000005960464477539062500000001";
    EXPECT_EQ(java_double_to_float(*java_parse_double(literal)), 1.0f);
    EXPECT_EQ(std::strtof(literal, nullptr), std::nextafter(1.0f, 2.0f));
}

TEST(JavaDoubleToFloat, OverflowsToInfinityAndUnderflowsToZero) {
    EXPECT_EQ(java_double_to_float(1e40), std::numeric_limits<float>::infinity());
    EXPECT_EQ(java_double_to_float(-1e40), -std::numeric_limits<float>::infinity());
    EXPECT_EQ(java_double_to_float(1e-50), 0.0f);
    EXPECT_EQ(java_double_to_float(0x1.ffffffp127), std::numeric_limits<float>::infinity());
    EXPECT_EQ(java_double_to_float(0x1.fffffefp127), std::numeric_limits<float>::max());
}

TEST(JavaParseFloat, EventTimeForms) {
    EXPECT_EQ(java_parse_float(" 0.75"), 0.75f);
    EXPECT_EQ(java_parse_float("+0.3"), 0.3f);
    EXPECT_EQ(java_parse_float("1e-1"), 0.1f);
    EXPECT_EQ(java_parse_float("0x1p-1"), 0.5f);
    EXPECT_EQ(java_parse_float("1f"), 1.0f);
    EXPECT_EQ(java_parse_float("0.5"), java_parse_float("0.50"));
    EXPECT_TRUE(std::signbit(*java_parse_float("-0")));
    EXPECT_EQ(java_parse_float("Infinity"), std::numeric_limits<float>::infinity());
    EXPECT_FALSE(java_parse_float("half").has_value());
}

// Gson's nextDouble on a bare number token (the checker's and the evaluator's numbers).
TEST(GsonNumberValue, IsCorrectlyRoundedLikeDoubleParseDouble) {
    EXPECT_EQ(gson_number_value("0.1"), 0.1);
    EXPECT_EQ(gson_number_value("0.7071067811865476"), 0.7071067811865476);
    EXPECT_EQ(gson_number_value("-1.5e3"), -1500.0);
    EXPECT_EQ(gson_number_value("9007199254740993"), 9007199254740992.0);  // ties to even
    EXPECT_EQ(gson_number_value("1.00000005960464477539062500000001"),
              *java_parse_double("1.00000005960464477539062500000001"));
    EXPECT_EQ(gson_number_value("4.9e-324"), std::numeric_limits<double>::denorm_min());
}

TEST(GsonNumberValue, ZerosKeepTheirSignUnlessReadAsALong) {
    // RapidJSON 1.1.0's full-precision conversion gave 1.8189894e-12 for this one.
    EXPECT_EQ(gson_number_value("0e-45"), 0.0);
    EXPECT_FALSE(std::signbit(gson_number_value("0e-45")));
    EXPECT_TRUE(std::signbit(gson_number_value("-0e-45")));
    EXPECT_TRUE(std::signbit(gson_number_value("-0.0")));
    // forge-behaviour.md: Gson 2.8.0 reads `-0` as a long, so it is +0.0.
    EXPECT_FALSE(std::signbit(gson_number_value("-0")));
}

TEST(GsonNumberValue, UnderflowsToZeroAndOverflowsToInfinity) {
    EXPECT_EQ(gson_number_value("1e-400"), 0.0);
    EXPECT_TRUE(std::signbit(gson_number_value("-1e-400")));
    EXPECT_EQ(gson_number_value("1.8e308"), std::numeric_limits<double>::infinity());
    EXPECT_EQ(gson_number_value("-1.8e308"), -std::numeric_limits<double>::infinity());
    EXPECT_EQ(gson_number_value("-Infinity"), -std::numeric_limits<double>::infinity());
    EXPECT_TRUE(std::isnan(gson_number_value("NaN")));
    const std::string digits(10000, '7');
    EXPECT_EQ(gson_number_value(digits), std::numeric_limits<double>::infinity());
    EXPECT_EQ(gson_number_value("0." + digits), *java_parse_double("0." + digits));
}

// The short-decimal fast path and the general conversion agree with strtod on every literal.
TEST(GsonNumberValue, AgreesWithStrtodOnManyLiterals) {
    std::uint64_t state = 88172645463325252u;  // xorshift64, fixed: the same literals every run
    auto next = [&state] {
        state ^= state << 13, state ^= state >> 7, state ^= state << 17;
        return state;
    };
    for (int i = 0; i < 200000; ++i) {
        std::string literal = next() % 4 == 0 ? "-" : "";
        literal += std::to_string(next() % 100000);
        if (next() % 2) literal += "." + std::to_string(next() >> (next() % 64));
        if (next() % 8 == 0) literal += "e" + std::to_string(static_cast<int>(next() % 60) - 30);
        const double expected = std::strtod(literal.c_str(), nullptr);
        const double got = gson_number_value(literal);
        ASSERT_EQ(got, expected) << literal;
        // A zero keeps the sign written, except an integer's, which Gson reads as a long.
        const bool integer = literal.find_first_of(".e") == std::string::npos;
        if (expected == 0.0) {
            ASSERT_EQ(std::signbit(got), std::signbit(expected) && !integer) << literal;
        }
    }
}

}  // namespace
}  // namespace armlint
