// Java numeric semantics that C++ does not give for free (internal to src/evaluate).
//
// forge-behaviour.md, number facts: every float operation is binary32 round-to-nearest (the
// build uses -ffp-contract=off), Java `%` on floats is fmodf, and double appears only where
// Forge's source uses it. These helpers cover the remaining conversions.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

namespace armlint::java {

// Float.floatToIntBits: every NaN is the canonical 0x7fc00000.
inline std::int32_t float_to_int_bits(float value) {
    if (std::isnan(value)) return 0x7fc00000;
    return std::bit_cast<std::int32_t>(value);
}

// Float.compare, the order of a TreeMap<Float, …>: -0 < +0, NaN == NaN, NaN > +Infinity.
inline int float_compare(float a, float b) {
    if (a < b) return -1;
    if (a > b) return 1;
    std::int32_t a_bits = float_to_int_bits(a);
    std::int32_t b_bits = float_to_int_bits(b);
    if (a_bits == b_bits) return 0;
    return a_bits < b_bits ? -1 : 1;
}

// (int) Math.round(x) for an integral or non-finite double (it is only applied to Math.floor
// results): Math.round saturates to long, NaN gives 0, and the (int) cast keeps the low 32 bits.
inline std::int32_t round_integral_to_int(double integral) {
    if (std::isnan(integral)) return 0;
    constexpr double kTwoTo63 = 9223372036854775808.0;
    std::int64_t as_long = 0;
    if (integral >= kTwoTo63) {
        as_long = INT64_MAX;
    } else if (integral < -kTwoTo63) {
        as_long = INT64_MIN;
    } else {
        as_long = static_cast<std::int64_t>(integral);
    }
    return static_cast<std::int32_t>(as_long);  // modular since C++20, like Java's l2i
}

// MathHelper.clamp(int, int, int): the minimum is checked first, so clamp(0, 0, -1) == -1.
inline int clamp_int(int value, int min, int max) {
    if (value < min) return min;
    return value > max ? max : value;
}

// Math.min(float, float): NaN if either is NaN, and -0 is below +0.
inline float min_float(float a, float b) {
    if (std::isnan(a)) return a;
    if (a == 0.0f && b == 0.0f && std::signbit(b)) return b;
    return a <= b ? a : b;
}

// Math.max(float, float): NaN if either is NaN, and +0 is above -0.
inline float max_float(float a, float b) {
    if (std::isnan(a)) return a;
    if (a == 0.0f && b == 0.0f && std::signbit(a)) return b;
    return a >= b ? a : b;
}

}  // namespace armlint::java
