// The curves `armlint plot` draws, every value computed by the evaluator (sample_variable at
// chosen times; nothing here interpolates). Each curve is traced over t in [0, 1): a fine grid
// plus every sample's time, jumps located by bisection, so `nearest` steps and the angle jumps
// of Forge's unnormalised shortest path are drawn where Forge has them. Pure.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "armlint/armature.hpp"
#include "armlint/evaluate.hpp"

namespace armlint::render {

struct CurvePoint {
    double t = 0;
    double value = 0;
};

struct SampleDot {
    std::size_t index = 0;  // into the track's samples
    double t = 0;           // where the sample is reached
    double value = 0;       // the evaluator's value there
};

struct PlotCurve {
    std::string joint;
    Variable variable = Variable::offset_x;
    Interpolation interpolation = Interpolation::linear;
    std::vector<std::vector<CurvePoint>> pieces;  // continuous runs, in time order
    std::vector<SampleDot> dots;
    double value_before_one = 0;  // the limit as t approaches 1 (the largest float below 1)
    double value_at_one = 0;      // the value at t = 1, where time has wrapped to 0
    std::optional<EvalError> error;
};

enum class VariableGroup : std::uint8_t { translation, angle, axis, scale, origin };
inline constexpr std::array<std::string_view, 5> kVariableGroupNames = {
    "translation", "angle (degrees)", "rotation axis", "scale", "origin"};
VariableGroup variable_group(Variable variable);

struct PlotChart {
    std::string joint;
    VariableGroup group = VariableGroup::translation;
    std::vector<PlotCurve> curves;
    double min = 0, max = 1;  // the value axis, padded
};

struct PlotClip {
    std::string name;
    bool loop = false;
    std::vector<StoredEvent> events;
    std::vector<bool> never_fires;   // per event: no poll fires it (reachable_events, A718)
    std::vector<PlotChart> charts;   // joints in joint_clips order, groups in enum order
    std::optional<EvalError> error;  // the clip fails to initialise
};

// One variable's curve over [0, 1) and at t = 1.
PlotCurve trace_curve(const std::string& joint, const Track& track, bool loop);

// The plot's width in pixels, t = 0 to 1 (plot_svg.cpp draws it so).
inline constexpr std::size_t kPlotColumns = 600;

// A curve of more points than its pixels can show (over four a column), thinned to what they
// do show: pieces that the picture joins anyway become one, and in each of `columns` columns
// over t in [0, 1) a piece keeps its first, last, lowest and highest point there (the min/max
// envelope, so the same pixels are drawn), as well as the points on either side of each of
// `event_times`. A column's sample dots keep their lowest and highest. Every point kept
// is a traced point, exact; an ordinary clip's curves are left as traced.
void decimate_curve(PlotCurve& curve, std::size_t columns, const std::vector<double>& event_times);

// The charts of one clip; `joints` filters (empty: every joint clip).
PlotClip plot_clip(const Clip& clip, const std::vector<std::string>& joints);

}  // namespace armlint::render
