// Forge-exact evaluation of an Armature: what Forge 1.12.2's ModelBlockAnimation computes at
// render time (MBJointClip.apply, getPartTransform, MBClip.pastEvents), bit for bit in float32.
//
// Every case where Forge throws (or never returns) is an EvalError value, never UB. No I/O here.
// The rules reproduced are the "Evaluation", "Element blending" and "Event firing" sections of
// forge-behaviour.md; the source files under src/evaluate/ cite them.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "armlint/armature.hpp"

namespace armlint {

// What failed, named after the Java exception and the stage where Forge hits it.
enum class EvalErrorKind : std::uint8_t {
    sample_out_of_bounds,     // ArrayIndexOutOfBoundsException in MBJointClip.apply (evaluation)
    duplicate_variable,       // IllegalArgumentException in MBClip.initialize (clip use)
    empty_weights,            // ArrayIndexOutOfBoundsException in getPartTransform (render bake)
    duplicate_element_index,  // IllegalArgumentException in getJoint (bake)
    poll_hangs,               // pastEvents spins forever on a stuck float counter ("Hang")
    poll_never_ends,          // pastEvents' iterator cycles through the events forever
    unknown_clip,             // a request names a clip the armature does not have
    // Animation state machines (evaluate_state_machine.hpp, asm-behaviour.md §3):
    unresolved_parameter,  // IllegalArgumentException "Couldn't resolve parameter value <name>"
    unresolved_clip,       // IllegalArgumentException "Couldn't resolve clip <name>"
    missing_argument,      // IndexOutOfBoundsException: fewer arguments than operator characters
    stack_overflow,        // StackOverflowError: a reference cycle (clips or parameters)
    unknown_state,         // IllegalStateException "unknown state: X" (a !transition: target)
    no_transition,         // IllegalArgumentException "no transition from current clip ..."
    // Not a Forge failure: Forge computes a value here that armlint does not reproduce yet
    // (none at present: slerp was the last). Never replaced by a made-up number.
    not_evaluated,
};
std::string_view eval_error_kind_name(EvalErrorKind kind);

struct EvalError {
    EvalErrorKind kind = EvalErrorKind::sample_out_of_bounds;
    std::string clip;                  // empty when not known at the point of failure
    std::string joint;                 // empty when not known / not joint related
    std::optional<Variable> variable;  // the track that failed, when one did
    std::optional<std::int32_t> element_index;
    std::string detail;  // what Forge does, in one sentence

    // "clip 'c', joint 'j', variable angle: <detail>" (only the known parts).
    std::string message() const;
};

// A value or the error Forge would raise instead (std::expected is C++23).
template <typename T>
class EvalResult {
  public:
    EvalResult(T value) : state_(std::move(value)) {}          // NOLINT: implicit on purpose
    EvalResult(EvalError error) : state_(std::move(error)) {}  // NOLINT: implicit on purpose

    bool has_value() const { return state_.index() == 0; }
    explicit operator bool() const { return has_value(); }
    const T& value() const { return std::get<0>(state_); }
    const T& operator*() const { return value(); }
    const T* operator->() const { return &value(); }
    const EvalError& error() const { return std::get<1>(state_); }

  private:
    std::variant<T, EvalError> state_;
};

// vecmath Matrix4f, row-major: m[row * 4 + column] holds m<row><column>, so the translation
// column is m[3], m[7], m[11].
using Matrix4 = std::array<float, 16>;
Matrix4 identity_matrix();

// ---- Evaluation (MBJointClip.apply) ----

// `t -= Math.floor(t)`, computed in double and narrowed once as Java's compound assignment does.
float wrap_clip_time(float t);

// The value of one track at clip time t (t is wrapped first, as apply() does).
EvalResult<float> sample_variable(const Track& track, bool loop, float t);

// What one joint clip builds at t before composing the matrix.
struct JointPose {
    // The sampled value of each variable a track animates (angle in degrees, origin as written).
    std::array<std::optional<float>, kVariableCount> track_values{};
    // The components Forge fills from them; later tracks overwrite per component.
    std::array<float, 3> translation{0, 0, 0};
    std::array<float, 3> scale{1, 1, 1};
    std::array<float, 3> axis{0, 0, 0};
    float angle_radians = 0;              // (float) Math.toRadians(angle)
    std::array<float, 3> pivot{0, 0, 0};  // origin - 0.5f for each origin track, else 0
};

EvalResult<JointPose> evaluate_joint_clip(const JointClip& joint_clip, bool loop, float t);

// T(offset)·R·S, pivoted and moved to block corner, with TRSRTransformation's identity shortcuts.
Matrix4 pose_matrix(const JointPose& pose);

// evaluate_joint_clip followed by pose_matrix.
EvalResult<Matrix4> joint_transform(const JointClip& joint_clip, bool loop, float t);

// ---- Clip use (MBClip) ----

// The exception MBClip.initialize throws for this clip, if any (it then fails on every use).
std::optional<EvalError> clip_init_error(const Clip& clip);

const JointClip* find_joint_clip(const Clip& clip, std::string_view joint);

// MBClip.apply(joint).apply(t): the clip must initialise; a joint without a joint clip gets
// the identity (with +0 translation, unlike an animated joint that ends at identity).
EvalResult<Matrix4> clip_joint_transform(const Clip& clip, std::string_view joint, float t);

// ---- Element blending (getPartTransform) ----

// Every element index that appears in any joint, ascending, without repeats.
std::vector<std::int32_t> element_indices(const Armature& armature);

// Σ w·M / Σ w over the joints holding the element that are not exactly identity at t;
// std::nullopt when Forge returns null (element drawn untransformed).
EvalResult<std::optional<Matrix4>> element_transform(const Armature& armature, const Clip& clip,
                                                     std::int32_t element_index, float t);

// ---- Event firing (pastEvents) ----

// Float.compare: -0 < +0, NaN equals itself and is above +Infinity.
int java_float_compare(float a, float b);

// MBClip.initialize's event map: ascending by Float.compare, equal times collapsed (later wins).
struct StoredEvent {
    float time = 0;
    std::string text;
    float offset = 0;
};
std::vector<StoredEvent> stored_events(const Clip& clip);

struct FiredEvent {
    std::string text;
    float offset = 0;
};

// The events pastEvents(last_poll_time, time) returns, newest first.
EvalResult<std::vector<FiredEvent>> past_events(const Clip& clip, float last_poll_time, float time);

// For each event of `clip` (Clip::events order), whether some pastEvents poll can fire it,
// decided by polling the clip's events over the windows that could (event_reach.cpp). False
// only for an event time in [0, 1] that none fires, such as exactly 1 in a clip that does not
// loop. Non-finite and out-of-range times, an event a later one of the same time replaces, and
// every event of a clip with more than kMaxReachEvents events count as reachable.
inline constexpr std::size_t kMaxReachEvents = 64;
std::vector<bool> reachable_events(const Clip& clip);

}  // namespace armlint
