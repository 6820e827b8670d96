// Values: which check a scalar goes to, what a wrong kind or a null means at each place, and
// which checks run when a container of the grammar opens or closes.
#include <fmt/format.h>

#include "armlint/java_numbers.hpp"
#include "check/walker.hpp"

namespace armlint::detail {

namespace {
std::string_view shape_expectation(Shape shape) {
    switch (shape) {
        case Shape::object:
        case Shape::map:
            return "an object";
        case Shape::list:
            return "an array";
        case Shape::number:
            return "a number";
        case Shape::boolean:
            return "true or false";
        case Shape::enumeration:
        case Shape::text:
            return "a string";
        case Shape::any:
            return "any value";
    }
    return "a value";
}

// What Forge does with a null at each place (forge-behaviour.md, "Load failures Forge does NOT
// catch" and "Missing fields become null").
std::string_view null_consequence(Node node) {
    switch (node) {
        case Node::joint_map:
            return "Same as a missing `joints`: NullPointerException when the model is baked.";
        case Node::clip_map:
            return "Same as a missing `clips`: NullPointerException when a clip is looked up.";
        case Node::joint_clip_map:
            return "Same as a missing `joint_clips`: NullPointerException on every use of the "
                   "clip.";
        case Node::event_map:
            return "Same as missing `events`: NullPointerException on the clip's first use.";
        case Node::variable:
            return "The variable is null: NullPointerException when the clip is first used.";
        case Node::interpolation:
            return "NullPointerException on every evaluation of this variable.";
        case Node::samples:
            return "NullPointerException on every evaluation of this variable.";
        case Node::weight:
        case Node::sample:
            return "Gson cannot store null in a float array: IllegalArgumentException, the model "
                   "fails to load.";
        default:
            return "Guava's immutable collections reject null: NullPointerException, the model "
                   "fails to load.";
    }
}
}  // namespace

std::string_view kind_name(JsonKind kind) {
    switch (kind) {
        case JsonKind::null:
            return "null";
        case JsonKind::boolean:
            return "a boolean";
        case JsonKind::number:
            return "a number";
        case JsonKind::string:
            return "a string";
        case JsonKind::object:
            return "an object";
        case JsonKind::array:
            return "an array";
    }
    return "a value";
}

void Walker::on_scalar(Node slot, JsonKind kind, std::string_view text, double number, Span span) {
    if (kind == JsonKind::null) {
        null_value(slot, span);
        return;
    }
    switch (slot) {
        case Node::ignored:
        case Node::schema_ref:
            return;
        case Node::weight:
        case Node::sample: {
            std::optional<double> value = number;
            if (kind == JsonKind::string) value = float_from_string(text, span);
            if (kind == JsonKind::boolean) wrong_kind(slot, kind, span);
            if (kind == JsonKind::boolean || !value) return;
            if (slot == Node::weight) on_weight(*value, span, kind == JsonKind::string);
            if (slot == Node::sample) on_sample(*value, span, kind == JsonKind::string);
            return;
        }
        case Node::loop:
            on_loop(kind, text, span);
            return;
        case Node::variable:
        case Node::type:
        case Node::interpolation:
            on_enum_value(slot, kind, text, span);
            return;
        case Node::event_text:
            on_event_text(kind, text, span);
            return;
        default:
            wrong_kind(slot, kind, span);
            return;
    }
}

void Walker::wrong_kind(Node slot, JsonKind kind, Span span) {
    const NodeSpec& spec = node_spec(slot);
    if (slot == Node::root) {
        report(RuleId::top_level_not_object, span, "",
               fmt::format("the top-level value is {}, not an object", kind_name(kind)));
        return;
    }
    report(RuleId::wrong_kind, span, value_pointer(),
           fmt::format("expected {} for the {}, found {}", shape_expectation(spec.shape),
                       spec.label, kind_name(kind)));
}

void Walker::null_value(Node slot, Span span) {
    switch (slot) {
        case Node::ignored:
        case Node::schema_ref:
            return;
        case Node::root:
            report(RuleId::top_level_not_object, span, "", "the document is the literal `null`");
            return;
        case Node::loop:
            clip_.loop = false;
            if (Diagnostic* d =
                    report(RuleId::missing_loop, span, value_pointer(), "`loop` is null")) {
                d->note = "Forge treats a null `loop` as false: the clip does not loop.";
            }
            return;
        case Node::type:
            report(RuleId::type_not_uniform, span, value_pointer(), "`type` is null");
            return;
        default:
            break;
    }
    Diagnostic* d = report(RuleId::null_value, span, value_pointer(),
                           fmt::format("`null` is not a valid {}", node_spec(slot).label));
    if (d != nullptr) d->note = std::string(null_consequence(slot));
}

// A quoted number where Forge expects a float: Gson hands the string to Double.parseDouble.
std::optional<double> Walker::float_from_string(std::string_view text, Span span) {
    std::optional<double> value = java_parse_double(text);
    if (!value) {
        report(RuleId::invalid_number, span, value_pointer(),
               fmt::format("`\"{}\"` is not a number", text));
        return std::nullopt;
    }
    report(RuleId::number_as_string, span, value_pointer(),
           fmt::format("the number `{}` is written as a string", text));
    return value;
}

void Walker::start_map(Node node) {
    switch (node) {
        case Node::joint_map:
            root_.declared_joints.clear();
            if (options_.build_armature) model_.joints.clear();
            break;
        case Node::joint:
            element_indices_.clear();
            break;
        case Node::clip_map:
            if (options_.build_armature) model_.clips.clear();
            break;
        case Node::joint_clip_map:
            clip_.joint_clip_count = 0;
            if (options_.build_armature && current_clip_) current_clip_->joint_clips.clear();
            break;
        case Node::event_map:
            start_events();
            break;
        default:
            break;
    }
}

void Walker::start_list(Node node) {
    switch (node) {
        case Node::weights:
            start_weights();
            break;
        case Node::track_list:
            track_list_ = TrackListContext{};
            break;
        case Node::samples:
            start_samples();
            break;
        default:
            break;
    }
}

// Runs the checks of a grammar container that has just closed (frames_.back() is `frame`).
void Walker::end_node(const Frame& frame) {
    if (frame.mode == FrameMode::skip) return;
    if (frame.mode == FrameMode::pair_entry) {
        if (frame.count < 2) {
            report(RuleId::wrong_kind, Span::exact_range(frame.begin, bracket_end()),
                   container_pointer(), "a pair needs two elements, [key, value]");
        }
        return;
    }
    if (frame.mode == FrameMode::object) report_missing_fields(frame, *object_context(frame.node));
    switch (frame.node) {
        case Node::joint:
            end_joint(frame);
            break;
        case Node::weights:
            end_weights(frame);
            break;
        case Node::clip:
            end_clip(frame);
            break;
        case Node::track_list:
            end_track_list();
            break;
        case Node::track:
            end_track();
            break;
        case Node::samples:
            end_samples(frame);
            break;
        case Node::event_map:
            end_events(frame);
            break;
        default:
            break;
    }
}

}  // namespace armlint::detail
