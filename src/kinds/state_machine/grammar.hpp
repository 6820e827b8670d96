// THE grammar of an animation state machine (ASM) file, as Forge 1.12.2 binds it
// (../shared/asm-behaviour.md §2; the table is in src/kinds/state_machine/grammar.cpp). Clips and
// time values are tagged arrays, `["apply", clip, time]`, nested to any depth.
#pragma once

#include <array>
#include <string_view>

#include "armlint/grammar.hpp"

namespace armlint::machine {

enum class Node : NodeId {
    root,         // the top-level object
    parameters,   // "parameters": name -> time value
    time_value,   // a number, "#identity", "#param", ["compose", g, f] or ["+-", a, b]
    time_head,    // the first element of a time value array
    clips,        // "clips": name -> clip
    clip,         // "#identity", "#clip", "loc@clip", ["apply", ...], ["slerp", ...], ...
    clip_head,    // the first element of a clip array
    event,        // the event of trigger_positive
    states,       // "states": [ state, ... ]
    state,        // a state name
    transitions,  // "transitions": from-state -> target(s)
    targets,      // a state name or an array of them
    target,       // one target state name
    start_state,  // "start_state": a state name
    ignored,      // an unknown key's value: never bound by Forge
};

constexpr NodeId id(Node node) {
    return static_cast<NodeId>(node);
}
constexpr Node node_of(NodeId id) {
    return static_cast<Node>(id);
}

// The indices of the tagged forms in the table (NodeSpec::forms of clip and time_value).
enum class ClipForm : int { apply, slerp, trigger_positive };
enum class TimeForm : int { compose, arithmetic };

const Grammar& grammar();

// The top-level keys an ASM has, all required. A file with any of the first four and no `joints`
// is an ASM (`clips` is an armature's too).
inline constexpr std::array<std::string_view, 5> kRootKeys = {"parameters", "states", "transitions",
                                                              "start_state", "clips"};

// [+\-*/mMrRfF]+: the operator characters of an arithmetic time value.
bool is_operator_string(std::string_view text);

}  // namespace armlint::machine
