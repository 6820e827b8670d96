#include "clip_references.hpp"

#include <algorithm>

namespace armlint::asm_eval {

EvalError state_machine_error(EvalErrorKind kind, std::string detail) {
    EvalError error;
    error.kind = kind;
    error.detail = std::move(detail);
    return error;
}

std::optional<EvalError> ClipWalk::enter() {
    if (depth_ >= kMaxEvaluationDepth) {
        return state_machine_error(EvalErrorKind::stack_overflow,
                                   "clips nested deeper than armlint follows (" +
                                       std::to_string(kMaxEvaluationDepth) +
                                       "): Forge's stack may overflow (StackOverflowError)");
    }
    ++depth_;
    return std::nullopt;
}

EvalResult<const ClipNode*> ClipWalk::open_reference(const std::string& name) {
    if (std::find(open_.begin(), open_.end(), name) != open_.end()) {
        std::string path;
        for (const std::string& open : open_)
            path += "#" + open + " -> ";
        return state_machine_error(EvalErrorKind::stack_overflow,
                                   "clip reference cycle " + path + "#" + name +
                                       ": Forge recurses until StackOverflowError");
    }
    const ClipNode* clip = context_.machine.clip(name);
    if (clip == nullptr) {
        return state_machine_error(
            EvalErrorKind::unresolved_clip,
            "Couldn't resolve clip " + name + ": Forge throws IllegalArgumentException");
    }
    open_.push_back(name);
    return clip;
}

ClipPlay ClipWalk::resolve_model(const ClipNode& model) const {
    ClipPlay play;
    play.model = &model;
    if (context_.armatures) play.armature = context_.armatures(model.location);
    if (play.armature == nullptr) return play;
    // Gson binds the armature's `clips` object to a map: of equal names the last one wins.
    for (const Clip& clip : play.armature->clips) {
        if (clip.name == model.name) play.clip = &clip;
    }
    return play;
}

}  // namespace armlint::asm_eval
