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

std::optional<ForgeTarget> forge_target_from_name(std::string_view name) {
    if (name == "1.10" || name == "1.10.2") return ForgeTarget::mc1_10;
    if (name == "1.11") return ForgeTarget::mc1_11;
    if (name == "1.11.2") return ForgeTarget::mc1_11_2;
    if (name == "1.12" || name == "1.12.1") return ForgeTarget::mc1_12;
    if (name == "1.12.2") return ForgeTarget::mc1_12_2;
    return std::nullopt;
}

std::string_view forge_target_name(ForgeTarget target) {
    switch (target) {
        case ForgeTarget::mc1_10:
            return "1.10";
        case ForgeTarget::mc1_11:
            return "1.11";
        case ForgeTarget::mc1_11_2:
            return "1.11.2";
        case ForgeTarget::mc1_12:
            return "1.12";
        case ForgeTarget::mc1_12_2:
            return "1.12.2";
    }
    return "1.12.2";
}

bool forge_has_variable(ForgeTarget target, Variable variable) {
    const bool origin = variable == Variable::origin_x || variable == Variable::origin_y ||
                        variable == Variable::origin_z;
    return !origin || target == ForgeTarget::mc1_11_2 || target == ForgeTarget::mc1_12_2;
}

}  // namespace armlint
