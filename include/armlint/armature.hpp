// The checked, in-memory model of one armature file: only what `armlint sample` needs.
//
// The checker fills it (check.hpp, CheckOptions::build_armature) exactly as Forge would bind the
// file: numbers are read as double and cast to float, duplicate map keys keep the last value at the
// position of the first occurrence, event times that parse to the same float collapse to the later
// entry. Only files without errors are handed to the evaluator.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace armlint {

// The 14 animatable variables of Forge 1.12.2 (ModelBlockAnimation's @SerializedName values).
enum class Variable : std::uint8_t {
    offset_x,
    offset_y,
    offset_z,
    scale,
    scale_x,
    scale_y,
    scale_z,
    axis_x,
    axis_y,
    axis_z,
    angle,
    origin_x,
    origin_y,
    origin_z,
};
inline constexpr int kVariableCount = 14;

inline constexpr std::array<std::string_view, kVariableCount> kVariableNames = {
    "offset_x", "offset_y", "offset_z", "scale", "scale_x",  "scale_y",  "scale_z",
    "axis_x",   "axis_y",   "axis_z",   "angle", "origin_x", "origin_y", "origin_z",
};

constexpr std::string_view variable_name(Variable v) {
    return kVariableNames[static_cast<std::size_t>(v)];
}
std::optional<Variable> variable_from_name(std::string_view name);

// The Forge versions armlint can check for (--forge). Only the variables differ between them
// (../shared/asm-behaviour.md §4): origin_x/y/z exist from Forge 13.20.1 for Minecraft 1.11.2
// and from late 14.23.0 builds for 1.12.2, and every 14.23.1 to 14.23.5 build.
enum class ForgeTarget : std::uint8_t { mc1_10, mc1_11, mc1_11_2, mc1_12, mc1_12_2 };
inline constexpr ForgeTarget kDefaultForgeTarget = ForgeTarget::mc1_12_2;
// "1.10", "1.10.2", "1.11", "1.11.2", "1.12", "1.12.1", "1.12.2".
std::optional<ForgeTarget> forge_target_from_name(std::string_view name);
std::string_view forge_target_name(ForgeTarget target);
// Whether Forge for that Minecraft version knows the variable (the origin variables are later).
bool forge_has_variable(ForgeTarget target, Variable variable);

enum class Interpolation : std::uint8_t { nearest, linear };
inline constexpr std::array<std::string_view, 2> kInterpolationNames = {"nearest", "linear"};

constexpr std::string_view interpolation_name(Interpolation i) {
    return kInterpolationNames[static_cast<std::size_t>(i)];
}
std::optional<Interpolation> interpolation_from_name(std::string_view name);

// One element of a joint's index map: `"<element_index>": [weight, ...]`.
struct JointElement {
    std::int32_t element_index = 0;  // Integer.parseInt of the key; may be negative
    std::vector<float> weights;      // Forge only reads weights[0]
};

struct Joint {
    std::string name;
    std::vector<JointElement> elements;  // file order
};

// One entry of a joint's variable list ("variable clip"), in file order.
struct Track {
    Variable variable = Variable::offset_x;
    Interpolation interpolation = Interpolation::nearest;
    std::vector<float> samples;
};

struct JointClip {
    std::string joint;  // may name a joint that `joints` lacks (evaluated, never drawn)
    std::vector<Track> tracks;
};

struct Event {
    float time = 0;  // Float.parseFloat of the key
    std::string text;
};

struct Clip {
    std::string name;
    bool loop = false;
    std::vector<JointClip> joint_clips;  // file order
    std::vector<Event> events;           // file order, after collapsing equal float times
};

struct Armature {
    std::vector<Joint> joints;  // file order
    std::vector<Clip> clips;    // file order
};

}  // namespace armlint
