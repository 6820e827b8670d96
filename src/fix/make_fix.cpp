#include "fix/make_fix.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>

#include "armlint/java_numbers.hpp"

namespace armlint {

std::string_view applicability_name(Applicability a) {
    return a == Applicability::safe ? "safe" : "unsafe";
}

}  // namespace armlint

namespace armlint::fix {

Fix one_edit(Applicability applicability, Edit edit) {
    Fix fix;
    fix.applicability = applicability;
    fix.edits.push_back(std::move(edit));
    return fix;
}

std::optional<std::string> json_number_literal(std::string_view written, double value) {
    if (!std::isfinite(value)) return std::nullopt;
    const std::string_view trimmed = java_trim(written);
    bool integer = false;
    // Gson reads an integer literal as a long, so `-0` would lose its sign.
    const bool negative_zero = value == 0 && std::signbit(value);
    if (is_json_number(trimmed, &integer) && !(integer && negative_zero)) {
        return std::string(trimmed);
    }
    if (negative_zero) return "-0.0";
    return fmt::format("{}", value);
}

std::string plain_decimal(float value) {
    if (value == 0) return "0";
    std::string shortest = fmt::format("{}", value);
    const std::size_t e = shortest.find('e');
    if (e == std::string::npos) return shortest;
    // d.ddde±N: move the point N places.
    const int exponent = std::atoi(shortest.c_str() + e + 1);
    std::string mantissa = shortest.substr(0, e);
    const bool negative = !mantissa.empty() && mantissa[0] == '-';
    if (negative) mantissa.erase(0, 1);
    std::string digits;
    for (char c : mantissa) {
        if (c != '.') digits += c;
    }
    const int point = 1 + exponent;  // digits before the point
    std::string out;
    if (point <= 0) {
        out = "0." + std::string(static_cast<std::size_t>(-point), '0') + digits;
    } else if (static_cast<std::size_t>(point) >= digits.size()) {
        out = digits + std::string(static_cast<std::size_t>(point) - digits.size(), '0');
    } else {
        out = digits.substr(0, static_cast<std::size_t>(point)) + "." +
              digits.substr(static_cast<std::size_t>(point));
    }
    return negative ? "-" + out : out;
}

}  // namespace armlint::fix
