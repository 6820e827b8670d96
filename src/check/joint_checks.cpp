// Checks of `joints`: joint names, element index keys (Integer.parseInt at bake) and weights.
#include <fmt/format.h>

#include <cmath>

#include "armlint/java_numbers.hpp"
#include "check/walker.hpp"

namespace armlint::detail {

void Walker::on_joint_name(std::string_view name, KeySeen& seen, bool duplicate) {
    root_.declared_joints.try_emplace(std::string(name), seen.key_end);
    if (!options_.build_armature) return;
    if (!duplicate) {
        seen.model_index = model_.joints.size();
        model_.joints.push_back(Joint{std::string(name), {}});
    }
    current_joint_ = &model_.joints[seen.model_index];
    current_joint_->elements.clear();
}

void Walker::on_element_index(std::string_view key, KeySeen& seen, bool duplicate) {
    current_element_ = nullptr;
    Joint* joint = current_joint_;
    if (duplicate) {
        if (joint && seen.model_index < joint->elements.size()) {
            current_element_ = &joint->elements[seen.model_index];
        }
        return;
    }
    const Span span = Span::string_token(stream_.Tell());
    std::optional<std::int32_t> index = java_parse_int(key);
    if (!index) {
        Diagnostic* d = report(RuleId::invalid_element_index, span, value_pointer(),
                               fmt::format("`{}` is not an element index", key));
        std::optional<double> number = java_parse_double(key);
        if (d && number && std::isfinite(*number) && *number >= 0 && *number < 2147483648.0 &&
            std::floor(*number) == *number) {
            d->help = fmt::format("write the index as a plain integer: `\"{}\"`",
                                  static_cast<std::int64_t>(*number));
        }
        return;
    }
    if (key[0] == '-' && *index != 0) {
        report(RuleId::unusual_element_index, span, value_pointer(),
               fmt::format("negative element index `{}` never names a model element", key));
    } else if (key[0] == '+' || key[0] == '-' || (key.size() > 1 && key[0] == '0')) {
        if (Diagnostic* d = report(RuleId::unusual_element_index, span, value_pointer(),
                                   fmt::format("element index written as `{}`", key))) {
            d->help = fmt::format("write `\"{}\"`", *index);
            d->note = fmt::format("Integer.parseInt reads it as element {}.", *index);
        }
    }
    auto [first, inserted] = element_indices_.try_emplace(*index, span.end);
    if (!inserted) {
        Diagnostic* d = report(RuleId::colliding_element_index, span, value_pointer(),
                               fmt::format("`{}` names element {} a second time", key, *index));
        if (d) d->related.push_back({Span::string_token(first->second), "first named here", {}});
    }
    if (joint) {
        seen.model_index = joint->elements.size();
        joint->elements.push_back(JointElement{*index, {}});
        current_element_ = &joint->elements.back();
    }
}

void Walker::start_weights() {
    weights_.count = 0;
    if (current_element_) current_element_->weights.clear();
}

void Walker::on_weight(double value, Span span, bool quoted) {
    ++weights_.count;
    const float weight = java_double_to_float(value);
    if (current_element_) current_element_->weights.push_back(weight);
    if (weights_.count == 2) {
        report(RuleId::extra_weights, span, value_pointer(),
               "the weight array has more than one weight; only the first is used");
    }
    if (weights_.count != 1) return;
    const std::string written = quoted ? fmt::format("{}", value) : scalar_text_before(span.end);
    if (std::isnan(weight)) {
        report(RuleId::non_finite_weight, span, value_pointer(), "the weight is NaN");
    } else if (std::isinf(weight)) {
        report(RuleId::non_finite_weight, span, value_pointer(),
               std::isinf(value) ? "the weight is infinite"
                                 : fmt::format("the weight `{}` is beyond float range", written));
    } else if (weight < 0 || weight > 1) {
        report(RuleId::weight_out_of_range, span, value_pointer(),
               fmt::format("the weight `{}` is outside [0, 1]", written));
    } else if (weight == 0) {
        report(RuleId::zero_weight, span, value_pointer(), "the weight is 0");
    }
}

void Walker::end_weights(const Frame& frame) {
    if (weights_.count == 0) {
        report(RuleId::empty_weights, Span::exact_range(frame.begin, bracket_end()),
               container_pointer(), "the weight array is empty");
    }
}

void Walker::end_joint(const Frame& frame) {
    current_element_ = nullptr;
    if (map_context(Node::joint).keys.empty()) {
        report(RuleId::empty_joint, Span::exact_range(frame.begin, frame.begin + 1),
               container_pointer(), "the joint controls no model element");
    }
}

}  // namespace armlint::detail
