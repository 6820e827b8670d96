// The types every file kind's grammar table is written in. A Grammar says which keys each level
// has, the kind of each value, whether it is required, its bounds and patterns, and the
// documentation editors show. The generic walker (src/json/) checks a file against it and reads
// the bounds from it; `armlint schema` turns it into a JSON Schema. So the schema and the
// checker cannot disagree: both read the same entries.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string_view>

#include "armlint/rules.hpp"

namespace armlint {

// Rule S008's default limit (--max-depth): Gson builds the values under `joints` and `clips`
// recursively, and 300 levels are known to load, 100000 to overflow Forge's stack.
inline constexpr std::size_t kDefaultMaxDepth = 1000;

// A place a value can appear in a file of some kind: an index into its Grammar's nodes. Each
// kind names its nodes with an enum of this underlying type (armature::Node, ...).
using NodeId = std::uint16_t;

enum class Shape : std::uint8_t {
    object,       // fixed keys (Field list)
    map,          // free keys -> `element` (Gson also accepts an array of [key, value] pairs)
    list,         // array of `element`
    number,       // a float (Forge also accepts a numeric string)
    boolean,      // true/false (Forge also accepts a string, via Boolean.parseBoolean)
    enumeration,  // a string from `values`
    text,         // any string
    tagged,       // an array whose first element, a string, picks one of `forms`; or a scalar
    any,          // anything (not read)
};

enum class Presence : std::uint8_t {
    required,  // missing is an error (Forge fails or the documentation says must)
    expected,  // missing is a warning (Forge has a default, the documentation lists the key)
    optional,  // may be left out
};

// What Forge does when a key appears twice in one object or map.
enum class DuplicateKeys : std::uint8_t {
    last_wins,  // the JSON is read into a tree first: earlier values are never bound
    bind_each,  // fields are bound as they stream in: an invalid earlier copy still fails
    merged,     // a multimap: every copy counts
};

struct Field {
    std::string_view key;
    NodeId value;
    Presence presence;
    RuleId when_missing = RuleId::missing_key;  // for required and expected fields
    // The value `check --fix` adds when the field is missing: only where the file means the
    // same with it (what Forge reads for a missing one) or has one evident meaning. Empty: none.
    std::string_view added_when_missing = {};
    // What Forge does when this field is missing: the note of its diagnostic (the rule's note
    // covers every field). Empty: the rule's note.
    std::string_view forge_when_missing = {};
};

// The numbers a number node takes without an error or a warning. Forge casts every number to a
// float, so the bounds are the exact doubles where the float changes (see kFloatOverflow).
struct NumberRange {
    double minimum;
    bool minimum_exclusive;
    double maximum;
    bool maximum_exclusive;

