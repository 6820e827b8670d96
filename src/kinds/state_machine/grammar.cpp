// THE animation state machine grammar table. Facts from ../shared/asm-behaviour.md §2 and §3:
// Gson binds the five top-level keys by reflection (each copy of a duplicate key in order), the
// `parameters` and `clips` maps keep the last copy of a key, `transitions` is a multimap, and
// clips and time values are arrays tagged by their first element, with exact element counts.
#include "kinds/state_machine/grammar.hpp"

#include <algorithm>

namespace armlint::machine {

namespace {

using enum Node;
using enum Presence;

constexpr NodeId operator+(Node n) {
    return id(n);
}

constexpr Field kRootFields[] = {
    {"parameters",
     +parameters,
     required,
     RuleId::missing_key,
     {},
     "Forge logs `Animation State Machine should contain \"parameters\" key.` and uses its "
     "fallback "
     "machine (one state, `missingno`): nothing is animated, and the mod's first transition "
     "throws IllegalStateException."},
    {"clips",
     +clips,
     required,
     RuleId::missing_key,
     {},
     "Forge logs `Animation State Machine should contain \"clips\" key.` and uses its fallback "
     "machine (one state, `missingno`): nothing is animated, and the mod's first transition "
     "throws IllegalStateException."},
    {"states",
     +states,
     required,
     RuleId::missing_key,
     {},
     "Forge logs `Animation State Machine should contain \"states\" key.` and uses its fallback "
     "machine (one state, `missingno`): nothing is animated, and the mod's first transition "
     "throws IllegalStateException."},
    {"transitions",
     +transitions,
     required,
     RuleId::missing_key,
     {},
     "Forge logs `Animation State Machine should contain \"transitions\" key.` and uses its "
     "fallback "
     "machine (one state, `missingno`): nothing is animated, and the mod's first transition "
     "throws IllegalStateException."},
    {"start_state",
     +start_state,
     required,
     RuleId::missing_key,
     {},
     "Loading throws IllegalStateException `unknown state: null`, which Forge does not catch: "
     "it reaches the mod's code that loads the machine (usually a crash)."},
};

bool operators_only(std::string_view s) {
    return is_operator_string(s);
}
constexpr TextPattern kOperators = {
    "^[-+*/mMrRfF]+$", operators_only,
    "An arithmetic time value starts with one or more of the characters + - * / m M r R f F."};

constexpr NodeId kApplyArguments[] = {+clip, +time_value};
constexpr NodeId kSlerpArguments[] = {+clip, +clip, +time_value, +time_value};
constexpr NodeId kTriggerArguments[] = {+clip, +time_value, +event};
// In the order of ClipForm.
constexpr TaggedForm kClipForms[] = {
    {.head = "apply",
     .arguments = kApplyArguments,
     .description = "[\"apply\", clip, time]: the clip sampled at time(t)."},
    {.head = "slerp",
     .arguments = kSlerpArguments,
     .description = "[\"slerp\", from, to, input, progress]: both clips sampled at input(t), "
                    "blended by progress(t) clamped to [0, 1]."},
    {.head = "trigger_positive",
     .arguments = kTriggerArguments,
     .description = "[\"trigger_positive\", clip, time, event]: the clip unchanged, and the "
                    "event when time crosses 0 upwards."},
};

constexpr NodeId kComposeArguments[] = {+time_value, +time_value};
// In the order of TimeForm.
constexpr TaggedForm kTimeForms[] = {
    {.head = "compose",
     .arguments = kComposeArguments,
     .description = "[\"compose\", g, f]: g(f(t))."},
    {.head = "arithmetic",
     .head_pattern = &kOperators,
     .each_argument = +time_value,
     .description = "[\"+-\", a, b]: t, then each operator character with its argument."},
};

constexpr NodeSpec kNodes[] = {
    {.node = +root,
     .shape = Shape::object,
     .label = "animation state machine",
     .description = "An animation state machine: parameters, clips, states and transitions.",
     .fields = kRootFields,
     .duplicates = DuplicateKeys::bind_each},
    {.node = +parameters,
     .shape = Shape::map,
     .label = "parameters",
     .description = "Named time values the clips refer to as \"#name\".",
     .element = +time_value,
     .key_description = "a parameter name",
     .parsed_as_tree = true,  // the time value reader recurses
     .null_note = "Forge stops loading the file (\"Animation State Machine should contain "
                  "\"parameters\" key\"): the block is not animated."},
    {.node = +time_value,
     .shape = Shape::tagged,
     .label = "time value",
     .description = "A function of the time: a number, \"#identity\", \"#parameter\", "
                    "[\"compose\", g, f] or an arithmetic array such as [\"/\", 2].",
     .element = +time_head,
     .forms = kTimeForms,
     .null_note = "Gson's time value reader rejects null: Forge logs the file as broken and "
                  "uses an empty state machine."},
    {.node = +time_head,
     .shape = Shape::text,
     .label = "time value form",
     .description = "\"compose\" or operator characters."},
    {.node = +clips,
     .shape = Shape::map,
     .label = "clips",
     .description = "Named clips: the states' animations and their parts.",
     .element = +clip,
     .key_description = "a clip name",
     .parsed_as_tree = true,  // the clip reader recurses
     .null_note = "Forge stops loading the file (\"Animation State Machine should contain "
                  "\"clips\" key\"): the block is not animated."},
    {.node = +clip,
     .shape = Shape::tagged,
     .label = "clip",
     .description = "\"#identity\", \"#clip\", \"<model>@<clip>\", or an \"apply\", \"slerp\" "
                    "or \"trigger_positive\" array.",
     .element = +clip_head,
     .forms = kClipForms,
     .null_note = "Gson's clip reader rejects null: Forge logs the file as broken and uses an "
                  "empty state machine."},
    {.node = +clip_head,
     .shape = Shape::text,
     .label = "clip form",
     .description = "\"apply\", \"slerp\" or \"trigger_positive\"."},
    {.node = +event,
     .shape = Shape::text,
     .label = "trigger event",
     .description = "The event text trigger_positive emits."},
    {.node = +states,
     .shape = Shape::list,
     .label = "states",
     .description = "The state names; each needs a clip of the same name.",
     .element = +state,
     .null_note = "Forge stops loading the file (\"Animation State Machine should contain "
                  "\"states\" key\"): the block is not animated."},
    {.node = +state,
     .shape = Shape::text,
     .label = "state name",
     .description = "A state; the clip of this name is what it plays.",
     .null_note = "Guava's immutable set rejects null: NullPointerException out of the load, to "
                  "the mod's code (usually a crash)."},
    {.node = +transitions,
     .shape = Shape::map,
     .label = "transitions",
     .description = "From each state, the states it may go to.",
     .element = +targets,
     .key_description = "a state name",
     .duplicates = DuplicateKeys::merged,
     .null_note = "Forge stops loading the file (\"Animation State Machine should contain "
                  "\"transitions\" key\"): the block is not animated."},
    {.node = +targets,
     .shape = Shape::list,
     .label = "transition targets",
     .description = "A state name, or an array of state names.",
     .element = +target,
     .single_as_list = true,
     .null_note = "Gson's transition reader rejects null: Forge logs the file as broken and "
                  "uses an empty state machine."},
    {.node = +target,
     .shape = Shape::text,
     .label = "transition target",
     .description = "A state this state may go to.",
     .null_note = "Guava's multimap rejects null: NullPointerException out of the load, to the "
                  "mod's code (usually a crash)."},
    {.node = +start_state,
     .shape = Shape::text,
     .label = "start state",
     .description = "The state the machine starts in.",
     .null_note = "IllegalStateException \"unknown state: null\" out of the load, to the mod's "
                  "code (usually a crash)."},
    {.node = +ignored,
     .shape = Shape::any,
     .label = "unread value",
     .description = "A value Forge does not read."},
};
static_assert(std::size(kNodes) == id(ignored) + 1, "every Node needs exactly one table entry");
static_assert(in_node_order(kNodes), "the table is indexed by Node");

constexpr Grammar kGrammar = {
    .kind = "animation state machine",
    .nodes = kNodes,
    .root = +root,
    .ignored = +ignored,
    .null_note =
        "Forge logs the file as broken (\"Exception loading Animation State Machine\") "
        "and uses an empty state machine: the block is not animated.",
};

}  // namespace

bool is_operator_string(std::string_view text) {
    constexpr std::string_view kOperatorCharacters = "+-*/mMrRfF";
    return !text.empty() && std::all_of(text.begin(), text.end(), [&](char c) {
        return kOperatorCharacters.find(c) != std::string_view::npos;
    });
}

const Grammar& grammar() {
    return kGrammar;
}

}  // namespace armlint::machine
