// Element blending (getPartTransform): one or more tests per bullet of forge-behaviour.md's
// "Element blending" section. Joint matrices here are pure translations along x: offset_x = v
// gives the identity with m03 = v exactly (T(0.5)·T(v)·T(-0.5): -0.5 + (v + 0.5)), so every
// blended entry below is exact arithmetic on small binary fractions.
#include <gtest/gtest.h>

#include <bit>

#include "armlint/evaluate.hpp"

namespace armlint {
namespace {

Joint joint(std::string name, std::vector<float> weights, std::int32_t element_index = 0) {
    return Joint{std::move(name), {JointElement{element_index, std::move(weights)}}};
}

JointClip shift_x(std::string joint_name, float offset) {
    return JointClip{std::move(joint_name),
                     {Track{Variable::offset_x, Interpolation::nearest, {offset}}}};
}

Matrix4 translation_x(float x) {
    Matrix4 m = identity_matrix();
    m[3] = x;
    return m;
}

std::optional<Matrix4> blend(const Armature& armature, std::int32_t element_index = 0) {
    EvalResult<std::optional<Matrix4>> m =
        element_transform(armature, armature.clips.front(), element_index, 0.5f);
    EXPECT_TRUE(m.has_value()) << (m ? "" : m.error().message());
    return m ? *m : std::nullopt;
}

void expect_bits(const std::optional<Matrix4>& actual, const Matrix4& expected) {
    ASSERT_TRUE(actual.has_value());
    for (std::size_t i = 0; i < 16; ++i) {
        EXPECT_EQ(std::bit_cast<std::uint32_t>((*actual)[i]),
                  std::bit_cast<std::uint32_t>(expected[i]))
            << "entry " << i << ": " << (*actual)[i];
    }
}

Armature two_joints(std::vector<float> weight_a, float offset_a, std::vector<float> weight_b,
                    float offset_b) {
    Armature armature;
    armature.joints = {joint("a", std::move(weight_a)), joint("b", std::move(weight_b))};
    armature.clips = {Clip{"clip", true, {shift_x("a", offset_a), shift_x("b", offset_b)}, {}}};
    return armature;
}

TEST(Blend, JointMatricesAreAveragedNotComposed) {
    // (T(1) + T(3)) * (1/2) = T(2); a composition would translate by 4.
    expect_bits(blend(two_joints({1}, 1, {1}, 3)), translation_x(2));
}

TEST(Blend, WeightsScaleEachMatrixBeforeDividingByTheirSum) {
    // m00 = (1 + 3) * 0.25 = 1, m03 = (1 + 3*3) * 0.25 = 2.5.
    expect_bits(blend(two_joints({1}, 1, {3}, 3)), translation_x(2.5f));
}

TEST(Blend, OnlyTheFirstWeightIsUsed) {
    expect_bits(blend(two_joints({1, 100}, 1, {1, -7}, 3)), translation_x(2));
}

TEST(Blend, IdentityJointIsSkippedAndItsWeightNotCounted) {
    // a is exactly the identity (offset 0): 0.25 * T(3) * (1 / 0.25) applies b in full.
    expect_bits(blend(two_joints({1}, 0, {0.25f}, 3)), translation_x(3));
}

TEST(Blend, JointWithoutJointClipIsAtIdentityAndSkipped) {
    Armature armature;
    armature.joints = {joint("still", {1}), joint("moving", {0.25f})};
    armature.clips = {Clip{"clip", true, {shift_x("moving", 3)}, {}}};
    expect_bits(blend(armature), translation_x(3));
}

TEST(Blend, LoneWeightTwoBehavesLikeOne) {
    Armature armature;
    armature.joints = {joint("a", {2})};
    armature.clips = {Clip{"clip", true, {shift_x("a", 3)}, {}}};
    expect_bits(blend(armature), translation_x(3));  // 2 * T(3) * 0.5
}

TEST(Blend, WeightSumAtOrBelowThresholdLeavesTheElementUntransformed) {
    for (float weight : {0.0f, -1.0f, 1e-5f}) {
        // (double) 1e-5f = 9.9999997e-06 is not > 1e-5 either.
        Armature armature = two_joints({weight}, 1, {0}, 3);
        EXPECT_FALSE(blend(armature).has_value()) << weight;
    }
}

TEST(Blend, WeightSumJustAboveThresholdApplies) {
    Armature armature;
    armature.joints = {joint("a", {0x1p-16f})};  // 1.5258789e-05 > 1e-5, and a power of two
    armature.clips = {Clip{"clip", true, {shift_x("a", 3)}, {}}};
    expect_bits(blend(armature), translation_x(3));
}

TEST(Blend, AllJointsAtIdentityLeaveTheElementUntransformed) {
    EXPECT_FALSE(blend(two_joints({1}, 0, {1}, 0)).has_value());
}

TEST(Blend, ElementInNoJointIsUntransformed) {
    EXPECT_FALSE(blend(two_joints({1}, 1, {1}, 3), 7).has_value());
}

TEST(Blend, EmptyWeightsThrowOnlyWhenTheJointIsNotAtIdentity) {
    EXPECT_FALSE(blend(two_joints({}, 0, {0}, 3)).has_value());  // a skipped before weights[0]
    Armature armature = two_joints({}, 1, {1}, 3);
    EvalResult<std::optional<Matrix4>> m =
        element_transform(armature, armature.clips.front(), 0, 0.5f);
    ASSERT_FALSE(m.has_value());
    EXPECT_EQ(m.error().kind, EvalErrorKind::empty_weights);
    EXPECT_EQ(m.error().joint, "a");
    EXPECT_EQ(m.error().element_index, 0);
}

TEST(Blend, JointClipForAJointMissingFromJointsIsNeverDrawn) {
    Armature armature;
    armature.joints = {joint("a", {1})};
    armature.clips = {Clip{"clip", true, {shift_x("ghost", 5), shift_x("a", 1)}, {}}};
    expect_bits(blend(armature), translation_x(1));
    EvalResult<Matrix4> ghost = clip_joint_transform(armature.clips.front(), "ghost", 0.5f);
    ASSERT_TRUE(ghost.has_value());  // evaluated all the same
    expect_bits(*ghost, translation_x(5));
}

TEST(Blend, EvaluationErrorOfAJointFailsTheElement) {
    Armature armature;
    armature.joints = {joint("a", {1})};
    armature.clips = {Clip{
        "clip", false, {JointClip{"a", {Track{Variable::angle, Interpolation::linear, {5}}}}}, {}}};
    EvalResult<std::optional<Matrix4>> m =
        element_transform(armature, armature.clips.front(), 0, 0.5f);
    ASSERT_FALSE(m.has_value());
    EXPECT_EQ(m.error().kind, EvalErrorKind::sample_out_of_bounds);
    EXPECT_EQ(m.error().clip, "clip");
    EXPECT_EQ(m.error().element_index, 0);
}

TEST(Blend, TwoKeysWithTheSameIndexFailEveryElement) {
    Armature armature = two_joints({1}, 1, {1}, 3);
    armature.joints[1].elements.push_back(JointElement{0, {1}});  // "0" and "00"
    EvalResult<std::optional<Matrix4>> m =
        element_transform(armature, armature.clips.front(), 5, 0.5f);
    ASSERT_FALSE(m.has_value());
    EXPECT_EQ(m.error().kind, EvalErrorKind::duplicate_element_index);
    EXPECT_EQ(m.error().joint, "b");
}

TEST(ElementIndices, AscendingWithoutRepeats) {
    Armature armature;
    armature.joints = {Joint{"a", {JointElement{3, {1}}, JointElement{-1, {1}}}},
                       Joint{"b", {JointElement{0, {1}}, JointElement{3, {1}}}}};
    EXPECT_EQ(element_indices(armature), (std::vector<std::int32_t>{-1, 0, 3}));
}

}  // namespace
}  // namespace armlint
