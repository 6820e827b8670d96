// Java's number parsing as Forge meets it (forge-behaviour.md, "Numbers", "Element blending",
// "Clip init").
#include "armlint/java_numbers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>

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

}  // namespace
}  // namespace armlint