    constexpr bool contains(double value) const {
        const bool above = minimum_exclusive ? value > minimum : value >= minimum;
        const bool below = maximum_exclusive ? value < maximum : value <= maximum;
        return above && below;
    }
};

// A set of strings written twice in one place: as an ECMA-262 regex for the JSON Schema and as
// the function armlint calls. A test checks that both accept the same strings.
struct TextPattern {
    std::string_view regex;
    bool (*matches)(std::string_view text);
    std::string_view message;  // what to write instead, for editors and help lines
};

// A value editors can insert (a JSON Schema `defaultSnippets` entry). `body` is JSON text whose
// strings may hold editor snippet placeholders (${1:name}); a string starting with `^` is
// inserted without its quotes, which is how a placeholder stands for a number or a boolean.
struct Snippet {
    std::string_view label;
    std::string_view description;
    std::string_view body;
};

// One form of a tagged array, `["head", argument, ...]` (an ASM clip or time value). The head
// is matched exactly (case-sensitive), or by `head_pattern` when set; the arguments are the nodes
// listed, exactly that many, or one `each_argument` per character of the head.
struct TaggedForm {
    std::string_view head;                   // the exact head, or a name for the pattern form
    std::span<const NodeId> arguments = {};  // fixed arity: one node per argument
    const TextPattern* head_pattern =
        nullptr;               // heads this matches take one argument per character
    NodeId each_argument = 0;  // the node of each such argument
    std::string_view description = {};
};

inline constexpr std::uint32_t kUnbounded = std::numeric_limits<std::uint32_t>::max();

struct NodeSpec {
    NodeId node;
    Shape shape;
    std::string_view label;                         // how messages name it: "clip", "weight array"
    std::string_view description = {};              // one sentence, for the schema and `explain`
    std::span<const Field> fields = {};             // object
    NodeId element = 0;                             // map value / list element
    std::span<const std::string_view> values = {};  // enumeration
    std::uint32_t min_items = 0;                    // list: fewer is reported by the kind
    std::uint32_t max_items = kUnbounded;           // list: more is reported by the kind
    std::optional<NumberRange> range = {};          // number: outside is reported by the kind
    // number: the rule for a literal too big even for a double (RapidJSON stops reading there)
    RuleId too_big = RuleId::not_json;
    const TextPattern* pattern = nullptr;                 // text: what is written without a warning
    std::string_view key_description = {};                // map: what its keys are
    const TextPattern* key_pattern = nullptr;             // map: keys written without a problem
    std::optional<NumberRange> key_range = {};            // map: keys that are numbers, their range
    DuplicateKeys duplicates = DuplicateKeys::last_wins;  // object and map
    // tagged: its forms, and the node of the head (the first element, a string). A scalar in a
    // tagged node's place (a string or a number) is the kind's to read.
    std::span<const TaggedForm> forms = {};
    // list: a lone scalar in its place counts as a list of that one element (Forge's
    // transitions take "b" or ["b", "c"]).
    bool single_as_list = false;
    // Gson 2.8.0 builds this value as a tree, recursively: very deep nesting below it overflows
    // the stack (rule S008). Values bound by streaming are skipped without recursion.
    bool parsed_as_tree = false;
    std::string_view null_note = {};  // what Forge does with a null here (K104)
    // false: a value read only for pictures (a block model's element geometry). The walker says
    // nothing about it (another JSON kind, a null, a number in a string) and hands the kind only
    // values of the node's own JSON kind, as Minecraft's JsonUtils getters take them: a model's
    // findings stay what the pack needs of it (kinds/model/check.cpp).
    bool judged = true;
    // ---- documentation and editor support (the JSON Schema); the checker does not read these.
    std::string_view markdown = {};  // what it does and what Forge does with it (Markdown)
    std::span<const std::string_view> value_docs = {};  // one per entry of `values`
    std::string_view default_json = {};   // JSON text of the value editors propose first
    std::string_view examples_json = {};  // JSON text: an array of example values
    std::span<const Snippet> snippets = {};
};

// One file kind's grammar: its nodes, indexed by NodeId, in the kind's enum order.
struct Grammar {
    std::string_view kind;  // "armature", "block model", ...
    std::span<const NodeSpec> nodes;
    NodeId root;
    NodeId ignored;                   // the node of a value nobody reads (an unknown key's value)
    std::string_view null_note = {};  // what Forge does with a null where no node says

    const NodeSpec& node(NodeId id) const { return nodes[id]; }
    // The field `key` of an object node, or nullptr when Forge does not know the key.
    const Field* find_field(NodeId object, std::string_view key) const;
    // The index in the object's fields of the field holding `value`, or -1.
    int field_index(NodeId object, NodeId value) const;
    // The key of the object's field holding `value` (the grammar spells every key once):
    // pointers are built from it, never from a literal.
    std::string_view key_of(NodeId object, NodeId value) const;
    // The form of a tagged node whose head is `head`, or -1.
    int find_form(NodeId tagged, std::string_view head) const;
};

// Grammar tables are indexed by NodeId: entry i describes node i.
template <std::size_t N>
constexpr bool in_node_order(const NodeSpec (&nodes)[N]) {
    for (std::size_t i = 0; i < N; ++i) {
        if (nodes[i].node != i) return false;
    }
    return true;
}

// Keys of fixed objects that start with this are comments: no grammar has such a key, Forge
// ignores them like every unknown key, and armlint does not warn about them (S002's advice).
inline constexpr std::string_view kCommentKeyPrefix = "_";

}  // namespace armlint
