// Checks of `joint_clips`: the variable clips of each joint (variable, type, interpolation,
// samples) and the rules that need a joint's whole list (duplicates, angle and axis).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "armlint/java_numbers.hpp"
#include "armlint/suggest.hpp"
#include "armlint/utf8.hpp"
#include "json/pointer.hpp"
#include "kinds/armature/handler.hpp"

namespace armlint::armature {

namespace {
constexpr std::uint32_t bit(Variable v) {
    return 1u << static_cast<unsigned>(v);
}
constexpr std::uint32_t kAxisBits =
    bit(Variable::axis_x) | bit(Variable::axis_y) | bit(Variable::axis_z);
}  // namespace

void Handler::on_joint_clip_name(std::string_view name, json::KeyEntry& entry, bool duplicate) {
    current_joint_clip_name_ = name;
    // Only references that may be undeclared are kept for the end of the file, so memory does
    // not grow with the number of joint clips: with `joints` already read, a declared name is
    // settled now. Pointers are built only for diagnostics; a plain path is rebuilt from the
    // names later.
    if (!root_has(Node::joint_map) || !declared_joints_.contains(name)) {
        const auto& frames = walker_.frames();
        const bool plain_path = std::all_of(frames.begin(), frames.end(), [](const json::Frame& f) {
            return f.mode == json::FrameMode::object || f.mode == json::FrameMode::map;
        });
        references_.push_back({std::string(name), walker_.offset(), plain_path ? clip_.name : "",
                               plain_path ? std::string() : walker_.value_pointer()});
    }
    current_joint_clip_ = nullptr;
    if (!current_clip_) return;
    if (!duplicate) {
        entry.user = current_clip_->joint_clips.size();
        current_clip_->joint_clips.push_back(JointClip{valid_utf8(name), {}});
    }
    current_joint_clip_ = &current_clip_->joint_clips[entry.user];
    current_joint_clip_->tracks.clear();
}

void Handler::start_track() {
    track_.variable.reset();
    track_.interpolation.reset();
    track_.sample_count = 0;
    track_.samples.clear();
}

void Handler::on_enum_value(NodeId slot, const json::Scalar& value) {
    const Node node = node_of(slot);
    if (node == Node::type) {
        if (value.value_index < 0) {
            if (auto d = walker_.diag(RuleId::type_not_uniform, value.span)) {
                d.at(walker_.value_pointer())
                    .says("`type` is `{}`, not `uniform`", shown(value.text));
                d->fix = fix::one_edit(
                    Applicability::safe,
                    Edit::replace(value.span, std::string(spec(Node::type).default_json)));
            }
        }
        return;
    }
    const bool is_variable = node == Node::variable;
    if (is_variable && value.value_index >= 0 &&
        !forge_has_variable(forge_, static_cast<Variable>(value.value_index))) {
        track_.variable_span = value.span;
        if (auto d = walker_.diag(RuleId::unknown_variable, value.span)) {
            d.at(walker_.value_pointer())
                .says("`{}` is not a variable in Forge for Minecraft {}", shown(value.text),
                      forge_target_name(forge_));
            d->help =
                "move the pivot with offset variables, or target a Forge with origin_x/y/z "
                "(1.11.2 from 13.20.1, 1.12.2 from 14.23.0)";
            d->note =
                "That Forge has no origin variables: Gson turns the name into null, and "
                "the clip throws NullPointerException when it is first used.";
        }
        return;
    }
    if (is_variable) {
        track_.variable_span = value.span;
        if (value.value_index >= 0) track_.variable = static_cast<Variable>(value.value_index);
    } else if (value.value_index >= 0) {
        track_.interpolation = static_cast<Interpolation>(value.value_index);
    }
    if (value.value_index >= 0) return;
    DiagnosticBuilder d = walker_.diag(
        is_variable ? RuleId::unknown_variable : RuleId::unknown_interpolation, value.span);
    if (!d) return;
    d.at(walker_.value_pointer())
        .says("unknown {} `{}`", is_variable ? "variable" : "interpolation", shown(value.text));
    d->help = did_you_mean(value.text, walker_.spec(slot).values, "use one of: ");
    if (const auto best = sole_closest_name(value.text, walker_.spec(slot).values)) {
        d->fix = fix::one_edit(Applicability::unsafe,
                               Edit::replace(value.span, fix::json_string(*best)));
    }
}

void Handler::start_samples(const json::Frame& frame) {
    track_.sample_count = 0;
    track_.samples.clear();
    track_.samples_span = Span::exact_range(frame.begin, frame.begin + 1);
}

// A sample outside the table's range: a float that is not finite.
void Handler::on_sample(const json::Scalar& value) {
    ++track_.sample_count;
    const float sample = java_double_to_float(value.number);
    if (build_) track_.samples.push_back(sample);
    if (value.in_range) return;
    if (std::isnan(value.number)) {
        if (auto d = walker_.diag(RuleId::non_finite_sample, value.span))
            d.at(walker_.value_pointer()).says("the sample is NaN");
    } else if (std::isinf(value.number)) {
        // `Infinity` as written, or a number beyond double range (1.8e308), which Gson, like
        // Double.parseDouble, reads as an infinity.
        DiagnosticBuilder d = walker_.diag(RuleId::non_finite_sample, value.span);
        if (!d) return;
        d.at(walker_.value_pointer());
        if (value.text.find('I') != std::string_view::npos) {
            d.says("the sample is infinite");
        } else {
            d.says("the sample `{}` is beyond double range, so infinite", shown(value.text));
        }
    } else {
        if (auto d = walker_.diag(RuleId::sample_out_of_range, value.span))
            d.at(walker_.value_pointer())
                .says("the sample `{}` is beyond float range",
                      value.quoted ? fmt::format("{}", value.number) : std::string(value.text));
    }
}

void Handler::keep_sample(double sample) {
    track_.samples.push_back(java_double_to_float(sample));
}

void Handler::end_samples(const json::Frame& frame) {
    track_.samples_span = Span::exact_range(frame.begin, walker_.bracket_end());
}

void Handler::end_track() {
    ++clip_.track_count;
    // Once per joint clip; looked up first: a joint animated in an earlier clip (nearly every
    // one) costs no allocation.
    if (!track_list_.animated) {
        track_list_.animated = true;
        if (!animated_joints_.contains(current_joint_clip_name_)) {
            animated_joints_.insert(current_joint_clip_name_);
        }
    }
    if (track_.variable) {
        const auto v = static_cast<std::size_t>(*track_.variable);
        if (track_list_.variables & bit(*track_.variable)) {
            DiagnosticBuilder d = walker_.diag(RuleId::duplicate_variable, track_.variable_span);
            if (d) {
                std::string pointer = walker_.container_pointer();
                json::append_pointer_token(pointer,
                                           grammar().key_of(id(Node::track), id(Node::variable)));
                d.at(std::move(pointer))
                    .says("`{}` is animated twice for joint `{}`", variable_name(*track_.variable),
                          shown(current_joint_clip_name_));
                d->related.push_back(Related::at(track_list_.first_span[v], "first animated here"));
            }
        } else {
            track_list_.variables |= bit(*track_.variable);
            track_list_.first_span[v] = track_.variable_span;
            track_list_.first_track[v] = walker_.parent_of_top()->count - 1;
        }
    }
    if (track_.interpolation == Interpolation::linear && track_.sample_count == 1) {
        clip_.single_sample_linear.push_back({track_.samples_span,
                                              walker_.container_pointer() + "/samples",
                                              track_.variable, current_joint_clip_name_});
    }
    if (current_joint_clip_ && track_.variable && track_.interpolation) {
        current_joint_clip_->tracks.push_back(
            Track{*track_.variable, *track_.interpolation, std::move(track_.samples)});
    }
}

// The pointer of the `variable` of the list's index-th variable clip (the list is on top).
std::string Handler::track_pointer(std::uint32_t index) const {
    return walker_.container_pointer() + fmt::format("/{}/variable", index);
}

void Handler::end_track_list() {
    const std::uint32_t vars = track_list_.variables;
    const std::size_t angle = static_cast<std::size_t>(Variable::angle);
    if ((vars & bit(Variable::angle)) && !(vars & kAxisBits)) {
        if (auto d = walker_.diag(RuleId::angle_without_axis, track_list_.first_span[angle]))
            d.at(track_pointer(track_list_.first_track[angle]))
                .says("joint `{}` animates `angle` but has no axis",
                      shown(current_joint_clip_name_));
    }
    if ((vars & kAxisBits) && !(vars & bit(Variable::angle))) {
        for (Variable axis : {Variable::axis_x, Variable::axis_y, Variable::axis_z}) {
            if (!(vars & bit(axis))) continue;
            const auto a = static_cast<std::size_t>(axis);
            if (auto d = walker_.diag(RuleId::axis_without_angle, track_list_.first_span[a]))
                d.at(track_pointer(track_list_.first_track[a]))
                    .says("joint `{}` animates `{}` but no `angle`",
                          shown(current_joint_clip_name_), variable_name(axis));
            break;
        }
    }
}

}  // namespace armlint::armature
