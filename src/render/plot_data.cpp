#include "render/plot_data.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace armlint::render {

namespace {

constexpr int kGridSteps = 480;
constexpr float kBeforeOne = 0.99999994f;  // the largest float below 1

struct Tracer {
    const Track& track;
    bool loop;
    std::optional<EvalError> error;

    double operator()(double t) {
        EvalResult<float> v = sample_variable(track, loop, static_cast<float>(t));
        if (!v) {
            if (!error) error = v.error();
            return std::numeric_limits<double>::quiet_NaN();
        }
        return *v;
    }
};

// Where the run that holds (a, va) stops being one straight line before b: bisection on the
// distance from the line through a and a point just right of it.
std::pair<CurvePoint, CurvePoint> locate_jump(Tracer& f, CurvePoint a, CurvePoint b,
                                              double tolerance) {
    const double probe = a.t + (b.t - a.t) / 64;
    const double slope = (f(probe) - a.value) / (probe - a.t);
    double lo = a.t, hi = b.t;
    for (int i = 0; i < 60; ++i) {
        const double mid = (lo + hi) / 2;
        if (static_cast<float>(mid) == static_cast<float>(lo) ||
            static_cast<float>(mid) == static_cast<float>(hi)) {
            break;
        }
        const double on_line = a.value + slope * (mid - a.t);
        (std::fabs(f(mid) - on_line) <= tolerance ? lo : hi) = mid;
    }
    return {{lo, f(lo)}, {hi, f(hi)}};
}

std::vector<double> trace_times(const Track& track, bool loop) {
    std::vector<double> times;
    for (int i = 0; i < kGridSteps; ++i)
        times.push_back(static_cast<float>(i) / static_cast<float>(kGridSteps));
    const std::size_t n = track.samples.size();
    const std::size_t length = loop ? n : n == 0 ? 0 : n - 1;
    for (std::size_t k = 0; k < length; ++k)
        times.push_back(static_cast<float>(k) / static_cast<float>(length));
    times.push_back(kBeforeOne);
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
    return times;
}

void add_dots(PlotCurve& curve, const Track& track, bool loop, Tracer& f) {
    const std::size_t n = track.samples.size();
    const std::size_t length = loop ? n : n == 0 ? 0 : n - 1;
    // Sample k is reached at t = k / length; a non-looping clip's last sample would be at
    // t = 1, which wraps to 0, so it is only approached (value_before_one shows it).
    for (std::size_t k = 0; k < std::max<std::size_t>(length, n == 1 ? 1 : 0); ++k) {
        const double t = length == 0 ? 0 : static_cast<float>(k) / static_cast<float>(length);
        curve.dots.push_back({k, t, f(t)});
    }
}

}  // namespace

VariableGroup variable_group(Variable variable) {
    switch (variable) {
        case Variable::offset_x:
        case Variable::offset_y:
        case Variable::offset_z:
            return VariableGroup::translation;
        case Variable::angle:
            return VariableGroup::angle;
        case Variable::axis_x:
        case Variable::axis_y:
        case Variable::axis_z:
            return VariableGroup::axis;
        case Variable::origin_x:
        case Variable::origin_y:
        case Variable::origin_z:
            return VariableGroup::origin;
        default:
            return VariableGroup::scale;
    }
}

