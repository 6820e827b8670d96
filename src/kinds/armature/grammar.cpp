// THE armature grammar table. Facts from ../shared/spec/armature-files.txt (with the scale_x/y/z
// typo fixed) and ../shared/forge-behaviour.md. The checker reads the structure, the bounds and
// the patterns; `armlint schema` reads everything, so each node's editor documentation, bounds
// and examples sit next to its structure and cannot drift from it.
#include "armlint/armature_grammar.hpp"

#include <algorithm>

#include "armlint/armature.hpp"
#include "armlint/java_numbers.hpp"

namespace armlint::armature {

namespace {

using enum Node;
using enum Presence;

constexpr NodeId operator+(Node n) {
    return id(n);
}

constexpr Field kRootFields[] = {
    {"joints",
     +joint_map,
     required,
     RuleId::missing_key,
     {},
     "Gson leaves `joints` null: baking the model throws NullPointerException, and Forge draws "
     "the missing model instead."},
    {"clips",
     +clip_map,
     required,
     RuleId::missing_key,
     {},
     "Gson leaves `clips` null: the first clip lookup (a state machine's `<model>@<clip>`) "
     "throws NullPointerException."},
    {"$schema", +schema_ref, optional},
};
constexpr Field kClipFields[] = {
    // Forge reads a missing `loop` as false; a missing `events` fails the clip's first use only
    // and then works as no events.
    {"loop", +loop, expected, RuleId::missing_loop, "false"},
    {"joint_clips",
     +joint_clip_map,
     required,
     RuleId::missing_key,
     {},
     "Gson leaves `joint_clips` null: the clip throws NullPointerException when it is first "
     "used, and on every later use."},
    {"events", +event_map, required, RuleId::missing_key, "{}",
     "Gson leaves `events` null: the clip's first use throws NullPointerException; the retry "
     "works, with no events."},
};
constexpr Field kTrackFields[] = {
    {"variable",
     +variable,
     required,
     RuleId::missing_key,
     {},
     "Gson leaves `variable` null: the clip's initialisation throws NullPointerException "
     "(EnumSet.add(null)), and the whole clip fails on every use."},
    {"type", +type, expected, RuleId::missing_type, "\"uniform\""},  // Forge never reads it
    {"interpolation",
     +interpolation,
     required,
     RuleId::missing_key,
     {},
     "Gson leaves `interpolation` null: every evaluation of this joint clip throws "
     "NullPointerException."},
    {"samples",
     +samples,
     required,
     RuleId::missing_key,
     {},
     "Gson leaves `samples` null: every evaluation of this joint clip throws "
     "NullPointerException."},
};

// ^(0|[1-9][0-9]*)$
bool plain_element_index(std::string_view s) {
    if (s.empty() || !std::all_of(s.begin(), s.end(), is_digit)) return false;
    return s == "0" || s[0] != '0';
}
constexpr TextPattern kElementIndexKey = {
    "^(0|[1-9][0-9]*)$", plain_element_index,
    "Write the element index as a plain integer such as \"0\" or \"12\": no sign, no leading "
    "zero, no decimals."};

// ^(0(\.[0-9]+)?|1(\.0+)?)$: the plain decimals from 0 to 1. Every one of them is a float in
// [0, 1], so a time the checker finds out of range (E503) never matches either.
bool plain_event_time(std::string_view s) {
    auto digits_from = [&](std::size_t i, bool zeros_only) {
        if (i >= s.size()) return false;
        for (; i < s.size(); ++i) {
            if (!is_digit(s[i]) || (zeros_only && s[i] != '0')) return false;
        }
        return true;
    };
    if (s == "0" || s == "1") return true;
    if (s.size() < 3 || s[1] != '.') return false;
    if (s[0] == '0') return digits_from(2, false);
    return s[0] == '1' && digits_from(2, true);
}
constexpr TextPattern kEventTimeKey = {
    "^(0(\\.[0-9]+)?|1(\\.0+)?)$", plain_event_time,
    "Write the event time as a plain decimal from 0 to 1, such as \"0.5\"."};

// ^($|[^!]|!transition:): the texts the state machine hands to the mod, or its one special event.
bool ordinary_or_transition(std::string_view s) {
    return s.empty() || s[0] != '!' || s.starts_with("!transition:");
}
constexpr TextPattern kEventText = {
    "^($|[^!]|!transition:)", ordinary_or_transition,
    "Forge's only special event is \"!transition:<state>\"; other texts must not start with "
    "\"!\"."};
constexpr std::string_view kTypeValues[] = {"uniform"};

// One line per value, in the order of kVariableNames / kInterpolationNames / kTypeValues.
constexpr std::string_view kVariableDocs[] = {
    "Translation along X, in blocks (1/16 is one pixel).",
    "Translation along Y, in blocks (1/16 is one pixel).",
    "Translation along Z, in blocks (1/16 is one pixel).",
    "Scale on all three axes (1 is unchanged); a later scale_x/y/z overrides its axis.",
    "Scale along X (1 is unchanged), about the origin.",
    "Scale along Y (1 is unchanged), about the origin.",
    "Scale along Z (1 is unchanged), about the origin.",
    "X component of the rotation axis; Forge normalises (axis_x, axis_y, axis_z).",
    "Y component of the rotation axis; Forge normalises (axis_x, axis_y, axis_z).",
    "Z component of the rotation axis; Forge normalises (axis_x, axis_y, axis_z).",
    "Rotation about the axis, in degrees; ignored without an axis variable.",
    "X of the pivot for rotation and scale, in blocks (default 0.5, the block centre).",
    "Y of the pivot for rotation and scale, in blocks (default 0.5, the block centre).",
    "Z of the pivot for rotation and scale, in blocks (default 0.5, the block centre).",
};
static_assert(std::size(kVariableDocs) == kVariableCount);
constexpr std::string_view kInterpolationDocs[] = {
    "Steps: each sample holds until halfway to the next. The usual choice for a constant.",
    "Straight lines between samples; angles take the shortest way round. Needs two samples "
    "unless the clip loops.",
};
static_assert(std::size(kInterpolationDocs) == std::size(kInterpolationNames));
constexpr std::string_view kTypeDocs[] = {
    "The only documented type: the samples are spaced evenly over the clip.",
};
static_assert(std::size(kTypeDocs) == std::size(kTypeValues));

// The weights whose float is above 0 and at most 1: up to 2^-150 rounds to 0.0f and 1 + 2^-24
// still rounds to 1.0f (both ties go to the even neighbour).
constexpr NumberRange kWeightRange = {0x1p-150, true, 0x1.000001p+0, false};
// Any number that stays finite as a float.
constexpr NumberRange kFloatRange = {-kFloatOverflow, true, kFloatOverflow, true};

constexpr Snippet kArmatureSnippets[] = {
    {"New armature", "An armature with one joint and one looping clip.",
     R"({"joints": {"${1:joint}": {"${2:0}": [1.0]}}, "clips": {"${3:clip}": {"loop": true,
        "joint_clips": {"${1:joint}": []}, "events": {}}}})"},
};
constexpr Snippet kJointSnippets[] = {
    {"New joint", "A joint that fully moves one model element.", R"({"${1:0}": ["^${2:1.0}"]})"},
};
constexpr Snippet kClipSnippets[] = {
    {"New clip", "A clip animating one joint, without events.",
     R"({"loop": "^${1|true,false|}", "joint_clips": {"${2:joint}": []}, "events": {}})"},
};
constexpr Snippet kTrackSnippets[] = {
    {"New variable clip", "One animated variable with two samples.",
     R"({"variable": "${1:angle}", "type": "uniform", "interpolation": "${2|linear,nearest|}",
        "samples": ["^${3:0}", "^${4:90}"]})"},
};

