#include "armlint/armature.hpp"

#include <algorithm>

namespace armlint {

namespace {
template <typename Enum, std::size_t N>
std::optional<Enum> find_name(const std::array<std::string_view, N>& names, std::string_view name) {
    auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) return std::nullopt;
    return static_cast<Enum>(it - names.begin());
}
}  // namespace

std::optional<Variable> variable_from_name(std::string_view name) {
    return find_name<Variable>(kVariableNames, name);
}

std::optional<Interpolation> interpolation_from_name(std::string_view name) {
    return find_name<Interpolation>(kInterpolationNames, name);
}

}  // namespace armlint
