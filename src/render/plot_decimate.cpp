// Thinning a traced curve to the pixels it is drawn on (decimate_curve, plot_data.hpp): a clip of
// 200,000 samples traces 200,000 points and dots, which a 600-pixel plot cannot show apart but
// which made a 35 MB SVG. Points are only dropped, never moved or averaged, so what is drawn is
// still the evaluator's values.
#include <algorithm>
#include <cmath>

#include "render/plot_data.hpp"

namespace armlint::render {

namespace {

constexpr std::size_t kKeepAll = 4;  // a column of this many points keeps them all
// Dots are not joined: a column's lowest and highest show all that its dots cover.
constexpr std::size_t kKeepAllDots = 2;

std::size_t column_of(double t, std::size_t columns) {
    if (!(t > 0)) return 0;
    const double column = std::floor(t * static_cast<double>(columns));
    return std::min(columns - 1, static_cast<std::size_t>(std::min(column, 1e18)));
}

// In each run of consecutive items (in time order) that fall in one column, marks the lowest
// and the highest, and with `ends` the first and the last.
template <typename Item>
void mark_envelope(const std::vector<Item>& items, std::size_t columns, bool ends,
                   std::vector<char>& keep) {
    const std::size_t keep_all = ends ? kKeepAll : kKeepAllDots;
    std::size_t begin = 0;
    while (begin < items.size()) {
        const std::size_t column = column_of(items[begin].t, columns);
        std::size_t end = begin + 1;
        while (end < items.size() && column_of(items[end].t, columns) == column)
            ++end;
        if (end - begin <= keep_all) {
            std::fill(keep.begin() + static_cast<std::ptrdiff_t>(begin),
                      keep.begin() + static_cast<std::ptrdiff_t>(end), 1);
        } else {
            std::size_t low = begin, high = begin;
            for (std::size_t i = begin; i < end; ++i) {
                if (items[i].value < items[low].value) low = i;
                if (items[i].value > items[high].value) high = i;
            }
            keep[low] = keep[high] = 1;
            if (ends) keep[begin] = keep[end - 1] = 1;
        }
        begin = end;
    }
}

// The points on either side of each event time: where the curve is when the event fires.
void mark_events(const std::vector<CurvePoint>& piece, const std::vector<double>& event_times,
                 std::vector<char>& keep) {
    for (double time : event_times) {
        if (!std::isfinite(time)) continue;
        auto after = std::lower_bound(piece.begin(), piece.end(), time,
                                      [](const CurvePoint& p, double t) { return p.t < t; });
        const auto index = static_cast<std::size_t>(after - piece.begin());
        if (index < piece.size()) keep[index] = 1;
        if (index > 0) keep[index - 1] = 1;
    }
}

template <typename Item>
void keep_marked(std::vector<Item>& items, const std::vector<char>& keep) {
    std::size_t kept = 0;
    for (std::size_t i = 0; i < items.size(); ++i) {
        if (keep[i]) items[kept++] = items[i];
    }
    items.resize(kept);
}

// Pieces that the picture joins anyway, as one: every piece of a `nearest` curve (the SVG joins
// its runs with risers), and the pieces of any other curve that meet within a thousandth of its
// range (the tracer breaks a run at every kink, which a dense clip has at every sample; a real
// jump, such as an angle's shortest path going round, stays a break).
void join_pieces(PlotCurve& curve) {
    double low = 0, high = 0;
    bool any = false;
    for (const auto& piece : curve.pieces) {
        for (const CurvePoint& p : piece) {
            low = any ? std::min(low, p.value) : p.value;
            high = any ? std::max(high, p.value) : p.value;
            any = true;
        }
    }
    const double gap = (high - low) / 1000;
    std::vector<std::vector<CurvePoint>> joined;
    for (auto& piece : curve.pieces) {
        const bool meets = !joined.empty() && !piece.empty() && !joined.back().empty() &&
                           (curve.interpolation == Interpolation::nearest ||
                            std::fabs(piece.front().value - joined.back().back().value) <= gap);
        if (!meets) {
            joined.push_back(std::move(piece));
            continue;
        }
        joined.back().insert(joined.back().end(), piece.begin(), piece.end());
    }
    curve.pieces = std::move(joined);
}

}  // namespace

void decimate_curve(PlotCurve& curve, std::size_t columns, const std::vector<double>& event_times) {
    if (columns == 0) return;
    std::size_t points = 0;
    for (const auto& piece : curve.pieces)
        points += piece.size();
    if (points > kKeepAll * columns) {
        join_pieces(curve);
        for (std::vector<CurvePoint>& piece : curve.pieces) {
            std::vector<char> keep(piece.size(), 0);
            mark_envelope(piece, columns, true, keep);
            mark_events(piece, event_times, keep);
            keep_marked(piece, keep);
        }
    }
    if (curve.dots.size() > kKeepAllDots) {
        std::vector<char> keep(curve.dots.size(), 0);
        mark_envelope(curve.dots, columns, false, keep);
        keep_marked(curve.dots, keep);
    }
}

}  // namespace armlint::render
