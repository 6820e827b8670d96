// THE grammar of an armature file, as the Forge documentation defines it: which keys each level
// has, the kind of each value and whether it is required. The checker walks files with this
// table and the JSON Schema test compares schemas/armature.schema.json against it.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

namespace armlint {

// Every place a value can appear in an armature file.
enum class Node : std::uint8_t {
    root,            // the top-level object
    schema_ref,      // "$schema": editors' schema link, ignored by Forge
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
inline constexpr int kNodeCount = static_cast<int>(Node::ignored) + 1;

enum class Shape : std::uint8_t {
    object,       // fixed keys (Field list)
    map,          // free keys -> `element` (Gson also accepts an array of [key, value] pairs)
    list,         // array of `element`
    number,       // a float (Forge also accepts a numeric string)
    boolean,      // true/false (Forge also accepts a string, via Boolean.parseBoolean)
    enumeration,  // a string from `values`
    text,         // any string
    any,          // anything (not read)
};

enum class Presence : std::uint8_t {
    required,  // missing is an error (Forge fails or the documentation says must)
    expected,  // missing is a warning (Forge has a default, the documentation lists the key)
    optional,  // may be left out
};

// What the keys of a map stand for.
enum class KeyKind : std::uint8_t { none, joint_name, clip_name, element_index, event_time };

struct Field {
    std::string_view key;
    Node value;
    Presence presence;
};

struct NodeSpec {
    Node node;
    Shape shape;
    std::string_view label;                         // how messages name it: "clip", "weight array"
    std::string_view description = {};              // one sentence, for the schema and `explain`
    std::span<const Field> fields = {};             // object
    Node element = Node::ignored;                   // map value / list element
    KeyKind key_kind = KeyKind::none;               // map
    std::span<const std::string_view> values = {};  // enumeration
};

const NodeSpec& node_spec(Node node);
std::span<const NodeSpec> all_node_specs();
// The field `key` of an object node, or nullptr when Forge does not know the key.
const Field* find_field(Node object, std::string_view key);

}  // namespace armlint
