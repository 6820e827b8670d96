// Checks of `joints`: joint names, element index keys (Integer.parseInt at bake) and weights.
#include <fmt/format.h>

#include <cmath>

#include "armlint/java_numbers.hpp"
#include "armlint/utf8.hpp"
#include "kinds/armature/handler.hpp"

namespace armlint::armature {

void Handler::on_joint_name(std::string_view name, json::KeyEntry& entry, bool duplicate) {
    declared_joints_.try_emplace(std::string(name), entry.key_end);
    if (!duplicate) {
        entry.user = facts_.joints.size();
        facts_.joints.push_back({valid_utf8(name), Span::string_token(entry.key_end), {}});
        if (build_) model_.joints.push_back(Joint{valid_utf8(name), {}});
    }
    current_joint_index_ = entry.user;
    facts_.joints[entry.user].elements.clear();  // Forge keeps the last value of a duplicate
    current_joint_ = build_ ? &model_.joints[entry.user] : nullptr;
    if (current_joint_) current_joint_->elements.clear();
}

void Handler::on_element_index(std::string_view key, json::KeyEntry& entry, bool duplicate,
                               bool plain) {
    current_element_ = nullptr;
    if (duplicate) {
        if (current_joint_ && entry.user < current_joint_->elements.size()) {
            current_element_ = &current_joint_->elements[entry.user];
        }
        return;
    }
    const Span span = Span::string_token(walker_.offset());
    const std::optional<std::int32_t> index = java_parse_int(key);
    if (!index) {
        DiagnosticBuilder d = walker_.diag(RuleId::invalid_element_index, span);
        if (d) d.at(walker_.value_pointer()).says("`{}` is not an element index", shown(key));
        const std::optional<double> number = java_parse_double(key);
        if (d && number && std::isfinite(*number) && *number >= 0 && *number < 2147483648.0 &&
            std::floor(*number) == *number) {
            d->help = fmt::format("write the index as a plain integer: `\"{}\"`",
                                  static_cast<std::int64_t>(*number));
        }
        return;
    }
    if (!plain) {  // Integer.parseInt reads it, but it is not written the plain way
        if (key[0] == '-' && *index != 0) {
            if (auto d = walker_.diag(RuleId::unusual_element_index, span))
                d.at(walker_.value_pointer())
                    .says("negative element index `{}` never names a model element", key);
        } else if (auto d = walker_.diag(RuleId::unusual_element_index, span)) {
            d.at(walker_.value_pointer()).says("element index written as `{}`", key);
            d->help = fmt::format("write `\"{}\"`", *index);
            d->note = fmt::format("Integer.parseInt reads it as element {}.", *index);
            d->fix = fix::one_edit(Applicability::safe,
                                   Edit::replace(span, fmt::format("\"{}\"", *index)));
            index_fixes_.push_back(walker_.sink().kept_count() - 1);
        }
    }
    auto [first, inserted] = element_indices_.try_emplace(*index, span.end);
    if (!inserted) {
        // Forge fails on the pair (IllegalArgumentException); one plain key would hide it.
        indices_collide_ = true;
        DiagnosticBuilder d = walker_.diag(RuleId::colliding_element_index, span);
        if (d) {
            d.at(walker_.value_pointer()).says("`{}` names element {} a second time", key, *index);
            d->related.push_back(
                Related::at(Span::string_token(first->second), "first named here"));
        }
    }
    if (current_joint_index_ < facts_.joints.size()) {
        facts_.joints[current_joint_index_].elements.push_back(
            {*index, span, walker_.value_pointer()});
    }
    if (current_joint_) {
        entry.user = current_joint_->elements.size();
        current_joint_->elements.push_back(JointElement{*index, {}});
        current_element_ = &current_joint_->elements.back();
    }
}

void Handler::start_weights() {
    weight_count_ = 0;
    first_weight_end_ = 0;
    extra_weight_.reset();
    if (current_element_) current_element_->weights.clear();
}

// Only the first weight counts (Forge reads weights[0]); the table's range is where its float is
// above 0 and at most 1.
void Handler::on_weight(const json::Scalar& value) {
    ++weight_count_;
    const float weight = java_double_to_float(value.number);
    if (current_element_) current_element_->weights.push_back(weight);
    if (weight_count_ == 1) first_weight_end_ = value.span.end;
    if (weight_count_ != 1 || value.in_range) return;
    auto written = [&] {
        return value.quoted ? fmt::format("{}", value.number) : std::string(value.text);
    };
    const Span span = value.span;
    if (std::isnan(weight)) {
        if (auto d = walker_.diag(RuleId::non_finite_weight, span))
            d.at(walker_.value_pointer()).says("the weight is NaN");
    } else if (std::isinf(weight)) {
        DiagnosticBuilder d = walker_.diag(RuleId::non_finite_weight, span);
        if (!d) return;
        d.at(walker_.value_pointer());
        if (!std::isinf(value.number)) {
            d.says("the weight `{}` is beyond float range", written());
        } else if (value.text.find('I') != std::string_view::npos) {
            d.says("the weight is infinite");
        } else {
            d.says("the weight `{}` is beyond double range, so infinite", shown(value.text));
        }
    } else if (weight == 0) {
        if (auto d = walker_.diag(RuleId::zero_weight, span))
            d.at(walker_.value_pointer()).says("the weight is 0");
    } else {
        if (auto d = walker_.diag(RuleId::weight_out_of_range, span)) {
            d.at(walker_.value_pointer()).says("the weight `{}` is outside [0, 1]", written());
            d->fix = fix::one_edit(Applicability::unsafe,
                                   Edit::replace(span, weight > 1 ? "1.0" : "0.0"));
        }
    }
}

// Everything after weights[0] goes, up to the closing bracket (the walker is at it).
void Handler::end_weights(const json::Frame&) {
    if (!extra_weight_) return;
    if (auto d = walker_.diag(RuleId::extra_weights, *extra_weight_)) {
        d.at(extra_weight_pointer_)
            .says("the weight array has more than one weight; only the first is used");
        if (first_weight_end_ != 0) {
            d->fix = fix::one_edit(
                Applicability::safe,
                Edit::replace(Span::exact_range(first_weight_end_, walker_.offset()), ""));
        }
    }
    extra_weight_.reset();
}

void Handler::end_joint(const json::Frame& frame) {
    current_element_ = nullptr;
    if (indices_collide_) {
        for (std::size_t i : index_fixes_)
            walker_.sink().kept(i).fix.reset();
    }
    index_fixes_.clear();
    if (walker_.key_set_of(frame).size() == 0) {
        if (auto d =
                walker_.diag(RuleId::empty_joint, Span::exact_range(frame.begin, frame.begin + 1)))
            d.at(walker_.container_pointer()).says("the joint controls no model element");
    }
}

}  // namespace armlint::armature
