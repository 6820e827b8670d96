// THE grammar of an armature file, as the Forge documentation defines it: which keys each level
// has, the kind of each value and whether it is required, with the documentation editors show
// for each of them. The checker walks files with this table; `armlint schema` turns it into
// schemas/armature.schema.json (src/schema.cpp), and a test keeps the committed file equal to it.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string_view>

namespace armlint {

// Every place a value can appear in an armature file.
enum class Node : std::uint8_t {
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

// The numbers a number node takes without an error or a warning. Forge casts every number to a
// float, so the bounds are the exact doubles where the float changes (see kFloatOverflow).
struct NumberRange {
    double minimum;
    bool minimum_exclusive;
    double maximum;
    bool maximum_exclusive;
};

// A value editors can insert (a JSON Schema `defaultSnippets` entry). `body` is JSON text whose
// strings may hold editor snippet placeholders (${1:name}); a string starting with `^` is
// inserted without its quotes, which is how a placeholder stands for a number or a boolean.
struct Snippet {
    std::string_view label;
    std::string_view description;
    std::string_view body;
};

inline constexpr std::uint32_t kUnbounded = std::numeric_limits<std::uint32_t>::max();

struct NodeSpec {
    Node node;
    Shape shape;
    std::string_view label;                         // how messages name it: "clip", "weight array"
    std::string_view description = {};              // one sentence, for the schema and `explain`
    std::span<const Field> fields = {};             // object
    Node element = Node::ignored;                   // map value / list element
    KeyKind key_kind = KeyKind::none;               // map
    std::span<const std::string_view> values = {};  // enumeration
    // ---- documentation and editor support (the JSON Schema); the checker does not read these.
    std::string_view markdown = {};  // what it does and what Forge does with it (Markdown)
    std::span<const std::string_view> value_docs = {};  // one per entry of `values`
    std::uint32_t min_items = 0;                        // list: fewer is an error
    std::uint32_t max_items = kUnbounded;               // list: more is a warning
    std::optional<NumberRange> range = {};              // number: outside is an error or warning
    // text: an ECMA-262 regex that every string armlint accepts without a warning matches.
    std::string_view pattern = {};
    std::string_view pattern_message = {};  // text: what to write instead
    std::string_view default_json = {};     // JSON text of the value editors propose first
    std::string_view examples_json = {};    // JSON text: an array of example values
    std::span<const Snippet> snippets = {};
};

// What armlint accepts as the keys of a map of the given KeyKind.
struct KeySpec {
    KeyKind kind;
    std::string_view description;
    // An ECMA-262 regex that every key armlint accepts without an error or a warning matches
    // (a few keys that match are still reported: an element index beyond int range).
    std::string_view pattern = {};
    std::string_view pattern_message = {};  // what to write instead
};

// The top-level keys that only an animation state machine has. A file with one of them and no
// `joints` is an ASM kept under armatures/ (rule S011): not checked as an armature, by the
// walker or by the schema.
inline constexpr std::array<std::string_view, 4> kAsmRootKeys = {"parameters", "states",
                                                                 "transitions", "start_state"};

const NodeSpec& node_spec(Node node);
std::span<const NodeSpec> all_node_specs();
const KeySpec& key_spec(KeyKind kind);
// The field `key` of an object node, or nullptr when Forge does not know the key.
const Field* find_field(Node object, std::string_view key);

}  // namespace armlint
