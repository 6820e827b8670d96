// The pose a clip tree plays at one ASM time (Clips: IClip.apply(joint).apply(time)). Forge first
// builds the joint clip, which resolves every `#name` reference on the way down, and only then
// evaluates the time values from the root to the leaf; errors come in that order here too.
#include <vector>

#include "armlint/evaluate_state_machine.hpp"
#include "clip_references.hpp"

namespace armlint {

namespace {

using asm_eval::ClipWalk;

// The leaf a tree plays and the time values between the root and it, outermost first.
struct PlayChain {
    const ClipNode* leaf = nullptr;  // identity or model
    std::vector<const TimeValue*> times;
};

EvalResult<PlayChain> resolve_chain(const ClipNode& node, ClipWalk& walk);

EvalResult<PlayChain> resolve_form(const ClipNode& node, ClipWalk& walk) {
    switch (node.form) {
        case ClipNode::Form::identity:
        case ClipNode::Form::model:
            return PlayChain{&node, {}};
        case ClipNode::Form::reference: {
            EvalResult<const ClipNode*> target = walk.open_reference(node.name);
            if (!target) return target.error();
            EvalResult<PlayChain> chain = resolve_chain(**target, walk);
            walk.close_reference();
            return chain;
        }
        case ClipNode::Form::apply: {
            EvalResult<PlayChain> child = resolve_chain(node.clips.at(0), walk);
            if (!child) return child;
            PlayChain chain = *child;
            chain.times.insert(chain.times.begin(), &node.values.at(0));
            return chain;
        }
        case ClipNode::Form::trigger_positive:
            return resolve_chain(node.clips.at(0), walk);
        case ClipNode::Form::slerp: {
            // Both children are built (and may fail) before the blend is computed; the slerp
            // is the leaf: its pose is per joint (clip_joint_matrix).
            for (const ClipNode& child : node.clips) {
                EvalResult<PlayChain> built = resolve_chain(child, walk);
                if (!built) return built;
            }
            return PlayChain{&node, {}};
        }
    }
    return PlayChain{&node, {}};
}

EvalResult<PlayChain> resolve_chain(const ClipNode& node, ClipWalk& walk) {
    if (auto error = walk.enter()) return *error;
    EvalResult<PlayChain> chain = resolve_form(node, walk);
    walk.leave();
    return chain;
}

}  // namespace

EvalResult<ClipPlay> play_clip(const ClipNode& clip, float time, const MachineContext& context) {
    ClipWalk walk(context);
    EvalResult<PlayChain> chain = resolve_chain(clip, walk);
    if (!chain) return chain.error();
    // The time values run (and may throw) whatever the leaf, an #identity one too.
    float clip_time = time;
    for (const TimeValue* value : chain->times) {
        EvalResult<float> next = walk.time_value(*value, clip_time);
        if (!next) return next.error();
        clip_time = *next;
    }
    if (chain->leaf->form == ClipNode::Form::slerp) {
        ClipPlay blend;
        blend.blend = chain->leaf;
        blend.time = clip_time;
        return blend;
    }
    if (chain->leaf->form != ClipNode::Form::model) return ClipPlay{};
    ClipPlay play = walk.resolve_model(*chain->leaf);
    play.time = clip_time;
    return play;
}

}  // namespace armlint
