// One joint's transformation from a clip tree that may blend (Clips: IClip.apply(joint), then
// IJointClip.apply(time)). A slerp (SlerpClip, blendClips) samples both sides at input(t) and
// returns from.slerp(to, clamp(progress(t), 0, 1)) (TRSRTransformation.slerp, trsr_slerp.cpp);
// apply samples its clip at its time value, trigger_positive plays its clip unchanged, a model
// clip is the armature clip's joint transform (MBClip.apply) or the identity when Forge finds
// none, and #identity is the identity. A slerp's result keeps the parts it was built from, so
// a slerp of slerps interpolates them again without decomposing (Forge's `full` flag).
#include <algorithm>
#include <set>

#include "armlint/evaluate_state_machine.hpp"
#include "clip_references.hpp"
#include "matrix_ops.hpp"

namespace armlint {

namespace {

using asm_eval::ClipWalk;

using trsr::Transformation;

// MathHelper.clamp(value, 0, 1): NaN passes through.
float clamp_progress(float value) {
    if (value < 0.0f) return 0.0f;
    if (value > 1.0f) return 1.0f;
    return value;
}

EvalResult<Transformation> joint_of(const ClipNode& node, const std::string& joint, float time,
                                    ClipWalk& walk);

EvalResult<Transformation> slerp_joint(const ClipNode& node, const std::string& joint, float time,
                                       ClipWalk& walk) {
    EvalResult<float> input = walk.time_value(node.values.at(0), time);
    if (!input) return input.error();
    EvalResult<Transformation> from = joint_of(node.clips.at(0), joint, *input, walk);
    if (!from) return from;
    EvalResult<Transformation> to = joint_of(node.clips.at(1), joint, *input, walk);
    if (!to) return to;
    EvalResult<float> progress = walk.time_value(node.values.at(1), time);
    if (!progress) return progress.error();
    const trsr::Components parts =
        trsr::slerp(from->parts(), to->parts(), clamp_progress(*progress));
    return Transformation{trsr::from_all_components(parts), parts};
}

EvalResult<Transformation> joint_of_form(const ClipNode& node, const std::string& joint, float time,
                                         ClipWalk& walk) {
    switch (node.form) {
        case ClipNode::Form::identity:
            return Transformation{identity_matrix(), std::nullopt};
        case ClipNode::Form::model: {
            const ClipPlay play = walk.resolve_model(node);
            if (play.plays_identity()) return Transformation{identity_matrix(), std::nullopt};
            return trsr::clip_joint_transformation(*play.clip, joint, time);
        }
        case ClipNode::Form::reference: {
            EvalResult<const ClipNode*> target = walk.open_reference(node.name);
            if (!target) return target.error();
            EvalResult<Transformation> result = joint_of(**target, joint, time, walk);
            walk.close_reference();
            return result;
        }
        case ClipNode::Form::apply: {
            EvalResult<float> at = walk.time_value(node.values.at(0), time);
            if (!at) return at.error();
            return joint_of(node.clips.at(0), joint, *at, walk);
        }
        case ClipNode::Form::trigger_positive:
            return joint_of(node.clips.at(0), joint, time, walk);
        case ClipNode::Form::slerp:
            return slerp_joint(node, joint, time, walk);
    }
    return Transformation{identity_matrix(), std::nullopt};
}

EvalResult<Transformation> joint_of(const ClipNode& node, const std::string& joint, float time,
                                    ClipWalk& walk) {
    if (auto error = walk.enter()) return *error;
    EvalResult<Transformation> result = joint_of_form(node, joint, time, walk);
    walk.leave();
    return result;
}

void collect_joints(const ClipNode& node, const ClipWalk& walk, std::set<std::string>& visited,
                    std::vector<std::string>& joints, std::size_t depth = 0) {
    if (depth >= kMaxEvaluationDepth) return;  // the evaluation reports the overflow
    if (node.form == ClipNode::Form::reference) {
        if (!visited.insert(node.name).second) return;
        if (const ClipNode* target = walk.context().machine.clip(node.name)) {
            collect_joints(*target, walk, visited, joints, depth + 1);
        }
        return;
    }
    if (node.form == ClipNode::Form::model) {
        const ClipPlay play = walk.resolve_model(node);
        if (play.plays_identity()) return;
        for (const JointClip& jc : play.clip->joint_clips) {
            if (std::find(joints.begin(), joints.end(), jc.joint) == joints.end()) {
                joints.push_back(jc.joint);
            }
        }
        return;
    }
    for (const ClipNode& child : node.clips)
        collect_joints(child, walk, visited, joints, depth + 1);
}

}  // namespace

EvalResult<Matrix4> clip_joint_matrix(const ClipNode& clip, const std::string& joint, float time,
                                      const MachineContext& context) {
    ClipWalk walk(context);
    EvalResult<Transformation> result = joint_of(clip, joint, time, walk);
    if (!result) return result.error();
    return result->matrix;
}

std::vector<std::string> clip_tree_joints(const ClipNode& clip, const MachineContext& context) {
    ClipWalk walk(context);
    std::set<std::string> visited;
    std::vector<std::string> joints;
    collect_joints(clip, walk, visited, joints);
    return joints;
}

}  // namespace armlint
