// The curves `armlint plot` draws: traced with the evaluator, with jumps where Forge has them
// and t = 1 as Forge computes it (forge-behaviour.md, "Evaluation").
#include "render/plot_data.hpp"

#include <gtest/gtest.h>

namespace armlint::render {
namespace {

Track track(Variable v, Interpolation i, std::vector<float> samples) {
    return Track{v, i, std::move(samples)};
}

// nearest [0, 1], looping: length 2, sample 1 from p = 0.5 of the first segment (t = 0.25),
// sample 0 again from p = 0.5 of the second (t = 0.75).
TEST(PlotData, NearestStepsAtHalfSegments) {
    const PlotCurve c =
        trace_curve("j", track(Variable::scale, Interpolation::nearest, {0, 1}), true);
    ASSERT_EQ(c.pieces.size(), 3u);
    EXPECT_NEAR(c.pieces[0].back().t, 0.25, 1e-5);
    EXPECT_NEAR(c.pieces[1].front().t, 0.25, 1e-5);
    EXPECT_EQ(c.pieces[0].back().value, 0);
    EXPECT_EQ(c.pieces[1].front().value, 1);
    EXPECT_NEAR(c.pieces[2].front().t, 0.75, 1e-5);
    ASSERT_EQ(c.dots.size(), 2u);
    EXPECT_EQ(c.dots[1].t, 0.5);
    EXPECT_EQ(c.dots[1].value, 1);
    EXPECT_EQ(c.value_at_one, 0);
}

// A clip that plays once approaches its last sample and shows sample 0 at t = 1.
TEST(PlotData, NonLoopingClipsWrapAtOne) {
    const PlotCurve c =
        trace_curve("j", track(Variable::offset_x, Interpolation::linear, {0, 10}), false);
    ASSERT_EQ(c.pieces.size(), 1u);  // one straight run up to just below 1
    EXPECT_GT(c.value_before_one, 9.9999);
    EXPECT_LT(c.value_before_one, 10);
    EXPECT_EQ(c.value_at_one, 0);
    ASSERT_EQ(c.dots.size(), 1u);  // the last sample is never taken
    EXPECT_EQ(c.dots[0].t, 0);
}

// The shortest path is not normalised: 350 -> 10 climbs to 370, then the next segment starts
// at 10, a jump of 360 at t = 0.5 that the curve must show as a break.
TEST(PlotData, AngleJumpsAreBreaks) {
    const PlotCurve c =
        trace_curve("j", track(Variable::angle, Interpolation::linear, {350, 10}), true);
    ASSERT_EQ(c.pieces.size(), 2u);
    EXPECT_NEAR(c.pieces[0].back().t, 0.5, 1e-5);
    EXPECT_NEAR(c.pieces[0].back().value, 370, 1e-2);
    EXPECT_EQ(c.pieces[1].front().t, 0.5);
    EXPECT_EQ(c.pieces[1].front().value, 10);
    EXPECT_NEAR(c.value_before_one, -10, 1e-2);  // 10 back to 350 the short way: down to -10
}

TEST(PlotData, EvaluationErrorsAreKept) {
    const PlotCurve c =
        trace_curve("j", track(Variable::offset_y, Interpolation::linear, {}), true);
    ASSERT_TRUE(c.error.has_value());
    EXPECT_EQ(c.error->kind, EvalErrorKind::sample_out_of_bounds);
    EXPECT_TRUE(c.pieces.empty());
}

TEST(PlotData, ChartsPerJointAndGroupWithEvents) {
    Clip clip{"open", false, {}, {{0.5f, "half"}}};
    clip.joint_clips.push_back({"lid",
                                {track(Variable::angle, Interpolation::linear, {0, 90}),
                                 track(Variable::axis_x, Interpolation::nearest, {1}),
                                 track(Variable::offset_y, Interpolation::linear, {0, 1})}});
    clip.joint_clips.push_back(
        {"latch", {track(Variable::scale_x, Interpolation::linear, {1, 2})}});
    const PlotClip all = plot_clip(clip, {});
    ASSERT_EQ(all.charts.size(), 4u);
    EXPECT_EQ(all.charts[0].group, VariableGroup::translation);
    EXPECT_EQ(all.charts[1].group, VariableGroup::angle);
    EXPECT_EQ(all.charts[2].group, VariableGroup::axis);
    EXPECT_EQ(all.charts[3].joint, "latch");
    EXPECT_LT(all.charts[1].min, 0);
    EXPECT_GT(all.charts[1].max, 89);
    ASSERT_EQ(all.events.size(), 1u);
    EXPECT_EQ(all.events[0].text, "half");
    EXPECT_EQ(plot_clip(clip, {"latch"}).charts.size(), 1u);
}

// A constant is evaluated as a * (1 - t) + a * t, a float step off here and there: still flat,
// in a band around the value. A curve that varies by less than the minimum span gets that span.
TEST(PlotData, AxesNeverSpanLessThanAMinimum) {
    Clip clip{"hold", true, {}, {}};
    clip.joint_clips.push_back(
        {"lid",
         {track(Variable::offset_z, Interpolation::linear, {-0.4375f}),
          track(Variable::angle, Interpolation::linear, {33.3f, 33.3f, 33.3f})}});
    clip.joint_clips.push_back(
        {"hair", {track(Variable::offset_x, Interpolation::linear, {0.3f, 0.3001f})}});
    const PlotClip plotted = plot_clip(clip, {});
    ASSERT_EQ(plotted.charts.size(), 3u);
    const PlotChart& offset = plotted.charts[0];
    EXPECT_NEAR(offset.max - offset.min, 0.5, 1e-9);  // 0.25 each way, or a quarter of the value
    EXPECT_NEAR((offset.max + offset.min) / 2, -0.4375, 1e-6);
    const PlotChart& angle = plotted.charts[1];
    EXPECT_NEAR(angle.max - angle.min, 0.5 * 33.3, 1e-4);
    const PlotChart& hair = plotted.charts[2];
    EXPECT_NEAR(hair.max - hair.min, 0.1, 1e-9);
    EXPECT_NEAR((hair.max + hair.min) / 2, 0.30005, 1e-6);
    // Zero, flat: a band of 0.5; a large value varying a little: a thousandth of its size.
    Clip other{"other", true, {}, {}};
    other.joint_clips.push_back(
        {"a",
         {track(Variable::offset_y, Interpolation::linear, {0}),
          track(Variable::angle, Interpolation::linear, {1000, 1000.01f})}});
    const PlotClip more = plot_clip(other, {});
    ASSERT_EQ(more.charts.size(), 2u);
    EXPECT_DOUBLE_EQ(more.charts[0].min, -0.25);
    EXPECT_DOUBLE_EQ(more.charts[0].max, 0.25);
    EXPECT_NEAR(more.charts[1].max - more.charts[1].min, 1.0, 1e-3);
}

}  // namespace
}  // namespace armlint::render