constexpr NodeSpec kNodes[] = {
    {.node = +root,
     .shape = Shape::object,
     .label = "armature",
     .description = "An armature file: joints and clips.",
     .fields = kRootFields,
     .duplicates = DuplicateKeys::bind_each,
     .markdown = "A Forge 1.12.2 **armature file** (`assets/<modid>/armatures/<model>.json`): "
                 "the `joints` of a model and the `clips` that animate them. Forge reads it "
                 "with Gson when the model of the same name loads, and ignores unknown keys.",
     .snippets = kArmatureSnippets},
    {.node = +schema_ref,
     .shape = Shape::any,
     .label = "$schema",
     .description = "The JSON Schema editors use for this file; Forge ignores it.",
     .markdown = "Tells editors which schema describes the file. Gson never reads it, and "
                 "armlint accepts it without a warning.",
     .examples_json = R"(["https://armlint.dev/schemas/armature.schema.json"])"},
    {.node = +joint_map,
     .shape = Shape::map,
     .label = "joints map",
     .description = "The joints: joint name -> the model elements it moves.",
     .element = +joint,
     .key_description = "A joint name; `joint_clips` refers to the joint by it.",
     .parsed_as_tree = true,
     .null_note = "Same as a missing `joints`: NullPointerException when the model is baked.",
     .markdown = "Each **joint** is a group of model elements that move together; `joint_clips` "
                 "animate joints by name. Without `joints` Forge throws NullPointerException "
                 "when it bakes the model. Gson also reads `[[name, joint], ...]` pairs; "
                 "armlint warns about that form (K106) and this schema rejects it.",
     .examples_json = R"([{"lid": {"0": [1.0]}}])"},
    {.node = +joint,
     .shape = Shape::map,
     .label = "joint",
     .description = "Model element index (0-based, as a string) -> weight array.",
     .element = +weights,
     .key_description = "A model element index, as a string of digits (\"0\", \"12\").",
     .key_pattern = &kElementIndexKey,
     .markdown = "The model elements this joint moves. Each key is the 0-based index of an "
                 "element in the model's `elements`, as a string. Forge reads it with "
                 "Integer.parseInt when it bakes the model: a key that is not an integer, or "
                 "two keys naming one element (`\"1\"` and `\"01\"`), make the model fail to "
                 "bake and Forge draws the missing model instead.",
     .examples_json = R"([{"0": [1.0]}, {"0": [1.0], "1": [0.5]}])",
     .snippets = kJointSnippets},
    {.node = +weights,
     .shape = Shape::list,
     .label = "weight array",
     .description = "Exactly one weight (0-1): how much the joint contributes to the element.",
     .element = +weight,
     .min_items = 1,
     .max_items = 1,
     .markdown = "`[weight]`, one number. Forge only reads the first: an empty array throws "
                 "ArrayIndexOutOfBoundsException as soon as the joint moves, and further weights "
                 "are ignored.",
     .default_json = "[1.0]",
     .examples_json = "[[1.0], [0.5]]"},
    {.node = +weight,
     .shape = Shape::number,
     .label = "weight",
     .description = "How much this joint contributes to the element (0-1).",
     .range = kWeightRange,
     .too_big = RuleId::non_finite_weight,
     .null_note = "Gson cannot store null in a float array: IllegalArgumentException, the model "
                  "fails to load.",
     .markdown = "When several joints move one element, Forge averages their transforms "
                 "weighted by this number (joints at rest do not count). Use `1.0` unless the "
                 "element is shared. A weight of 0 or less leaves the element untransformed. "
                 "Forge stores it as a float, so the bounds are exactly where that float "
                 "becomes 0 and where it exceeds 1.",
     .default_json = "1.0",
     .examples_json = "[1.0, 0.5, 0.25]"},
    {.node = +clip_map,
     .shape = Shape::map,
     .label = "clips map",
     .description = "The clips: clip name -> clip.",
     .element = +clip,
     .key_description = "A clip name; a state machine plays the clip as `<model>@<name>`.",
     .parsed_as_tree = true,
     .null_note = "Same as a missing `clips`: NullPointerException when a clip is looked up.",
     .markdown = "The named animations of the model; an animation state machine plays a clip "
                 "as `<model>@<clip name>`. Without `clips` Forge throws NullPointerException "
                 "when a clip is looked up. Gson also reads `[[name, clip], ...]` pairs; armlint "
                 "warns about that form (K106) and this schema rejects it."},
    {.node = +clip,
     .shape = Shape::object,
     .label = "clip",
     .description = "A clip: whether it loops, what it animates, its events.",
     .fields = kClipFields,
     .markdown = "One animation: how `joint_clips` move joints as the clip's time goes from 0 to "
                 "1, and which `events` fire on the way. Forge builds the clip when it is first "
                 "used; if that fails (an unknown or repeated variable, no `joint_clips`) the "
                 "clip fails on every later use too.",
     .snippets = kClipSnippets},
    {.node = +loop,
     .shape = Shape::boolean,
     .label = "loop",
     .description = "Whether the clip wraps around past 1 (true) or clamps (false).",
     .markdown = "`true`: the clip repeats and its last sample blends back into the first. "
                 "`false`: it plays once (Forge still wraps the time at 1, so t = 1 shows the "
                 "first sample again). Forge treats a missing or null `loop` as `false`; armlint "
                 "warns about it (C301), so this schema requires the key. A non-looping clip "
                 "with two or more events hangs the game when one fires (C304).",
     .default_json = "false",
     .examples_json = "[true, false]"},
    {.node = +joint_clip_map,
     .shape = Shape::map,
     .label = "joint_clips map",
     .description = "Joint name -> the list of variable clips animating that joint.",
     .element = +track_list,
     .key_description = "A joint name; `joint_clips` refers to the joint by it.",
     .null_note = "Same as a missing `joint_clips`: NullPointerException on every use of the clip.",
     .markdown = "Each key names a joint of `joints` (armlint reports a name `joints` does not "
                 "declare: Forge evaluates it but never draws it). Without `joint_clips` the "
                 "clip throws NullPointerException on every use."},
    {.node = +track_list,
     .shape = Shape::list,
     .label = "variable clip list",
     .description = "The variable clips of one joint.",
     .element = +track,
     .markdown = "One entry per animated variable; later entries overwrite earlier ones axis by "
                 "axis (`scale`, then `scale_x`). The same `variable` twice makes the clip fail "
                 "at its first use (IllegalArgumentException). An `angle` needs an axis "
                 "variable, or Forge ignores it."},
    {.node = +track,
     .shape = Shape::object,
     .label = "variable clip",
     .description = "One animated variable of a joint.",
     .fields = kTrackFields,
     .markdown = "Which `variable` of the joint this entry animates and how its `samples` "
                 "become a value at each time. Forge's transform is translate(offset), then "
                 "rotate(axis, angle), then scale, about the pivot `origin`.",
     .snippets = kTrackSnippets},
    {.node = +variable,
     .shape = Shape::enumeration,
     .label = "variable",
     .description = "The variable this clip animates.",
     .values = kVariableNames,
     .null_note = "The variable is null: NullPointerException when the clip is first used.",
     .markdown = "One of the 14 names, exactly as written here (case-sensitive). Gson turns "
                 "any other name into null, and the whole clip then throws "
                 "NullPointerException when it is first used.",
     .value_docs = kVariableDocs},
    {.node = +type,
     .shape = Shape::enumeration,
     .label = "type",
     .description = "Ignored by Forge, but must be \"uniform\".",
     .values = kTypeValues,
     .markdown = "The documentation says it must be `\"uniform\"`. Forge 1.12.2 never reads it.",
     .value_docs = kTypeDocs,
     .default_json = "\"uniform\""},
    {.node = +interpolation,
     .shape = Shape::enumeration,
     .label = "interpolation",
     .description = "How samples become a continuous value: linear or nearest.",
     .values = kInterpolationNames,
     .null_note = "NullPointerException on every evaluation of this variable.",
     .markdown = "`linear` or `nearest`, exactly. Gson turns any other value into null, and "
                 "every evaluation of this variable then throws NullPointerException.",
     .value_docs = kInterpolationDocs},
    {.node = +samples,
     .shape = Shape::list,
     .label = "samples",
     .description = "The keyframe values, evenly spaced over the clip.",
     .element = +sample,
     .min_items = 1,
     .null_note = "NullPointerException on every evaluation of this variable.",
     .markdown = "n samples divide the clip into n steps if it loops (the last blends back "
                 "into the first) and n - 1 if not. An empty array throws "
                 "ArrayIndexOutOfBoundsException on every evaluation; a single `linear` sample "
                 "in a clip that does not loop throws it too.",
     .examples_json = "[[0, 1], [0, 45, 90], [1]]"},
    {.node = +sample,
     .shape = Shape::number,
     .label = "sample",
     .description = "A keyframe value.",
     .range = kFloatRange,
     .too_big = RuleId::sample_out_of_range,
     .null_note = "Gson cannot store null in a float array: IllegalArgumentException, the model "
                  "fails to load.",
     .markdown = "In blocks for `offset_*` and `origin_*`, a factor for `scale*`, an axis "
                 "component for `axis_*`, degrees for `angle`. Forge stores it as a float: a "
                 "number beyond float range becomes infinite and the whole transform NaN.",
     .examples_json = "[0, 0.5, 90]"},
    {.node = +event_map,
     .shape = Shape::map,
     .label = "events map",
     .description = "Event time (a number as a string) -> event text.",
     .element = +event_text,
     .key_description = "The event time, from 0 to 1, as a plain decimal (\"0\", \"0.5\").",
     .key_pattern = &kEventTimeKey,
     .key_range = NumberRange{0, false, 1, false},
     .null_note = "Same as missing `events`: NullPointerException on the clip's first use.",
     .markdown = "Events the clip fires: when its time passes a key, the animation state "
                 "machine receives the text. Forge parses the keys with Float.parseFloat when "
                 "the clip is first used. Without `events` that first use throws "
                 "NullPointerException. A clip that does not loop and has two or more events "
                 "hangs the game when one fires.",
     .examples_json = R"([{}, {"0.5": "lid_opened"}])"},
    {.node = +event_text,
     .shape = Shape::text,
     .label = "event text",
     .description = "The text of the event, handed to the state machine.",
     .pattern = &kEventText,
     .markdown = "Any text: the animation state machine passes it to the mod's event handler. "
                 "A text starting with `!` is special: `!transition:<state>` switches the "
                 "state machine to that state, and any other `!` text is dropped as an unknown "
                 "special event.",
     .examples_json = R"(["lid_opened", "!transition:closed"])"},
    {.node = +ignored,
     .shape = Shape::any,
     .label = "unknown value",
     .description = "A value Forge never reads."},
};

static_assert(std::size(kNodes) == id(ignored) + 1, "every Node needs exactly one table entry");
static_assert(in_node_order(kNodes), "the table is indexed by Node");

constexpr Grammar kGrammar = {
    .kind = "armature",
    .nodes = kNodes,
    .root = +root,
    .ignored = +ignored,
    .null_note =
        "Guava's immutable collections reject null: NullPointerException, the model "
        "fails to load.",
};

}  // namespace

const Grammar& grammar() {
    return kGrammar;
}

}  // namespace armlint::armature
