// The checker takes RapidJSON's own number conversion where it is provably Gson's and converts
// the literal's bytes again where it may not be (json/walker.hpp): every value it judges or
// keeps must be the one the sampler's exact conversion (gson_number_value) gives.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "armlint/java_numbers.hpp"
#include "support/checking.hpp"

namespace armlint {
namespace {

using testing::check_text;

std::string armature_with_samples(const std::vector<std::string>& literals) {
    std::string json =
        R"({"joints": {"lid": {"0": [1.0]}}, "clips": {"open": {"loop": true, "joint_clips": )"
        R"({"lid": [{"variable": "offset_x", "type": "uniform", "interpolation": "linear", )"
        R"("samples": [)";
    for (std::size_t i = 0; i < literals.size(); ++i) {
        json += i == 0 ? "" : ", ";
        json += literals[i];
    }
    json += R"(]}]}, "events": {}}}})";
    return json;
}

// Literals of every shape the reader takes differently: short decimals (RapidJSON's value is
// kept), long ones and exponents (converted again), integers of every width, and the bytes a
// chunk boundary may split.
std::vector<std::string> literal_mix(std::size_t count) {
    std::mt19937_64 random(20261224);
    // Around the limits of RapidJSON's exact case (15 digits, |p| <= 22, 16 bytes).
    std::vector<std::string> out = {"3e23",
                                    "9e22",
                                    "1e22",
                                    "8.5e-9",
                                    "1.5e-8",
                                    "0.00000001",
                                    "123456789012.5",
                                    "1234567890123.45",
                                    "0.1",
                                    "-0.3e1",
                                    "7.000000000000001",
                                    "9007199254740993.0",
                                    "1e-22"};
    out.reserve(out.size() + count);
    for (std::size_t i = 0; i < count; ++i) {
        const double magnitude = std::ldexp(static_cast<double>(random() >> 11), -53) *
                                 std::pow(10.0, static_cast<int>(random() % 40) - 20);
        const double value = (random() & 1) ? -magnitude : magnitude;
        switch (random() % 6) {
            case 0:
                out.push_back(fmt::format("{:.17g}", value));
                break;  // round-trip, long
            case 1:
                out.push_back(fmt::format("{:.6f}", value));
                break;  // short decimal
            case 2:
                out.push_back(fmt::format("{:.15f}", value));
                break;  // long decimal
            case 3:
                out.push_back(fmt::format("{:e}", value));
                break;  // exponent
            case 4:
                out.push_back(fmt::format("{}", static_cast<std::int64_t>(random())));
                break;
            default:
                out.push_back(fmt::format("{}", random() % 100000));
                break;
        }
    }
    return out;
}

TEST(NumberValues, EveryKeptSampleIsGsonsValue) {
    const std::vector<std::string> literals = literal_mix(20000);
    for (std::size_t chunk : {16, 64 * 1024}) {
        CheckOptions options;
        options.build_armature = true;
        options.chunk_size = chunk;
        const auto checked = check_text(armature_with_samples(literals), options);
        ASSERT_TRUE(checked.check.armature) << checked.describe();
        const std::vector<float>& kept =
            checked.check.armature->clips.at(0).joint_clips.at(0).tracks.at(0).samples;
        ASSERT_EQ(kept.size(), literals.size());
        for (std::size_t i = 0; i < literals.size(); ++i) {
            const float expected = java_double_to_float(gson_number_value(literals[i]));
            ASSERT_EQ(std::bit_cast<std::uint32_t>(kept[i]), std::bit_cast<std::uint32_t>(expected))
                << literals[i] << " with chunks of " << chunk;
        }
    }
}

// V406 fires exactly when Forge's float cast overflows: decided on the double, at its last bit.
TEST(NumberValues, CheckAndSamplerAgreeOnTheFloatBoundAtTheLastUlp) {
    double below = kFloatOverflow, above = kFloatOverflow;
    std::vector<double> around = {kFloatOverflow};
    for (int i = 0; i < 3; ++i) {
        below = std::nextafter(below, 0.0);
        above = std::nextafter(above, INFINITY);
        around.push_back(below);
        around.push_back(above);
    }
    int overflowing = 0;
    for (double value : around) {
        // The shortest round trip has an exponent; the plain digits overflow RapidJSON's
        // integers, so it accumulates them in a double: both are read again from their bytes.
        for (const std::string& literal :
             {fmt::format("{:.17g}", value), fmt::format("{:.0f}", value),
              fmt::format("-{:.17g}", value)}) {
            const bool overflows = std::isinf(java_double_to_float(gson_number_value(literal)));
            overflowing += overflows;
            const auto checked = check_text(armature_with_samples({literal, "0"}));
            EXPECT_EQ(!checked.with_code("V406").empty(), overflows) << literal;
        }
    }
    EXPECT_EQ(overflowing, 4 * 3);  // the bound itself and the three above, in each form
}

TEST(NumberValues, MinusZeroIsAnIntegerToGsonAndNegativeAsADecimal) {
    CheckOptions options;
    options.build_armature = true;
    const auto checked = check_text(armature_with_samples({"-0", "-0.0", "0", "-0e0"}), options);
    ASSERT_TRUE(checked.check.armature);
    const auto& kept = checked.check.armature->clips[0].joint_clips[0].tracks[0].samples;
    ASSERT_EQ(kept.size(), 4u);
    EXPECT_FALSE(std::signbit(kept[0]));  // a long, 0L
    EXPECT_TRUE(std::signbit(kept[1]));
    EXPECT_FALSE(std::signbit(kept[2]));
    EXPECT_TRUE(std::signbit(kept[3]));
}

}  // namespace
}  // namespace armlint
