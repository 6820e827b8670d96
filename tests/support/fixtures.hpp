// Small files the end-to-end tests write into temporary packs, each spelt once. Tests match
// diagnostics at fixed line:column positions in them (`bad.json:2:40: error[V401]`): change
// one only with every test that uses it.
#pragma once

#include <string>

namespace armlint::testing {

// One error, V401 (the unknown variable `offset_q`, at 2:40), in a clip that does not loop.
inline constexpr const char* kV401Armature =
    R"({"joints": {"lid": {"0": [1]}}, "clips": {"open": {"loop": false,
  "joint_clips": {"lid": [{"variable": "offset_q", "type": "uniform",
  "interpolation": "linear", "samples": [0, 0.5]}]}, "events": {}}}})";

// The same error in a clip that loops: V401 and nothing else.
inline constexpr const char* kV401LoopingArmature =
    R"({"joints": {"lid": {"0": [1]}}, "clips": {"open": {"loop": true,
  "joint_clips": {"lid": [{"variable": "offset_q", "type": "uniform",
  "interpolation": "linear", "samples": [0, 0.5]}]}, "events": {}}}})";

// One warning and nothing else: C301 (the clip has no `loop`).
inline constexpr const char* kC301Armature =
    R"({"joints": {"lid": {"0": [1]}}, "clips": {"open": {
  "joint_clips": {"lid": [{"variable": "offset_y", "type": "uniform",
  "interpolation": "linear", "samples": [0, 0.5]}]}, "events": {}}}})";

// A clean armature for a pack: joint `lid` on element 0, the looping clip `open`.
inline constexpr const char* kLidArmature =
    R"({"joints": {"lid": {"0": [1.0]}}, "clips": {"open": {"loop": true, "joint_clips": {"lid": [)"
    R"({"variable": "offset_y", "type": "uniform", "interpolation": "linear", "samples": [0, 1]}]},)"
    R"( "events": {}}}})";

// A block model with one element, the model kLidArmature's element 0 needs.
inline constexpr const char* kOneElementModel =
    R"({"elements": [{"from": [0, 0, 0], "to": [16, 16, 16]}]})";

// An animation state machine with the one state `idle` (playing `#identity`) and `clips` (a
// comma-separated list of `"name": clip` members) after it, and `transitions`.
inline std::string state_machine(const std::string& clips, const std::string& transitions = "{}") {
    return R"({"parameters": {}, "clips": {"idle": "#identity", )" + clips +
           R"(}, "states": ["idle"], "transitions": )" + transitions +
           R"(, "start_state": "idle"})";
}

}  // namespace armlint::testing
