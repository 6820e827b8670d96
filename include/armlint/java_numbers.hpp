// Java's number parsing, as Forge meets it: Integer.parseInt for element index keys,
// Double.parseDouble for quoted samples and weights, Float.parseFloat for event times, and the
// double -> float cast Gson applies to every float.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string_view>

namespace armlint {

// '0' to '9', the digits of JSON's and Java's number literals (Character.isDigit would also take
// other scripts' digits, which no literal Forge reads holds).
constexpr bool is_digit(char c) {
    return c >= '0' && c <= '9';
}

// JSON's number grammar, -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?, the tokens Gson's
// reader reads as numbers; `integer` (when given) is set to whether it has no fraction and no
// exponent.
bool is_json_number(std::string_view text, bool* integer = nullptr);

// String.trim, as Double.parseDouble applies it: every character up to ' ' off both ends.
std::string_view java_trim(std::string_view text);

// Integer.parseInt(s, 10) for ASCII input: optional sign, one or more digits, int range.
std::optional<std::int32_t> java_parse_int(std::string_view text);

// Double.parseDouble: trims chars <= ' ', then [sign] (NaN | Infinity | decimal | hex float)
// with an optional f/F/d/D suffix on decimal and hex forms. Correctly rounded.
std::optional<double> java_parse_double(std::string_view text);

// Float.parseFloat: the same grammar, rounded straight to float (not via double).
std::optional<float> java_parse_float(std::string_view text);

// The double Gson 2.8.0's nextDouble gives for a bare number token that JSON's grammar (or the
// lenient NaN, Infinity and -Infinity) accepts: an integer that fits in a long is read as that
// long (so `-0` is +0.0), anything else with Double.parseDouble, correctly rounded, with
// underflow to a signed zero and overflow to a signed infinity.
double gson_number_value(std::string_view literal);

// Doubles at or beyond this magnitude (FLT_MAX + half an ulp) become an infinite float: the tie
// rounds to the even neighbour, infinity, because FLT_MAX has an odd significand.
inline constexpr double kFloatOverflow = 0x1.ffffffp+127;

// Java's (float) cast of a double: round to nearest even, overflow to +-Infinity. (A plain C++
// cast of an out-of-range double is undefined behaviour.) Inline: every sample goes through it.
inline float java_double_to_float(double value) {
    if (value >= kFloatOverflow) return std::numeric_limits<float>::infinity();
    if (value <= -kFloatOverflow) return -std::numeric_limits<float>::infinity();
    return static_cast<float>(value);
}

}  // namespace armlint
