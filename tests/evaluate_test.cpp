// Evaluation (MBJointClip.apply): one or more tests per bullet of forge-behaviour.md's
// "Evaluation" section. Expected floats are derived by hand from those rules and compared
// bit for bit (EXPECT_EQ on floats, bit patterns where the sign of zero matters).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "armlint/evaluate.hpp"

namespace armlint {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

Track track(Variable variable, Interpolation interpolation, std::vector<float> samples) {
    return Track{variable, interpolation, std::move(samples)};
}
Track linear(Variable variable, std::vector<float> samples) {
    return track(variable, Interpolation::linear, std::move(samples));
}
Track nearest(Variable variable, std::vector<float> samples) {
    return track(variable, Interpolation::nearest, std::move(samples));
}
JointClip joint_clip(std::vector<Track> tracks) {
    return JointClip{"j", std::move(tracks)};
}

float sample(const Track& t, bool loop, float time) {
    EvalResult<float> value = sample_variable(t, loop, time);
    EXPECT_TRUE(value.has_value()) << (value ? "" : value.error().message());
    return value ? *value : std::numeric_limits<float>::quiet_NaN();
}

Matrix4 matrix(const JointClip& clip, bool loop = true, float t = 0) {
    EvalResult<Matrix4> m = joint_transform(clip, loop, t);
    EXPECT_TRUE(m.has_value()) << (m ? "" : m.error().message());
    return m ? *m : Matrix4{};
}

std::uint32_t bits(float v) {
    return std::bit_cast<std::uint32_t>(v);
}

void expect_bits(const Matrix4& actual, const Matrix4& expected) {
    for (std::size_t i = 0; i < 16; ++i) {
        EXPECT_EQ(bits(actual[i]), bits(expected[i])) << "entry " << i << ": " << actual[i];
    }
}

// ---- "The time is wrapped first" ----

TEST(TimeWrap, WholeCyclesAreRemovedForEveryClip) {
    EXPECT_EQ(wrap_clip_time(1.0f), 0.0f);
    EXPECT_EQ(wrap_clip_time(2.5f), 0.5f);
    EXPECT_EQ(wrap_clip_time(-0.25f), 0.75f);
    EXPECT_EQ(wrap_clip_time(0.0f), 0.0f);
}

TEST(TimeWrap, NonLoopingClipJumpsBackToSampleZeroAtOne) {
    Track t = linear(Variable::offset_x, {10, 20});
    EXPECT_EQ(sample(t, false, 0.75f), 17.5f);  // 10*0.25 + 20*0.75
    EXPECT_EQ(sample(t, false, 1.0f), 10.0f);   // t=1 wraps to 0
    EXPECT_EQ(sample(t, false, 2.5f), 15.0f);
}

TEST(TimeWrap, TinyNegativeTimeWrapsToExactlyOneAndShowsTheLastSample) {
    // -1e-10 - floor(-1e-10) = 1 - 1e-10 in double, which narrows to 1.0f; then ts = 2,
    // s1 = clamp(2, 0, 1) = 1, progress 1: the non-looping clip shows its last sample.
    EXPECT_EQ(wrap_clip_time(-1e-10f), 1.0f);
    EXPECT_EQ(sample(linear(Variable::offset_x, {10, 20, 30}), false, -1e-10f), 30.0f);
}

// ---- length, ts, s1, progress, s2 ----

TEST(Segments, LinearInterpolatesBetweenNeighbours) {
    Track t = linear(Variable::offset_x, {0, 10, 20, 30});
    EXPECT_EQ(sample(t, true, 0.375f), 15.0f);    // length 4: ts 1.5, s1 1, p 0.5
    EXPECT_EQ(sample(t, false, 0.5f), 15.0f);     // length 3: ts 1.5
    EXPECT_EQ(sample(t, false, 0.875f), 26.25f);  // ts 2.625: 20*0.375 + 30*0.625
}

TEST(Segments, LoopingClipInterpolatesItsLastSegmentBackToSampleZero) {
    Track t = linear(Variable::offset_x, {0, 10, 20, 30});
    EXPECT_EQ(sample(t, true, 0.875f), 15.0f);  // s1 3, s2 wraps to 0: 30*0.5 + 0*0.5
}

TEST(Segments, LinearIsComputedAsAWeightedSumInFloat) {
    Track t = linear(Variable::offset_x, {0.1f, 0.7f});
    EXPECT_EQ(sample(t, false, 0.3f), 0.1f * (1.0f - 0.3f) + 0.7f * 0.3f);
}

TEST(Segments, NearestPicksTheSecondSampleFromProgressOneHalf) {
    Track t = nearest(Variable::offset_x, {0, 10, 20, 30});
    EXPECT_EQ(sample(t, true, 0.375f), 20.0f);  // progress exactly 0.5 is not < 0.5
    EXPECT_EQ(sample(t, true, 0.3f), 10.0f);    // ts = 1.2f, progress 0.2
}

// ---- one sample, empty samples ----

TEST(OneSample, NonLoopingLinearThrows) {
    EvalResult<float> value = sample_variable(linear(Variable::angle, {45}), false, 0.5f);
    ASSERT_FALSE(value.has_value());
    EXPECT_EQ(value.error().kind, EvalErrorKind::sample_out_of_bounds);
    EXPECT_EQ(value.error().variable, Variable::angle);
    EXPECT_NE(value.error().detail.find("samples[-1]"), std::string::npos);
}

TEST(OneSample, NonLoopingNearestWorks) {
    // length 0: s1 = clamp(0, 0, -1) = -1, progress 1, so nearest reads s2 = 0.
    EXPECT_EQ(sample(nearest(Variable::angle, {45}), false, 0.5f), 45.0f);
}

TEST(OneSample, LoopingIsConstant) {
    Track t = linear(Variable::offset_x, {2});
    EXPECT_EQ(sample(t, true, 0.0f), 2.0f);
    EXPECT_EQ(sample(t, true, 0.7f), 2.0f);  // 2*(1-0.7f) + 2*0.7f, both products exact
}

TEST(EmptySamples, EveryEvaluationThrows) {
    for (bool loop : {false, true}) {
        for (Interpolation i : {Interpolation::linear, Interpolation::nearest}) {
            EvalResult<float> value = sample_variable(track(Variable::scale, i, {}), loop, 0.5f);
            ASSERT_FALSE(value.has_value());
            EXPECT_EQ(value.error().kind, EvalErrorKind::sample_out_of_bounds);
        }
    }
}

TEST(EmptySamples, JointErrorNamesJointAndVariable) {
    JointClip clip{"lid", {linear(Variable::offset_x, {1, 2}), linear(Variable::scale, {})}};
    EvalResult<Matrix4> m = joint_transform(clip, false, 0.5f);
    ASSERT_FALSE(m.has_value());
    EXPECT_EQ(m.error().joint, "lid");
    EXPECT_EQ(m.error().variable, Variable::scale);
    EXPECT_EQ(m.error().message().rfind("joint 'lid', variable scale: ", 0), 0u);
}

// ---- angles ----

TEST(Angle, LinearTakesTheShortestPathWithoutNormalising) {
    Track t = linear(Variable::angle, {350, 10});
    EXPECT_EQ(sample(t, false, 0.5f), 360.0f);   // diff = ((-340 % 360) + 540) % 360 - 180 = 20
    EXPECT_EQ(sample(t, false, 0.75f), 365.0f);  // on its way to 370
    EXPECT_EQ(sample(linear(Variable::angle, {10, 350}), false, 0.5f), 0.0f);  // diff -20
}

TEST(Angle, ExactHalfTurnGoesNegative) {
    EXPECT_EQ(sample(linear(Variable::angle, {0, 180}), false, 0.5f), -90.0f);  // diff -180
}

TEST(Angle, NearestAnglesAreNotWrapped) {
    EXPECT_EQ(sample(nearest(Variable::angle, {350, 10}), false, 0.75f), 10.0f);
}

// ---- axis-angle rotation ----

TEST(Rotation, AngleUsesJava8ToRadians) {
    EvalResult<JointPose> pose =
        evaluate_joint_clip(joint_clip({nearest(Variable::angle, {90})}), true, 0);
    ASSERT_TRUE(pose.has_value());
    EXPECT_EQ(bits(pose->angle_radians), 0x3fc90fdbu);  // (float)(90.0 / 180.0 * PI)
    EXPECT_EQ(pose->track_values[static_cast<std::size_t>(Variable::angle)], 90.0f);
}

TEST(Rotation, QuarterTurnAboutZMatchesVecmathBitForBit) {
    // w = z = (float)cos/sin(0.78539818...) = 0x3f3504f3; m00 = 1 - 2*z*z = 2^-24,
    // m10 = 2*w*z = 0.99999994; then T(0.5)·M·T(-0.5) puts 0.99999994 into m03.
    Matrix4 m =
        matrix(joint_clip({nearest(Variable::axis_z, {1}), nearest(Variable::angle, {90})}));
    const float tiny = 5.9604645e-08f;
    const float almost_one = 0.99999994f;
    expect_bits(m,
                {tiny, -almost_one, 0, almost_one, almost_one, tiny, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});
}

TEST(Rotation, AxisIsNormalised) {
    Matrix4 unit =
        matrix(joint_clip({nearest(Variable::axis_y, {1}), nearest(Variable::angle, {30})}));
    Matrix4 longer =
        matrix(joint_clip({nearest(Variable::axis_y, {2}), nearest(Variable::angle, {30})}));
    expect_bits(longer, unit);
    EXPECT_NE(unit, identity_matrix());
}

TEST(Rotation, AxisShorterThanOneMillionthIgnoresTheAngle) {
    Matrix4 no_axis = matrix(joint_clip({nearest(Variable::angle, {90})}));
    Matrix4 tiny_axis =
        matrix(joint_clip({nearest(Variable::axis_x, {1e-7f}), nearest(Variable::angle, {90})}));
    EXPECT_EQ(no_axis, identity_matrix());
    EXPECT_EQ(tiny_axis, identity_matrix());
}

TEST(Rotation, AxisWithoutAngleIsTheIdentity) {
    EXPECT_EQ(matrix(joint_clip({nearest(Variable::axis_z, {1})})), identity_matrix());
}

// ---- later variables overwrite earlier ones per component ----

TEST(Overwrite, ScaleThenScaleXKeepsScaleXOnX) {
    auto pose = evaluate_joint_clip(
        joint_clip({nearest(Variable::scale, {2}), nearest(Variable::scale_x, {3})}), true, 0);
    ASSERT_TRUE(pose.has_value());
    EXPECT_EQ(pose->scale, (std::array<float, 3>{3, 2, 2}));
}

TEST(Overwrite, ScaleXThenScaleSetsAllAxes) {
    auto pose = evaluate_joint_clip(
        joint_clip({nearest(Variable::scale_x, {3}), nearest(Variable::scale, {2})}), true, 0);
    ASSERT_TRUE(pose.has_value());
    EXPECT_EQ(pose->scale, (std::array<float, 3>{2, 2, 2}));
}

// ---- composition, pivot, blockCenterToCorner ----

TEST(Composition, TranslationIsNotAffectedByScale) {
    // T(1,0,0)·S(2), then T(0.5)·M·T(-0.5): m03 = 2*-0.5 + 1.5 = 0.5, m13 = m23 = 2*-0.5 + 0.5.
    Matrix4 m =
        matrix(joint_clip({nearest(Variable::offset_x, {1}), nearest(Variable::scale, {2})}));
    expect_bits(m, {2, 0, 0, 0.5f, 0, 2, 0, -0.5f, 0, 0, 2, -0.5f, 0, 0, 0, 1});
}

TEST(Composition, RotationIsAppliedAfterScale) {
    // (R·S)[1][0] = R10 * sx and (R·S)[0][1] = R01 * sy, with R01 = -R10 for a z rotation.
    Matrix4 m = matrix(joint_clip({nearest(Variable::axis_z, {1}), nearest(Variable::angle, {90}),
                                   nearest(Variable::scale_x, {2})}));
    EXPECT_EQ(m[4], -2.0f * m[1]);
}

TEST(Pivot, OriginComponentsMoveThePivotFromTheBlockCentre) {
    // p = (1 - 0.5, 0, 0): scaling by 2 about (1, 0.5, 0.5) in corner space.
    Matrix4 m =
        matrix(joint_clip({nearest(Variable::scale, {2}), nearest(Variable::origin_x, {1})}));
    expect_bits(m, {2, 0, 0, -1, 0, 2, 0, -0.5f, 0, 0, 2, -0.5f, 0, 0, 0, 1});
}

TEST(Pivot, PoseKeepsOriginMinusOneHalf) {
    auto pose = evaluate_joint_clip(joint_clip({nearest(Variable::origin_y, {0.40625f})}), true, 0);
    ASSERT_TRUE(pose.has_value());
    EXPECT_EQ(pose->pivot, (std::array<float, 3>{0, -0.09375f, 0}));
}

// ---- identity shortcuts ----

TEST(IdentityShortcuts, IdentityResultKeepsNegativeZeroTranslation) {
    for (const JointClip& clip : {joint_clip({}), joint_clip({linear(Variable::offset_x, {0, 0})}),
                                  joint_clip({nearest(Variable::origin_z, {0.5f})})}) {
        Matrix4 m = matrix(clip, false, 0.25f);
        EXPECT_EQ(m, identity_matrix());  // == treats -0 as 0
        EXPECT_TRUE(std::signbit(m[3]));
        EXPECT_TRUE(std::signbit(m[7]));
        EXPECT_TRUE(std::signbit(m[11]));
        EXPECT_FALSE(std::signbit(m[1]));
    }
}

TEST(IdentityShortcuts, PivotThatCancelsOutGivesPositiveZero) {
    // T(p)·T(-p) is really multiplied: -0.5 + 0.5 = +0, and the result is the identity.
    Matrix4 m = matrix(joint_clip({nearest(Variable::origin_x, {1})}));
    EXPECT_EQ(m, identity_matrix());
    EXPECT_FALSE(std::signbit(m[3]));
    EXPECT_FALSE(std::signbit(m[7]));
}

TEST(IdentityShortcuts, JointWithoutJointClipGetsPlainIdentity) {
    Clip clip{"c", true, {joint_clip({nearest(Variable::offset_x, {1})})}, {}};
    EvalResult<Matrix4> m = clip_joint_transform(clip, "not_animated", 0.5f);
    ASSERT_TRUE(m.has_value());
    expect_bits(*m, identity_matrix());
}

// ---- non-finite samples ----

TEST(NonFinite, NaNSampleMakesTheWholeMatrixNaN) {
    Matrix4 m = matrix(joint_clip({nearest(Variable::offset_y, {std::nanf("")})}));
    for (float entry : m)
        EXPECT_TRUE(std::isnan(entry));
}

TEST(NonFinite, InfiniteTranslationKeepsOnlyItsOwnEntry) {
    Matrix4 m = matrix(joint_clip({nearest(Variable::offset_x, {kInf})}));
    EXPECT_EQ(m[3], kInf);
    for (std::size_t i = 0; i < 16; ++i) {
        if (i != 3) {
            EXPECT_TRUE(std::isnan(m[i])) << i;
        }
    }
}

TEST(NonFinite, LinearTowardsInfinityIsNaNAtProgressZero) {
    EXPECT_TRUE(std::isnan(sample(linear(Variable::offset_x, {0, kInf}), false, 0.0f)));  // inf*0
}

// ---- clip init ----

TEST(ClipInit, DuplicateVariableFailsTheWholeClip) {
    Clip clip{"c",
              true,
              {JointClip{"a", {nearest(Variable::offset_x, {1})}},
               JointClip{"b", {nearest(Variable::angle, {1}), nearest(Variable::angle, {2})}}},
              {}};
    std::optional<EvalError> error = clip_init_error(clip);
    ASSERT_TRUE(error.has_value());
    EXPECT_EQ(error->kind, EvalErrorKind::duplicate_variable);
    EXPECT_EQ(error->clip, "c");
    EXPECT_EQ(error->joint, "b");
    EvalResult<Matrix4> healthy_joint = clip_joint_transform(clip, "a", 0);
    ASSERT_FALSE(healthy_joint.has_value());
    EXPECT_EQ(healthy_joint.error().kind, EvalErrorKind::duplicate_variable);
}

TEST(ClipInit, SameVariableInDifferentJointsIsFine) {
    Clip clip{"c",
              true,
              {JointClip{"a", {nearest(Variable::angle, {1})}},
               JointClip{"b", {nearest(Variable::angle, {2})}}},
              {}};
    EXPECT_FALSE(clip_init_error(clip).has_value());
}

}  // namespace
}  // namespace armlint
