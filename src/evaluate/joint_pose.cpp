// MBJointClip: the duplicate-variable check of its constructor and the variable switch of
// apply(t) (forge-behaviour.md, "Clip init" and "Evaluation").
#include <numbers>

#include "armlint/evaluate.hpp"
#include "sample_track.hpp"

namespace armlint {

namespace {

// Java 8's Math.toRadians is `angdeg / 180.0 * PI` in double; Forge narrows it to float.
float java8_to_radians(float degrees) {
    return static_cast<float>(static_cast<double>(degrees) / 180.0 * std::numbers::pi);
}

// One case of apply()'s switch: each track writes only its own component(s), so a later
// `scale` overwrites an earlier `scale_x` and a later `scale_x` overwrites one axis of `scale`.
void apply_variable(JointPose& pose, Variable variable, float value) {
    pose.track_values[static_cast<std::size_t>(variable)] = value;
    switch (variable) {
        case Variable::offset_x:
            pose.translation[0] = value;
            break;
        case Variable::offset_y:
            pose.translation[1] = value;
            break;
        case Variable::offset_z:
            pose.translation[2] = value;
            break;
        case Variable::scale:
            pose.scale = {value, value, value};
            break;
        case Variable::scale_x:
            pose.scale[0] = value;
            break;
        case Variable::scale_y:
            pose.scale[1] = value;
            break;
        case Variable::scale_z:
            pose.scale[2] = value;
            break;
        case Variable::axis_x:
            pose.axis[0] = value;
            break;
        case Variable::axis_y:
            pose.axis[1] = value;
            break;
        case Variable::axis_z:
            pose.axis[2] = value;
            break;
        case Variable::angle:
            pose.angle_radians = java8_to_radians(value);
            break;
        // The pivot is relative to the block centre: origin - 0.5F, in float.
        case Variable::origin_x:
            pose.pivot[0] = value - 0.5f;
            break;
        case Variable::origin_y:
            pose.pivot[1] = value - 0.5f;
            break;
        case Variable::origin_z:
            pose.pivot[2] = value - 0.5f;
            break;
    }
}

std::optional<EvalError> duplicate_variable_error(const JointClip& joint_clip) {
    std::array<bool, kVariableCount> seen{};
    for (const Track& track : joint_clip.tracks) {
        auto slot = static_cast<std::size_t>(track.variable);
        if (seen[slot]) {
            EvalError error;
            error.kind = EvalErrorKind::duplicate_variable;
            error.joint = joint_clip.joint;
            error.variable = track.variable;
            error.detail =
                "the variable is animated twice in one joint clip: Forge throws "
                "IllegalArgumentException when the clip is first used, and the clip fails for good";
            return error;
        }
        seen[slot] = true;
    }
    return std::nullopt;
}

}  // namespace

EvalResult<JointPose> evaluate_joint_clip(const JointClip& joint_clip, bool loop, float t) {
    if (auto error = duplicate_variable_error(joint_clip)) return *error;
    float wrapped_t = wrap_clip_time(t);  // once, before the loop over the tracks
    JointPose pose;
    for (const Track& track : joint_clip.tracks) {
        EvalResult<float> value = sample_wrapped_time(track, loop, wrapped_t);
        if (!value) {
            EvalError error = value.error();
            error.joint = joint_clip.joint;
            return error;
        }
        apply_variable(pose, track.variable, *value);
    }
    return pose;
}

std::optional<EvalError> clip_init_error(const Clip& clip) {
    // MBClip.initialize builds every joint clip first, in file order; the first failure wins.
    for (const JointClip& joint_clip : clip.joint_clips) {
        if (auto error = duplicate_variable_error(joint_clip)) {
            error->clip = clip.name;
            return error;
        }
    }
    return std::nullopt;
}

}  // namespace armlint
