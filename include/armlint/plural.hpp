// "1 element", "2 elements": a count and its noun, in the one place that knows English plurals
// (every noun armlint counts takes an -s; irregular ones pass their plural).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace armlint {

inline std::string counted(std::size_t n, std::string_view singular, std::string_view plural = {}) {
    std::string out = std::to_string(n) + " ";
    if (n == 1) return out.append(singular);
    if (plural.empty()) return out.append(singular).append("s");
    return out.append(plural);
}

}  // namespace armlint