PlotCurve trace_curve(const std::string& joint, const Track& track, bool loop) {
    PlotCurve curve{joint, track.variable, track.interpolation, {}, {}, 0, 0, std::nullopt};
    Tracer f{track, loop, std::nullopt};
    std::vector<CurvePoint> points;
    double low = std::numeric_limits<double>::max(), high = -low;
    for (double t : trace_times(track, loop)) {
        points.push_back({t, f(t)});
        if (std::isfinite(points.back().value)) {
            low = std::min(low, points.back().value);
            high = std::max(high, points.back().value);
        }
    }
    const double tolerance = 1e-5 * std::max(1.0, high - low);
    std::vector<CurvePoint> run;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const CurvePoint p = points[i];
        if (!std::isfinite(p.value)) {
            if (!run.empty()) curve.pieces.push_back(std::move(run)), run.clear();
            continue;
        }
        if (!run.empty()) {
            const CurvePoint a = run.back();
            const double mid = (a.t + p.t) / 2;
            const double expected = (a.value + p.value) / 2;
            if (std::fabs(f(mid) - expected) > tolerance) {
                auto [before, after] = locate_jump(f, a, p, tolerance);
                if (before.t > a.t) run.push_back(before);
                curve.pieces.push_back(std::move(run));
                run.clear();
                if (after.t < p.t) run.push_back(after);
            }
        }
        run.push_back(p);
    }
    if (!run.empty()) curve.pieces.push_back(std::move(run));
    add_dots(curve, track, loop, f);
    curve.value_before_one = f(kBeforeOne);
    curve.value_at_one = f(1.0);
    curve.error = f.error;
    return curve;
}

namespace {

// The value axis: every finite value the chart shows, padded. A curve that is flat but for
// float rounding (a constant evaluated as a * (1 - t) + a * t) is flat: it gets a band around
// its value so that it does not sit on the frame. Any other axis spans at least
// kMinimumSpan (a thousandth of the values' size when they are large), so that rounding noise
// never fills a chart.
constexpr double kMinimumSpan = 0.1;
constexpr double kRounding = 1e-6;  // relative: a few float steps of the values' size

void fit_range(PlotChart& chart) {
    double low = std::numeric_limits<double>::max(), high = -low;
    const auto take = [&](double v) {
        if (std::isfinite(v)) low = std::min(low, v), high = std::max(high, v);
    };
    for (const PlotCurve& curve : chart.curves) {
        for (const auto& piece : curve.pieces) {
            for (const CurvePoint& p : piece)
                take(p.value);
        }
        for (const SampleDot& dot : curve.dots)
            take(dot.value);
        take(curve.value_before_one);
        take(curve.value_at_one);
    }
    if (low > high) low = 0, high = 1;
    const double size = std::max(std::fabs(low), std::fabs(high));
    const double middle = low / 2 + high / 2;
    if (high - low <= kRounding * size) {
        const double pad = std::max(0.25, size * 0.25);
        chart.min = middle - pad;
        chart.max = middle + pad;
        return;
    }
    const double pad = (high - low) * 0.08;
    const double half = std::max(kMinimumSpan, size * 1e-3) / 2;
    chart.min = std::min(low - pad, middle - half);
    chart.max = std::max(high + pad, middle + half);
}

}  // namespace

PlotClip plot_clip(const Clip& clip, const std::vector<std::string>& joints) {
    PlotClip out;
    out.name = clip.name;
    out.loop = clip.loop;
    out.error = clip_init_error(clip);
    if (out.error) return out;
    out.events = stored_events(clip);
    std::vector<double> event_times;
    for (const StoredEvent& event : out.events)
        event_times.push_back(event.time);
    Clip stored{clip.name, clip.loop, {}, {}};
    for (const StoredEvent& event : out.events)
        stored.events.push_back(Event{event.time, event.text});
    for (bool reachable : reachable_events(stored))
        out.never_fires.push_back(!reachable);
    for (const JointClip& joint_clip : clip.joint_clips) {
        if (!joints.empty() &&
            std::find(joints.begin(), joints.end(), joint_clip.joint) == joints.end()) {
            continue;
        }
        for (std::size_t g = 0; g < kVariableGroupNames.size(); ++g) {
            PlotChart chart{joint_clip.joint, static_cast<VariableGroup>(g), {}, 0, 1};
            for (const Track& track : joint_clip.tracks) {
                if (variable_group(track.variable) == chart.group) {
                    chart.curves.push_back(trace_curve(joint_clip.joint, track, clip.loop));
                    decimate_curve(chart.curves.back(), kPlotColumns, event_times);
                }
            }
            if (chart.curves.empty()) continue;
            fit_range(chart);
            out.charts.push_back(std::move(chart));
        }
    }
    return out;
}

}  // namespace armlint::render
