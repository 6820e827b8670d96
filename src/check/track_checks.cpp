// Checks of `joint_clips`: the variable clips of each joint (variable, type, interpolation,
// samples) and the rules that need a joint's whole list (duplicates, angle and axis).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "armlint/java_numbers.hpp"
#include "armlint/suggest.hpp"
#include "check/walker.hpp"

namespace armlint::detail {

namespace {
constexpr std::uint32_t bit(Variable v) {
    return 1u << static_cast<unsigned>(v);
}
constexpr std::uint32_t kAxisBits =
    bit(Variable::axis_x) | bit(Variable::axis_y) | bit(Variable::axis_z);
}  // namespace

void Walker::on_joint_clip_name(std::string_view name, KeySeen& seen, bool duplicate) {
    current_joint_clip_name_ = name;
    // Only references that may be undeclared are kept for the end of the file, so memory does
    // not grow with the number of joint clips: with `joints` already read, a declared name is
    // settled now. Pointers are built only for diagnostics; a plain path is rebuilt from the
    // names later.
    const bool joints_known = (root_.object.present & 0b01) != 0;
    if (!joints_known || !root_.declared_joints.contains(name)) {
        const bool plain_path = std::all_of(frames_.begin(), frames_.end(), [](const Frame& f) {
            return f.mode == FrameMode::object || f.mode == FrameMode::map;
        });
        root_.references.push_back({std::string(name), stream_.Tell(), plain_path ? clip_.name : "",
                                    plain_path ? std::string() : value_pointer()});
    }
    if (!duplicate) ++clip_.joint_clip_count;
    current_joint_clip_ = nullptr;
    if (!current_clip_) return;
    if (!duplicate) {
        seen.model_index = current_clip_->joint_clips.size();
        current_clip_->joint_clips.push_back(JointClip{std::string(name), {}});
    }
    current_joint_clip_ = &current_clip_->joint_clips[seen.model_index];
    current_joint_clip_->tracks.clear();
}

void Walker::start_track() {
    track_.object = ObjectContext{};
    track_.variable.reset();
    track_.interpolation.reset();
    track_.sample_count = 0;
    track_.samples.clear();
}

void Walker::on_enum_value(Node slot, JsonKind kind, std::string_view text, Span span) {
    if (kind == JsonKind::boolean) {
        wrong_kind(slot, kind, span);
        return;
    }
    // Gson's enum adapter reads a number with nextString(), i.e. as its literal text.
    std::string literal;
    if (kind == JsonKind::number) text = literal = scalar_text_before(span.end);
    if (slot == Node::type) {
        if (text != "uniform") {
            report(RuleId::type_not_uniform, span, value_pointer(),
                   fmt::format("`type` is `{}`, not `uniform`", text));
        }
        return;
    }
    const bool is_variable = slot == Node::variable;
    const auto names = node_spec(slot).values;
    if (is_variable) {
        track_.variable = variable_from_name(text);
        track_.variable_span = span;
        if (track_.variable) return;
    } else {
        track_.interpolation = interpolation_from_name(text);
        if (track_.interpolation) return;
    }
    Diagnostic* d =
        report(is_variable ? RuleId::unknown_variable : RuleId::unknown_interpolation, span,
               value_pointer(),
               fmt::format("unknown {} `{}`", is_variable ? "variable" : "interpolation", text));
    if (d != nullptr) d->help = did_you_mean(text, names, "use one of: ");
}

void Walker::start_samples() {
    track_.sample_count = 0;
    track_.samples.clear();
    track_.samples_span = Span::exact_range(frames_.back().begin, frames_.back().begin + 1);
}

void Walker::on_sample(double value, Span span, bool quoted) {
    ++track_.sample_count;
    const float sample = java_double_to_float(value);
    if (options_.build_armature) track_.samples.push_back(sample);
    if (std::isfinite(sample)) [[likely]] {
        return;
    }
    if (!std::isfinite(value)) {
        report(RuleId::non_finite_sample, span, value_pointer(),
               fmt::format("the sample is {}", std::isnan(value) ? "NaN" : "infinite"));
    } else {
        report(RuleId::sample_out_of_range, span, value_pointer(),
               fmt::format("the sample `{}` is beyond float range",
                           quoted ? fmt::format("{}", value) : scalar_text_before(span.end)));
    }
}

void Walker::end_samples(const Frame& frame) {
    track_.samples_span = Span::exact_range(frame.begin, bracket_end());
    if (track_.sample_count == 0) {
        report(RuleId::empty_samples, track_.samples_span, container_pointer(),
               "`samples` is empty");
    }
}

void Walker::end_track() {
    ++clip_.track_count;
    root_.animated_joints.insert(current_joint_clip_name_);
    if (track_.variable) {
        const auto v = static_cast<std::size_t>(*track_.variable);
        if (track_list_.variables & bit(*track_.variable)) {
            Diagnostic* d = report(
                RuleId::duplicate_variable, track_.variable_span, container_pointer() + "/variable",
                fmt::format("`{}` is animated twice for joint `{}`",
                            variable_name(*track_.variable), current_joint_clip_name_));
            if (d) d->related.push_back({track_list_.first_span[v], "first animated here", {}});
        } else {
            track_list_.variables |= bit(*track_.variable);
            track_list_.first_span[v] = track_.variable_span;
            track_list_.first_track[v] = frames_[frames_.size() - 2].count - 1;
        }
    }
    if (track_.interpolation == Interpolation::linear && track_.sample_count == 1) {
        clip_.pending_single_sample_linear.push_back(make_diagnostic(
            RuleId::single_sample_linear, track_.samples_span, container_pointer() + "/samples",
            fmt::format("`{}` of joint `{}` is `linear` with a single sample in clip `{}`, "
                        "which does not loop",
                        track_.variable ? variable_name(*track_.variable) : "the variable",
                        current_joint_clip_name_, clip_.name)));
    }
    if (current_joint_clip_ && track_.variable && track_.interpolation) {
        current_joint_clip_->tracks.push_back(
            Track{*track_.variable, *track_.interpolation, std::move(track_.samples)});
    }
}

// The pointer of the `variable` of the list's index-th variable clip (the list is on top).
std::string Walker::track_pointer(std::uint32_t index) const {
    return container_pointer() + fmt::format("/{}/variable", index);
}

void Walker::end_track_list() {
    const std::uint32_t vars = track_list_.variables;
    const std::size_t angle = static_cast<std::size_t>(Variable::angle);
    if ((vars & bit(Variable::angle)) && !(vars & kAxisBits)) {
        report(
            RuleId::angle_without_axis, track_list_.first_span[angle],
            track_pointer(track_list_.first_track[angle]),
            fmt::format("joint `{}` animates `angle` but has no axis", current_joint_clip_name_));
    }
    if ((vars & kAxisBits) && !(vars & bit(Variable::angle))) {
        for (Variable axis : {Variable::axis_x, Variable::axis_y, Variable::axis_z}) {
            if (!(vars & bit(axis))) continue;
            const auto a = static_cast<std::size_t>(axis);
            report(RuleId::axis_without_angle, track_list_.first_span[a],
                   track_pointer(track_list_.first_track[a]),
                   fmt::format("joint `{}` animates `{}` but no `angle`", current_joint_clip_name_,
                               variable_name(axis)));
            break;
        }
    }
}

}  // namespace armlint::detail
