// The rules armlint knows. Their codes, names, severities and documentation live in one table
// (src/core/rules.cpp); everything that prints a rule (diagnostics, `armlint rules`, `explain`,
// SARIF, the README's rule list) reads that table.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace armlint {

enum class Severity : std::uint8_t { info, warning, error };
std::string_view severity_name(Severity s);
std::optional<Severity> severity_from_name(std::string_view name);

// Syntax rules describe the bytes; value rules the values Forge binds (a value that a later
// duplicate key discards is never bound, so only its syntax diagnostics stay); pack rules need
// other files too, and run on the facts of a whole pack (src/pack/).
enum class RuleKind : std::uint8_t { syntax, value, pack };

// Whether armlint can fix a rule's findings itself (`check --fix`), and how sure the fix is:
// safe fixes are applied by --fix, unsafe ones only with --unsafe-fixes as well.
enum class FixKind : std::uint8_t { none, safe, unsafe };
std::string_view fix_kind_name(FixKind kind);

enum class RuleId : std::uint16_t {
    // S: syntax and encoding
    not_json,
    comment,
    trailing_comma,
    invalid_utf8,
    empty_document,
    comment_after_value,
    top_level_not_object,
    deep_nesting,
    non_standard_literal,
    byte_order_mark,
    asm_file,
    armature_outside_armatures,
    lenient_syntax,
    // K: keys and value kinds, at every level
    duplicate_key,
    unknown_key,
    missing_key,
    null_value,
    wrong_kind,
    pair_array_map,
    duplicate_pair_key,
    number_as_string,
    invalid_number,
    // J: joints and weights
    invalid_element_index,
    colliding_element_index,
    unusual_element_index,
    empty_weights,
    extra_weights,
    non_finite_weight,
    weight_out_of_range,
    zero_weight,
    undeclared_joint,
    unused_joint,
    empty_joint,
    // C: clips
    missing_loop,
    loop_as_string,
    empty_clip,
    non_looping_events_hang,
    // V: variable clips (one entry of a joint's list)
    unknown_variable,
    type_not_uniform,
    unknown_interpolation,
    empty_samples,
    non_finite_sample,
    sample_out_of_range,
    duplicate_variable,
    single_sample_linear,
    angle_without_axis,
    axis_without_angle,
    missing_type,
    // E: events
    invalid_event_time,
    non_finite_event_time,
    event_time_out_of_range,
    unusual_event_time,
    duplicate_event_time,
    event_not_string,
    unknown_special_event,
    // M: the files around an armature (models), checked across the pack
    missing_model,
    element_index_past_end,
    element_count_unknown,
    parent_cycle,
    unreadable_model,
    uppercase_path,
    // A: animation state machines (ASMs), and their references to models and armatures
    unknown_start_state,
    state_without_clip,
    transition_from_unknown_state,
    transition_to_unknown_state,
    invalid_clip,
    clip_without_at,
    invalid_time_value,
    missing_operator_argument,
    extra_operator_argument,
    undefined_clip,
    parameter_from_code,
    undefined_parameter,
    reference_cycle,
    unreachable_identity_name,
    model_clip_not_found,
    armature_without_clips,
    transition_event_target,
    event_never_fires,
};
inline constexpr std::size_t kRuleCount = static_cast<std::size_t>(RuleId::event_never_fires) + 1;

struct Rule {
    RuleId id;
    std::string_view code;  // stable: a letter and three digits
    std::string_view name;  // stable kebab-case name
    Severity severity;      // default severity
    RuleKind kind;
    std::string_view summary;      // one line
    std::string_view description;  // what it checks and why it matters
    std::string_view forge;        // what Forge 1.12.2 does with such a file
    std::string_view fix;          // how to fix it, in general
    std::string_view bad;          // a bad example (a JSON fragment)
    std::string_view good;         // the same fragment, fixed
    // Where the fragments go in kExampleArmature: they replace this text of it (its first
    // occurrence). A `...` in it stands for the text in between, which a `...` in a fragment
    // keeps. Empty: the fragments are whole files. See example_document().
    std::string_view example_target;
    FixKind fix_kind = FixKind::none;  // what `check --fix` can do about it
    // For a fixable rule: what the fix does, when it applies (explain prints it).
    std::string_view automatic_fix = {};
};

// The armature every rule's example is an edit of: no rule fires on it.
inline constexpr std::string_view kExampleArmature =
    R"({"joints": {"lid": {"0": [1.0]}}, "clips": {"open": {"loop": true, "joint_clips": {"lid": )"
    R"([{"variable": "axis_x", "type": "uniform", "interpolation": "nearest", "samples": [1]}, )"
    R"({"variable": "angle", "type": "uniform", "interpolation": "linear", "samples": [0, 90]}]}, )"
    R"("events": {"0.5": "opened"}}}})";

// The whole file a rule's example fragment (its `bad` or `good`) stands for, and where in it the
// fragment went: [begin, end) holds the edited text (the whole file for whole-file examples).
struct ExampleDocument {
    std::string text;
    std::size_t begin = 0;
    std::size_t end = 0;
};
ExampleDocument example_placed(const Rule& rule, std::string_view fragment);
std::string example_document(const Rule& rule, std::string_view fragment);

std::span<const Rule> all_rules();
const Rule& rule_info(RuleId id);
// Finds a rule by code (`A203`, case-insensitive) or name (`unknown-variable`).
const Rule* find_rule(std::string_view code_or_name);

}  // namespace armlint
