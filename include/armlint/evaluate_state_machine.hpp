// Forge-exact evaluation of an animation state machine (AnimationStateMachine, Clips, TimeValues;
// ../shared/asm-behaviour.md §2 and §3): time values in float32, the pose a state's clip tree
// plays at an ASM time, the events of a poll and the `!transition:` events they trigger.
//
// Every Forge exception is an EvalError value (evaluate.hpp), never UB and never unbounded
// recursion: reference cycles are Forge's StackOverflowError. A slerp blends per joint
// (clip_joint_matrix: TRSRTransformation.slerp in float32, as Forge computes it).
// No I/O here: model clips reach their armature through a resolver the caller supplies.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "armlint/armature.hpp"
#include "armlint/evaluate.hpp"
#include "armlint/state_machine.hpp"

namespace armlint {

// The parameters the mod's code passes to loadASM (e.g. click_time=2.5), as constants. The
// file's own `parameters` win a name clash, as in Forge.
using CustomParameters = std::map<std::string, float, std::less<>>;

// The armature of a model clip reference's location (the text before the last '@', as written),
// or nullptr when Forge finds no model or armature there: it then plays the identity clip.
using ArmatureResolver = std::function<const Armature*(const std::string& location)>;

struct MachineContext {
    const StateMachine& machine;
    const CustomParameters& custom;
    ArmatureResolver armatures;  // may be empty: every model clip is then missing
};

// Deeper than this, armlint stops with stack_overflow (Forge's Java stack would too, somewhere;
// a reference cycle reaches it first in Java and is reported as a cycle here).
inline constexpr std::size_t kMaxEvaluationDepth = 1024;

// ITimeValue.apply(input) in float32. `#name` is the file's parameter, else the custom one.
EvalResult<float> evaluate_time_value(const TimeValue& value, float input,
                                      const StateMachine& machine, const CustomParameters& custom);

// What a clip tree plays at one time: the identity clip, an armature clip at a clip time, or a
// slerp blend. apply, trigger_positive and #references have one child, so a tree plays one leaf
// unless it reaches a slerp, whose pose is per joint (clip_joint_matrix).
struct ClipPlay {
    const ClipNode* model = nullptr;     // the model clip reached; nullptr: an #identity clip
    const Armature* armature = nullptr;  // model: its armature, nullptr when Forge finds none
    const Clip* clip = nullptr;          // model: the clip, nullptr when missing (identity)
    const ClipNode* blend = nullptr;     // the outermost slerp reached, if any
    float time = 0;                      // model: the armature clip's time; blend: the slerp's
    bool plays_identity() const { return clip == nullptr && blend == nullptr; }
    bool plays_blend() const { return blend != nullptr; }
};

// IClip.apply(joint).apply(time) for the tree `clip`: references are resolved first (as Forge
// does when it builds the joint clip), then the time values from the root down.
EvalResult<ClipPlay> play_clip(const ClipNode& clip, float time, const MachineContext& context);

// IClip.apply(joint).apply(time): the matrix of `joint` a clip tree plays at `time`, slerps
// blended (both sides at input(t), by clamp(progress(t), 0, 1)). A joint no clip animates, a
// missing model clip and #identity give the identity.
EvalResult<Matrix4> clip_joint_matrix(const ClipNode& clip, const std::string& joint, float time,
                                      const MachineContext& context);

// The joints that the armature clips a tree can play animate, in order of first appearance.
std::vector<std::string> clip_tree_joints(const ClipNode& clip, const MachineContext& context);

// IClip.pastEvents(last, now), newest first (ascending offset), as Forge's merge orders them.
EvalResult<std::vector<FiredEvent>> clip_events(const ClipNode& clip, float last_poll_time,
                                                float time, const MachineContext& context);

// A state is usable when it is listed in `states` and is a key of `clips`.
bool usable_state(const StateMachine& machine, const std::string& name);

// One AnimationStateMachine.apply(time) poll from `state`: the events, then the `!` events
// handled oldest first (a `!transition:` may change the state; another `!` is logged, dropped).
struct StateEvent {
    enum class Effect : unsigned char {
        for_mod,      // reaches the mod's handleEvents
        transition,   // `!transition:NAME`, performed
        dropped,      // another `!` event: Forge logs "Unknown special event" and drops it
        failed,       // the `!transition:` that threw (StatePoll::error); later ones never run
        not_reached,  // a `!` event newer than the one that threw
    };
    FiredEvent event;
    Effect effect = Effect::for_mod;
    std::string target;  // transition, failed: NAME
};

struct StatePoll {
    std::vector<StateEvent> events;  // newest first, as the clip tree returns them
    std::string state_after;         // the state after the transitions that succeeded
    std::optional<EvalError> error;  // the events could not be computed, or a transition threw
};

StatePoll poll_state(const std::string& state, float last_poll_time, float time,
                     const MachineContext& context);

}  // namespace armlint
