// The end of MBJointClip.apply: from the pose to the joint's matrix (forge-behaviour.md,
// "Evaluation", composition and identity shortcuts), and MBClip.apply(joint).
#include "armlint/evaluate.hpp"
#include "matrix_ops.hpp"

namespace armlint {

Matrix4 identity_matrix() {
    return vecmath::identity();
}

namespace trsr {

Transformation pose_transformation(const JointPose& pose) {
    const vecmath::Quat rotation = vecmath::quat_from_axis_angle(pose.axis, pose.angle_radians);
    const Matrix4 base = from_components(pose.translation, rotation, pose.scale);
    const bool no_pivot = pose.pivot[0] == 0 && pose.pivot[1] == 0 && pose.pivot[2] == 0;
    if (no_pivot && is_identity(base)) {
        // T(0).compose(base) and base.compose(T(-0)) return base, and blockCenterToCorner
        // returns an identity unchanged: the object built from translation, rotation, scale.
        Components parts;
        parts.translation = pose.translation;
        parts.left = rotation;
        parts.scale = pose.scale;
        return Transformation{base, parts};
    }
    return Transformation{pose_matrix(pose), std::nullopt};
}

EvalResult<Transformation> clip_joint_transformation(const Clip& clip, std::string_view joint,
                                                     float t) {
    if (auto error = clip_init_error(clip)) return *error;
    const JointClip* joint_clip = find_joint_clip(clip, joint);
    if (joint_clip == nullptr) return Transformation{identity_matrix(), std::nullopt};
    EvalResult<JointPose> pose = evaluate_joint_clip(*joint_clip, clip.loop, t);
    if (!pose) {
        EvalError error = pose.error();
        error.clip = clip.name;
        return error;
    }
    return pose_transformation(*pose);
}

}  // namespace trsr

Matrix4 pose_matrix(const JointPose& pose) {
    vecmath::Quat rotation = vecmath::quat_from_axis_angle(pose.axis, pose.angle_radians);
    Matrix4 base = trsr::from_components(pose.translation, rotation, pose.scale);
    // Vector3f.negate() flips the sign bit, so an unset pivot becomes (-0, -0, -0).
    vecmath::Vector3 negated_pivot = {-pose.pivot[0], -pose.pivot[1], -pose.pivot[2]};
    // T(p).compose(base).compose(T(-p)): both compose() calls may shortcut, which is what
    // leaves -0.0 in the translation column of an identity result.
    Matrix4 pivoted = trsr::compose(trsr::translation_only(pose.pivot), base);
    pivoted = trsr::compose(pivoted, trsr::translation_only(negated_pivot));
    return trsr::block_center_to_corner(pivoted);
}

EvalResult<Matrix4> joint_transform(const JointClip& joint_clip, bool loop, float t) {
    EvalResult<JointPose> pose = evaluate_joint_clip(joint_clip, loop, t);
    if (!pose) return pose.error();
    return pose_matrix(*pose);
}

const JointClip* find_joint_clip(const Clip& clip, std::string_view joint) {
    for (const JointClip& joint_clip : clip.joint_clips) {
        if (joint_clip.joint == joint) return &joint_clip;
    }
    return nullptr;
}

EvalResult<Matrix4> clip_joint_transform(const Clip& clip, std::string_view joint, float t) {
    if (auto error = clip_init_error(clip)) return *error;
    const JointClip* joint_clip = find_joint_clip(clip, joint);
    // JointClips.IdentityJointClip returns TRSRTransformation.identity(): +0 everywhere.
    if (joint_clip == nullptr) return identity_matrix();
    EvalResult<Matrix4> matrix = joint_transform(*joint_clip, clip.loop, t);
    if (!matrix) {
        EvalError error = matrix.error();
        error.clip = clip.name;
        return error;
    }
    return matrix;
}

}  // namespace armlint
