// Walking a state machine's clip tree (internal to src/evaluate): `#name` clip references are
// looked up in the file's `clips` (Forge's ClipResolver; mod code cannot supply clips), and the
// references being followed are kept so that a cycle, which Forge follows until its stack
// overflows, is reported instead.
#pragma once

#include <string>
#include <vector>

#include "armlint/evaluate_state_machine.hpp"

namespace armlint::asm_eval {

class ClipWalk {
  public:
    explicit ClipWalk(const MachineContext& context) : context_(context) {}

    const MachineContext& context() const { return context_; }

    // Enters `node` (nesting or a reference); an error when too deep.
    std::optional<EvalError> enter();
    void leave() { --depth_; }

    // The clip `#name` names: an error for an unknown name or one already being followed.
    // On success the name stays open until close_reference().
    EvalResult<const ClipNode*> open_reference(const std::string& name);
    void close_reference() { open_.pop_back(); }

    // The armature clip a model reference plays, or nullptr (Forge plays the identity clip).
    ClipPlay resolve_model(const ClipNode& model) const;

    EvalResult<float> time_value(const TimeValue& value, float input) const {
        return evaluate_time_value(value, input, context_.machine, context_.custom);
    }

  private:
    const MachineContext& context_;
    std::vector<std::string> open_;
    std::size_t depth_ = 0;
};

EvalError state_machine_error(EvalErrorKind kind, std::string detail);

}  // namespace armlint::asm_eval
