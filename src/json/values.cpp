// Values in leaf slots: the checks every kind shares (the JSON kind a node takes, numbers
// written as strings, nulls, the node's bounds and patterns), before the kind's handler sees it.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "armlint/java_numbers.hpp"
#include "armlint/utf8.hpp"
#include "fix/make_fix.hpp"
#include "json/walker_core.hpp"

#include "core/same_text.hpp"

namespace armlint::json {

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
        case Shape::tagged:
            return "a string or an array";
        case Shape::any:
            return "any value";
    }
    return "a value";
}

// The JSON kind a leaf node takes as it is (null: none, for the containers and `any`).
JsonKind own_kind(Shape shape) {
    switch (shape) {
        case Shape::number:
            return JsonKind::number;
        case Shape::boolean:
            return JsonKind::boolean;
        case Shape::enumeration:
        case Shape::text:
            return JsonKind::string;
        default:
            return JsonKind::null;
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

bool WalkerCore::classify(NodeId slot, Scalar& s) {
    const NodeSpec& node = spec(slot);
    if (!node.judged && s.kind != own_kind(node.shape)) return false;
    switch (node.shape) {
        case Shape::any:
            return false;  // never read
        case Shape::number:
            if (s.kind == JsonKind::string) {
                const std::optional<double> value = float_from_string(s.text, s.span);
                if (!value) return false;
                s.number = *value;
                s.quoted = true;
            } else if (s.kind != JsonKind::number) {
                wrong_kind(slot, s.kind, s.span);
                return false;
            }
            s.in_range = !node.range || node.range->contains(s.number);
            return true;
        case Shape::boolean:
            // A string goes through Boolean.parseBoolean; what that means is the kind's to say.
            if (s.kind == JsonKind::boolean || s.kind == JsonKind::string) return true;
            wrong_kind(slot, s.kind, s.span);
            return false;
        case Shape::enumeration:
        case Shape::text:
            if (s.kind == JsonKind::boolean && node.shape == Shape::enumeration) {
                wrong_kind(slot, s.kind, s.span);
                return false;
            }
            // Gson reads a number or boolean in a string's place as its literal text (s.text).
            if (node.shape == Shape::enumeration) {
                const auto it =
                    std::find_if(node.values.begin(), node.values.end(),
                                 [&](std::string_view value) { return same_text(value, s.text); });
                s.value_index =
                    it == node.values.end() ? -1 : static_cast<int>(it - node.values.begin());
            } else {
                s.pattern_ok = node.pattern == nullptr || node.pattern->matches(s.text);
            }
            return true;
        case Shape::tagged:
            // A string (or a number, where the kind takes one) names or is the value.
            if (s.kind == JsonKind::string || s.kind == JsonKind::number) return true;
            wrong_kind(slot, s.kind, s.span);
            return false;
        default:
            wrong_kind(slot, s.kind, s.span);
            return false;
    }
}

void WalkerCore::wrong_kind(NodeId slot, JsonKind kind, Span span) {
    const NodeSpec& node = spec(slot);
    if (!node.judged) return;
    if (slot == grammar_.root) {
        if (auto d = diag(RuleId::top_level_not_object, span))
            d.says("the top-level value is {}, not an object", kind_name(kind));
        return;
    }
    if (auto d = diag(RuleId::wrong_kind, span))
        d.at(value_pointer())
            .says("expected {} for the {}, found {}", shape_expectation(node.shape), node.label,
                  kind_name(kind));
}

void WalkerCore::null_value(NodeId slot, Span span) {
    const NodeSpec& node = spec(slot);
    if (node.shape == Shape::any || !node.judged) return;
    if (slot == grammar_.root) {
        if (auto d = diag(RuleId::top_level_not_object, span))
            d.says("the document is the literal `null`");
        return;
    }
    if (DiagnosticBuilder d = diag(RuleId::null_value, span)) {
        d.at(value_pointer()).says("`null` is not a valid {}", node.label);
        d->note = node.null_note.empty() ? grammar_.null_note : node.null_note;
    }
}

void WalkerCore::report_non_standard_literal(std::string_view literal, Span span) {
    if (auto d = diag(RuleId::non_standard_literal, span))
        d.at(value_pointer()).says("`{}` is not JSON", literal);
}

// A quoted number where Forge expects a float: Gson hands the string to Double.parseDouble.
std::optional<double> WalkerCore::float_from_string(std::string_view text, Span span) {
    std::optional<double> value = java_parse_double(text);
    if (!value) {
        if (auto d = diag(RuleId::invalid_number, span))
            d.at(value_pointer()).says("`\"{}\"` is not a number", shown(text));
        return std::nullopt;
    }
    DiagnosticBuilder d = diag(RuleId::number_as_string, span);
    if (!d) return value;
    d.at(value_pointer()).says("the number `{}` is written as a string", shown(text));
    if (const std::optional<std::string> literal = fix::json_number_literal(text, *value)) {
        d->fix = fix::one_edit(Applicability::safe, Edit::replace(span, *literal));
    }
    return value;
}

}  // namespace armlint::json
