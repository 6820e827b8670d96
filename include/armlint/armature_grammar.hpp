// THE grammar of an armature file, as the Forge documentation defines it (the table itself is in
// src/kinds/armature/grammar.cpp). The checker walks armature files with it and reads its bounds
// and patterns; `armlint schema` writes it out as schemas/armature.schema.json.
#pragma once

#include <array>
#include <string_view>

#include "armlint/grammar.hpp"

namespace armlint::armature {

// Every place a value can appear in an armature file.
enum class Node : NodeId {
    root,            // the top-level object
    schema_ref,      // "$schema": editors' schema link, never read (any value)
    joint_map,       // "joints": joint name -> joint
    joint,           // element index -> weights
    weights,         // [ weight ]
    weight,          // a float
    clip_map,        // "clips": clip name -> clip
    clip,            // { loop, joint_clips, events }
    loop,            // a boolean
    joint_clip_map,  // "joint_clips": joint name -> track list
    track_list,      // [ track, ... ]: the variable clips of one joint
    track,           // { variable, type, interpolation, samples }
    variable,        // one of the 14 variable names
    type,            // "uniform"
    interpolation,   // "linear" | "nearest"
    samples,         // [ float, ... ]
    sample,          // a float
    event_map,       // "events": event time -> event text
    event_text,      // a string
    ignored,         // an unknown key's value: never bound by Forge
};

constexpr NodeId id(Node node) {
    return static_cast<NodeId>(node);
}
constexpr Node node_of(NodeId id) {
    return static_cast<Node>(id);
}

const Grammar& grammar();
inline const NodeSpec& spec(Node node) {
    return grammar().node(id(node));
}

// The top-level keys that only an animation state machine has. A file with one of them and no
// `joints` is an ASM kept under armatures/ (rule S011).
inline constexpr std::array<std::string_view, 4> kAsmRootKeys = {"parameters", "states",
                                                                 "transitions", "start_state"};

}  // namespace armlint::armature
