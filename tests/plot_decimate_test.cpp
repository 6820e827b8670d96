// `armlint plot` of a dense clip: the curves are thinned to a few points per pixel column
// (decimate_curve), keeping each column's extremes, the points at the events and nothing that
// the evaluator did not compute; an ordinary clip's curves are left as traced.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <utility>

#include "render/plot_data.hpp"

namespace armlint::render {
namespace {

constexpr std::size_t kDense = 200'000;

// A wobbly curve with a spike of 7 at sample 123,457 and a trough of -6 at 54,321.
std::vector<float> dense_samples() {
    std::vector<float> samples(kDense);
    for (std::size_t i = 0; i < kDense; ++i) {
        samples[i] = static_cast<float>(std::sin(static_cast<double>(i) * 0.01) * 2 +
                                        static_cast<double>((i * 7919) % 1000) / 1000 * 0.3);
    }
    samples[123'457] = 7;
    samples[54'321] = -6;
    return samples;
}

struct Extent {
    double low = 1e300, high = -1e300;
    void take(double v) { low = std::min(low, v), high = std::max(high, v); }
};

std::size_t column(double t) {
    return std::min<std::size_t>(kPlotColumns - 1,
                                 static_cast<std::size_t>(t * static_cast<double>(kPlotColumns)));
}

std::map<std::size_t, Extent> column_extents(const std::vector<std::vector<CurvePoint>>& pieces) {
    std::map<std::size_t, Extent> extents;
    for (const auto& piece : pieces) {
        for (const CurvePoint& p : piece)
            extents[column(p.t)].take(p.value);
    }
    return extents;
}

std::size_t point_count(const PlotCurve& curve) {
    std::size_t n = 0;
    for (const auto& piece : curve.pieces)
        n += piece.size();
    return n;
}

bool has_point(const PlotCurve& curve, const CurvePoint& wanted) {
    for (const auto& piece : curve.pieces) {
        for (const CurvePoint& p : piece) {
            if (p.t == wanted.t && p.value == wanted.value) return true;
        }
    }
    return false;
}

TEST(PlotDecimate, ADenseClipKeepsEachColumnsExtremesAndItsEvents) {
    for (Interpolation interpolation : {Interpolation::linear, Interpolation::nearest}) {
        const Track track{Variable::offset_x, interpolation, dense_samples()};
        const Clip clip{"long", true, {JointClip{"arm", {track}}}, {{0.25f, "a"}, {0.5f, "b"}}};
        const PlotCurve traced = trace_curve("arm", track, true);
        const PlotClip plotted = plot_clip(clip, {});
        ASSERT_EQ(plotted.charts.size(), 1u);
        const PlotCurve& thin = plotted.charts[0].curves.at(0);
        ASSERT_GT(point_count(traced), kDense);
        EXPECT_LE(point_count(thin), 4 * kPlotColumns + 4);
        // Every column covers the same values: the picture is the same at screen resolution.
        EXPECT_EQ(column_extents(thin.pieces).size(), column_extents(traced.pieces).size());
        for (const auto& [c, extent] : column_extents(traced.pieces)) {
            const Extent kept = column_extents(thin.pieces)[c];
            EXPECT_EQ(kept.low, extent.low) << "column " << c;
            EXPECT_EQ(kept.high, extent.high) << "column " << c;
        }
        // Every kept point is one the tracer computed, exactly.
        std::set<std::pair<double, double>> computed;
        for (const auto& piece : traced.pieces) {
            for (const CurvePoint& p : piece)
                computed.insert({p.t, p.value});
        }
        for (const auto& piece : thin.pieces) {
            for (const CurvePoint& p : piece)
                ASSERT_TRUE(computed.contains({p.t, p.value})) << p.t;
        }
        // The spike and the trough are there (as the evaluator computes them at the times
        // traced), and the points on both sides of each event.
        Extent traced_extent, thin_extent;
        for (const auto& piece : traced.pieces) {
            for (const CurvePoint& p : piece)
                traced_extent.take(p.value);
        }
        for (const auto& piece : thin.pieces) {
            for (const CurvePoint& p : piece)
                thin_extent.take(p.value);
        }
        EXPECT_EQ(thin_extent.high, traced_extent.high);
        EXPECT_EQ(thin_extent.low, traced_extent.low);
        EXPECT_GT(thin_extent.high, 6.9);
        EXPECT_LT(thin_extent.low, -5.9);
        for (double event : {0.25, 0.5}) {
            for (const auto& piece : traced.pieces) {
                auto after =
                    std::lower_bound(piece.begin(), piece.end(), event,
                                     [](const CurvePoint& p, double t) { return p.t < t; });
                if (after == piece.begin() || after == piece.end()) continue;
                EXPECT_TRUE(has_point(thin, *after)) << event;
                EXPECT_TRUE(has_point(thin, *(after - 1))) << event;
            }
        }
        // The sample dots: a column's lowest and highest, among them the spike's.
        EXPECT_LE(thin.dots.size(), 2 * kPlotColumns);
        const auto spike = std::find_if(thin.dots.begin(), thin.dots.end(),
                                        [](const SampleDot& d) { return d.index == 123'457; });
        ASSERT_NE(spike, thin.dots.end());
        EXPECT_EQ(spike->value, 7);
        EXPECT_EQ(thin.value_before_one, traced.value_before_one);
        EXPECT_EQ(thin.value_at_one, traced.value_at_one);
    }
}

// A curve of a few points a column is left as traced: pieces, points and dots.
TEST(PlotDecimate, AnOrdinaryCurveIsLeftAsTraced) {
    const Track track{Variable::angle, Interpolation::linear, {0, 350, 10, 200, 5}};
    PlotCurve curve = trace_curve("arm", track, true);
    const PlotCurve traced = curve;
    decimate_curve(curve, kPlotColumns, {0.5});
    ASSERT_EQ(curve.pieces.size(), traced.pieces.size());
    for (std::size_t i = 0; i < curve.pieces.size(); ++i) {
        ASSERT_EQ(curve.pieces[i].size(), traced.pieces[i].size());
        for (std::size_t k = 0; k < curve.pieces[i].size(); ++k) {
            EXPECT_EQ(curve.pieces[i][k].t, traced.pieces[i][k].t);
            EXPECT_EQ(curve.pieces[i][k].value, traced.pieces[i][k].value);
        }
    }
    EXPECT_EQ(curve.dots.size(), traced.dots.size());
}

// A dense angle that goes round keeps its real jumps as breaks; its kinks are joined.
TEST(PlotDecimate, RealJumpsStayBreaks) {
    std::vector<float> samples(kDense);
    for (std::size_t i = 0; i < kDense; ++i)
        samples[i] = static_cast<float>(std::fmod(static_cast<double>(i) * 0.7, 360.0));
    const Track track{Variable::angle, Interpolation::linear, samples};
    const PlotCurve traced = trace_curve("arm", track, true);
    PlotCurve thin = traced;
    decimate_curve(thin, kPlotColumns, {});
    // Where the traced curve jumps by a turn (360 -> 0), the thin one starts a piece.
    std::set<double> jumps, breaks;
    for (std::size_t i = 1; i < traced.pieces.size(); ++i) {
        if (std::fabs(traced.pieces[i].front().value - traced.pieces[i - 1].back().value) > 300)
            jumps.insert(traced.pieces[i].front().t);
    }
    for (std::size_t i = 1; i < thin.pieces.size(); ++i)
        breaks.insert(thin.pieces[i].front().t);
    EXPECT_GT(jumps.size(), 100u);
    EXPECT_LT(thin.pieces.size(), traced.pieces.size() / 10);  // the kinks are gone
    EXPECT_EQ(breaks, jumps);
    EXPECT_LE(point_count(thin), 4 * kPlotColumns + 2 * thin.pieces.size());
}

}  // namespace
}  // namespace armlint::render
