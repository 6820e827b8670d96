#include "armlint/java_numbers.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

namespace armlint {

namespace {

bool is_hex_digit(char c) {
    return is_digit(c) || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F');
}

// Counts digits accepted by `pred` starting at `i`.
template <typename Pred>
std::size_t digits(std::string_view s, std::size_t i, Pred pred) {
    std::size_t n = 0;
    while (i + n < s.size() && pred(s[i + n]))
        ++n;
    return n;
}

// Checks that `body` (no sign, no suffix) is a Java decimal or hex floating literal.
bool valid_unsigned_literal(std::string_view body) {
    std::size_t i = 0;
    if (body.size() > 1 && body[0] == '0' && (body[1] == 'x' || body[1] == 'X')) {
        i = 2;
        std::size_t whole = digits(body, i, is_hex_digit);
        i += whole;
        std::size_t frac = 0;
        if (i < body.size() && body[i] == '.') frac = digits(body, ++i, is_hex_digit), i += frac;
        if (whole + frac == 0) return false;
        if (i >= body.size() || (body[i] != 'p' && body[i] != 'P')) return false;  // p required
        ++i;
    } else {
        std::size_t whole = digits(body, i, is_digit);
        i += whole;
        std::size_t frac = 0;
        if (i < body.size() && body[i] == '.') frac = digits(body, ++i, is_digit), i += frac;
        if (whole + frac == 0) return false;
        if (i == body.size()) return true;
        if (body[i] != 'e' && body[i] != 'E') return false;
        ++i;
    }
    if (i < body.size() && (body[i] == '+' || body[i] == '-')) ++i;
    std::size_t exp = digits(body, i, is_digit);
    return exp > 0 && i + exp == body.size();
}

// Validates Java's grammar and returns the text C's strtod/strtof understand, or nullopt.
std::optional<std::string> java_literal(std::string_view text) {
    std::string_view s = java_trim(text);
    std::string sign;
    if (!s.empty() && (s[0] == '+' || s[0] == '-')) {
        if (s[0] == '-') sign = "-";
        s.remove_prefix(1);
    }
    if (s == "NaN" || s == "Infinity") return sign + std::string(s == "NaN" ? "nan" : "inf");
    if (!s.empty() && (s.back() == 'f' || s.back() == 'F' || s.back() == 'd' || s.back() == 'D') &&
        !(s.size() > 1 && (s[1] == 'x' || s[1] == 'X') && s.find_first_of("pP") == s.npos)) {
        s.remove_suffix(1);
    }
    if (!valid_unsigned_literal(s)) return std::nullopt;
    return sign + std::string(s);
}

}  // namespace

bool is_json_number(std::string_view s, bool* integer) {
    std::size_t i = 0;
    bool whole = true;
    if (i < s.size() && s[i] == '-') ++i;
    if (i >= s.size() || !is_digit(s[i])) return false;
    if (s[i] == '0') {
        ++i;
    } else {
        while (i < s.size() && is_digit(s[i]))
            ++i;
    }
    if (i < s.size() && s[i] == '.') {
        whole = false;
        ++i;
        if (i >= s.size() || !is_digit(s[i])) return false;
        while (i < s.size() && is_digit(s[i]))
            ++i;
    }
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        whole = false;
        ++i;
        if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
        if (i >= s.size() || !is_digit(s[i])) return false;
        while (i < s.size() && is_digit(s[i]))
            ++i;
    }
    if (integer != nullptr) *integer = whole;
    return i == s.size();
}

std::string_view java_trim(std::string_view s) {
    while (!s.empty() && static_cast<unsigned char>(s.front()) <= ' ')
        s.remove_prefix(1);
    while (!s.empty() && static_cast<unsigned char>(s.back()) <= ' ')
        s.remove_suffix(1);
    return s;
}

std::optional<std::int32_t> java_parse_int(std::string_view text) {
    std::size_t i = 0;
    bool negative = false;
    if (!text.empty() && (text[0] == '+' || text[0] == '-')) negative = text[0] == '-', i = 1;
    if (i == text.size()) return std::nullopt;
    std::int64_t value = 0;
    for (; i < text.size(); ++i) {
        if (!is_digit(text[i])) return std::nullopt;
        value = value * 10 + (text[i] - '0');
        if (value > 2147483648LL) return std::nullopt;
    }
    if (negative) value = -value;
    if (value > std::numeric_limits<std::int32_t>::max()) return std::nullopt;
    return static_cast<std::int32_t>(value);
}

std::optional<double> java_parse_double(std::string_view text) {
    auto literal = java_literal(text);
    if (!literal) return std::nullopt;
    if (*literal == "nan" || *literal == "-nan") return std::numeric_limits<double>::quiet_NaN();
    return std::strtod(literal->c_str(), nullptr);
}

std::optional<float> java_parse_float(std::string_view text) {
    auto literal = java_literal(text);
    if (!literal) return std::nullopt;
    if (*literal == "nan" || *literal == "-nan") return std::numeric_limits<float>::quiet_NaN();
    return std::strtof(literal->c_str(), nullptr);
}

namespace {

// Clinger's fast path for the common literal, `-?digits(.digits)?` with a significand below 2^53
// and at most 22 fraction digits: the significand and the power of ten are exact doubles, so one
// IEEE division rounds correctly. Nullopt for anything else.
std::optional<double> short_decimal(std::string_view body, bool negative) {
    static constexpr double kPowersOfTen[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                              1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                              1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
    constexpr std::uint64_t kExactLimit = std::uint64_t{1} << 53;
    if (body.size() > 19) return std::nullopt;  // so the significand cannot overflow
    std::uint64_t significand = 0;
    std::size_t fraction_digits = 0;
    bool in_fraction = false;
    for (char c : body) {
        if (is_digit(c)) {
            significand = significand * 10 + static_cast<std::uint64_t>(c - '0');
            fraction_digits += in_fraction ? 1 : 0;
        } else if (c == '.' && !in_fraction) {
            in_fraction = true;
        } else {
            return std::nullopt;
        }
    }
    if (significand >= kExactLimit) return std::nullopt;
    // An integer is read as a long, so `-0` is +0.0; `-0.0` keeps its sign.
    if (!in_fraction && significand == 0) return 0.0;
    const double magnitude = static_cast<double>(significand) / kPowersOfTen[fraction_digits];
    return negative ? -magnitude : magnitude;
}

}  // namespace

double gson_number_value(std::string_view literal) {
    const bool negative = literal.starts_with('-');
    const std::string_view body = literal.substr(negative ? 1 : 0);
    if (const std::optional<double> fast = short_decimal(body, negative)) return *fast;
    if (body.starts_with('N')) return std::numeric_limits<double>::quiet_NaN();
    if (body.starts_with('I')) {
        return negative ? -std::numeric_limits<double>::infinity()
                        : std::numeric_limits<double>::infinity();
    }
    double value = 0;
    const auto [end, error] =
        std::from_chars(literal.data(), literal.data() + literal.size(), value);
    if (error == std::errc::result_out_of_range) {
        // from_chars leaves the value alone then; strtod gives the signed zero or infinity.
        value = std::strtod(std::string(literal).c_str(), nullptr);
    }
    if (value == 0 && body.find_first_of(".eE") == std::string_view::npos) return 0.0;
    return value;
}

}  // namespace armlint
