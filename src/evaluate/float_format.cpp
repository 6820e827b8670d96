#include "armlint/float_format.hpp"

#include <array>
#include <charconv>
#include <cmath>

namespace armlint {

std::string format_float(float value) {
    if (std::isnan(value)) return "NaN";
    if (std::isinf(value)) return value > 0 ? "Infinity" : "-Infinity";
    // to_chars without a precision is the shortest round-trip form; it keeps "-0".
    std::array<char, 32> buffer{};
    auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    if (error != std::errc{}) return "NaN";  // cannot happen: 32 chars fit any float
    return std::string(buffer.data(), end);
}

std::string format_float_json(float value) {
    if (std::isfinite(value)) return format_float(value);
    std::string quoted = "\"";  // appended step by step: GCC 12 -Wrestrict misfires on a + b + c
    quoted += format_float(value);
    quoted += '"';
    return quoted;
}

void append_float_json(std::string& out, float value) {
    if (!std::isfinite(value)) {
        out += '"';
        out += std::isnan(value) ? "NaN" : value > 0 ? "Infinity" : "-Infinity";
        out += '"';
        return;
    }
    std::array<char, 32> buffer{};
    auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    out.append(buffer.data(), error == std::errc{} ? end : buffer.data());
}

}  // namespace armlint
