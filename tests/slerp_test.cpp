// `slerp` as Forge evaluates it (Clips.SlerpClip, TRSRTransformation.slerp): both sides at
// input(t), each joint's transformation decomposed, interpolated and multiplied back.
#include <gtest/gtest.h>

#include <cmath>

#include "armlint/evaluate_state_machine.hpp"
#include "support/state_machines.hpp"

namespace armlint {
namespace {

using namespace armlint::testing;

// `turn`: joint j rotates about an oblique axis, moves, scales and pivots (every part of a
// TRSRTransformation is exercised); `spin`: j turns 0 -> 90 degrees about z around the block
// centre; `still`: j at angle 0 (looping: one linear sample is a constant).
Armature armature() {
    auto linear = [](Variable v, std::vector<float> samples) {
        return Track{v, Interpolation::linear, std::move(samples)};
    };
    // One sample: `nearest`, or a non-looping clip throws (forge-behaviour.md, "Evaluation").
    auto fixed = [](Variable v, float sample) {
        return Track{v, Interpolation::nearest, {sample}};
    };
    Clip turn{
        "turn",
        true,
        {JointClip{"j",
                   {linear(Variable::axis_x, {1}), linear(Variable::axis_y, {0.5f}),
                    linear(Variable::angle, {0, 120, 250}), linear(Variable::offset_y, {0, 0.25f}),
                    linear(Variable::scale_x, {1, 1.5f}), linear(Variable::origin_z, {0.1f})}}},
        {}};
    Clip spin{"spin",
              false,
              {JointClip{"j", {fixed(Variable::axis_z, 1), linear(Variable::angle, {0, 90})}}},
              {}};
    Clip still{"still",
               true,
               {JointClip{"j", {fixed(Variable::axis_z, 1), fixed(Variable::angle, 0)}}},
               {}};
    Clip slide{"slide", true, {JointClip{"j", {linear(Variable::offset_x, {0, 1})}}}, {}};
    return Armature{{Joint{"j", {JointElement{0, {1.0f}}}}}, {turn, spin, still, slide}};
}

struct Fixture {
    StateMachine machine;
    CustomParameters custom;
    Armature arm = armature();
    MachineContext context() const {
        return MachineContext{machine, custom, [this](const std::string& location) {
                                  return location == "mod:block/x" ? &arm : nullptr;
                              }};
    }
    Matrix4 joint(const ClipNode& clip, float t) const {
        EvalResult<Matrix4> m = clip_joint_matrix(clip, "j", t, context());
        EXPECT_TRUE(m.has_value()) << (m ? "" : m.error().message());
        return m ? *m : Matrix4{};
    }
};

// Forge's decomposition is approximate (a fast inverse square root, five Jacobi sweeps), so a
// matrix comes back from decomposition and recomposition within a few float ulps, not exactly.
void expect_near(const Matrix4& actual, const Matrix4& expected, float tolerance,
                 const std::string& what) {
    for (std::size_t i = 0; i < 16; ++i) {
        EXPECT_NEAR(actual[i], expected[i], tolerance) << what << ", entry m" << i / 4 << i % 4;
    }
}

constexpr float kTolerance = 2e-6f;

TEST(Slerp, AClipWithItselfIsTheClipAtEveryProgress) {
    Fixture f;
    const ClipNode turn = model_clip("mod:block/x", "turn");
    for (float t : {0.0f, 0.1f, 0.3f, 0.5f, 0.77f}) {
        const Matrix4 clip = f.joint(turn, t);
        for (float progress : {-1.0f, 0.0f, 0.25f, 0.5f, 0.9f, 1.0f, 2.0f}) {
            const ClipNode blend = slerp(turn, turn, identity_value(), number(progress));
            expect_near(f.joint(blend, t), clip, kTolerance,
                        "t=" + std::to_string(t) + " progress " + std::to_string(progress));
        }
    }
}

TEST(Slerp, ProgressZeroAndOneAreFromAndTo) {
    Fixture f;
    const ClipNode turn = model_clip("mod:block/x", "turn");
    const ClipNode spin = model_clip("mod:block/x", "spin");
    for (float t : {0.2f, 0.6f}) {
        expect_near(f.joint(slerp(turn, spin, identity_value(), number(0)), t), f.joint(turn, t),
                    kTolerance, "progress 0");
        expect_near(f.joint(slerp(turn, spin, identity_value(), number(1)), t), f.joint(spin, t),
                    kTolerance, "progress 1");
    }
    // The progress is clamped to [0, 1] (MathHelper.clamp) and read at the slerp's own time.
    expect_near(f.joint(slerp(turn, spin, identity_value(), identity_value()), 1.5f),
                f.joint(spin, 1.5f), kTolerance, "progress 1.5 clamps to 1");
    expect_near(f.joint(slerp(turn, spin, identity_value(), number(7)), 0.5f), f.joint(spin, 0.5f),
                kTolerance, "progress 7 clamps to 1");
}

// By hand: `spin` at clip time 0.5 is 45 degrees about z around the block centre, whose
// translation is (0.5, 0.5, 0.5) - Rz(45)·(0.5, 0.5, 0.5) = (0.5, 0.5 - 0.5·√2, 0); `still` is
// the identity. Halfway, the rotation is slerped to 22.5 degrees and the translation lerped to
// half of that: (0.25, (0.5 - 0.5·√2) / 2, 0) = (0.25, -0.10355339, 0).
TEST(Slerp, HalfwayBetweenNoTurnAndAnEighthTurnIsASixteenthTurn) {
    Fixture f;
    const ClipNode blend = slerp(model_clip("mod:block/x", "still"),
                                 model_clip("mod:block/x", "spin"), identity_value(), number(0.5f));
    const float c = 0.92387953f;  // cos(22.5°)
    const float s = 0.38268343f;  // sin(22.5°)
    const Matrix4 expected = {c, -s, 0, 0.25f, s, c, 0, -0.10355339f, 0, 0, 1, 0, 0, 0, 0, 1};
    expect_near(f.joint(blend, 0.5f), expected, kTolerance, "a sixteenth turn");
}

// By hand, Forge's quirk: `slide` at 0 is the identity pose with no axis, which passes every
// compose()/blockCenterToCorner() shortcut, so Forge slerps its own parts: the rotation is the
// all-zero quaternion (AxisAngle4f without an axis). Quat4f.interpolate from it (dot 0, so
// om = π/2) gives sin(π/4)·q: the quarter-turn's q = (0, 0, sin 22.5°, cos 22.5°) scaled by
// 0.70710678, whose matrix is no rotation: m00 = 1 - 2z² = 0.8535534, m01 = -2wz = -0.35355339.
// The translation is half the spin's (0.5, -0.20710678, 0) as above.
TEST(Slerp, ARotationlessIdentityPoseBlendsAsTheZeroQuaternion) {
    Fixture f;
    const ClipNode blend = slerp(model_clip("mod:block/x", "slide"),
                                 model_clip("mod:block/x", "spin"), identity_value(), number(0.5f));
    // `slide` is sampled at 0 (its offset is 0 there), `spin` at 0.5: the input maps both.
    const ClipNode at_half = slerp(apply(model_clip("mod:block/x", "slide"), number(0)),
                                   apply(model_clip("mod:block/x", "spin"), number(0.5f)),
                                   identity_value(), number(0.5f));
    const Matrix4 expected = {0.8535534f,  -0.35355339f,
                              0,           0.25f,
                              0.35355339f, 0.8535534f,
                              0,           -0.10355339f,
                              0,           0,
                              1,           0,
                              0,           0,
                              0,           1};
    expect_near(f.joint(at_half, 0.0f), expected, kTolerance, "from the zero quaternion");
    // Not a 22.5-degree rotation, which a decomposed identity would have given.
    EXPECT_GT(std::fabs(f.joint(at_half, 0.0f)[0] - 0.92387953f), 0.05f);
    EXPECT_TRUE(f.joint(blend, 0.0f) != f.joint(blend, 0.5f));
}

TEST(Slerp, ErrorsOfEitherSideAndOfItsTimesAreForges) {
    Fixture f;
    const ClipNode turn = model_clip("mod:block/x", "turn");
    EvalResult<Matrix4> missing =
        clip_joint_matrix(slerp(turn, turn, parameter("nope"), number(0)), "j", 0, f.context());
    ASSERT_FALSE(missing.has_value());
    EXPECT_NE(missing.error().message().find("Couldn't resolve parameter value nope"),
              std::string::npos);
    // A missing model side and #identity are the identity: the blend only moves halfway.
    const ClipNode half =
        slerp(model_clip("mod:block/none", "c"), turn, identity_value(), number(0.5f));
    const Matrix4 m = f.joint(half, 0.5f);
    EXPECT_NE(m, f.joint(turn, 0.5f));
    EXPECT_NE(m, identity_matrix());
}

}  // namespace
}  // namespace armlint
