#include "render/plot_svg.hpp"

#include <fmt/format.h>

#include <cmath>

#include "armlint/float_format.hpp"
#include "armlint/utf8.hpp"
#include "render/markup.hpp"

namespace armlint::render {

namespace {

constexpr double kWidth = 820, kLeft = 70, kPlotWidth = static_cast<double>(kPlotColumns);
constexpr double kTitleHeight = 34, kHeaderHeight = 64, kChartHeight = 128, kPlotTop = 22,
                 kPlotHeight = 80, kClipGap = 18;

double x_of(double t) {
    return kLeft + t * kPlotWidth;
}

std::string colour_of(Variable v) {
    switch (v) {
        case Variable::offset_x:
        case Variable::scale_x:
        case Variable::axis_x:
        case Variable::origin_x:
            return "#d1402f";
        case Variable::offset_y:
        case Variable::scale_y:
        case Variable::axis_y:
        case Variable::origin_y:
            return "#3b9a3b";
        case Variable::offset_z:
        case Variable::scale_z:
        case Variable::axis_z:
        case Variable::origin_z:
            return "#2f6fc1";
        case Variable::scale:
            return "#8e44ad";
        default:
            return "#e07b00";  // angle
    }
}

// 1, 2, 2.5 or 5 times a power of ten, about a fifth of the range (four to six ticks).
double tick_step(double range) {
    const double rough = range / 5;
    const double power = std::pow(10, std::floor(std::log10(rough)));
    for (double m : {1.0, 2.0, 2.5, 5.0}) {
        if (m * power >= rough) return m * power;
    }
    return 10 * power;
}

struct ChartFrame {
    double top;  // of the chart block, in the clip's coordinates
    double min, max;
    double y_of(double v) const { return top + kPlotTop + (max - v) / (max - min) * kPlotHeight; }
};

void render_axes(std::string& out, const PlotChart& chart, const ChartFrame& frame) {
    const double plot_top = frame.top + kPlotTop;
    out += fmt::format(R"(<text class="chart-title" x="{}" y="{}">{} · {}</text>)", kLeft,
                       number(frame.top + 15), escape_markup(chart.joint),
                       kVariableGroupNames[static_cast<std::size_t>(chart.group)]);
    out += fmt::format(R"(<rect class="plot" x="{}" y="{}" width="{}" height="{}"/>)", kLeft,
                       number(plot_top), kPlotWidth, kPlotHeight);
    const double step = tick_step(chart.max - chart.min);
    const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)) + 1);
    for (double v = std::ceil(chart.min / step) * step; v <= chart.max + 1e-12; v += step) {
        const double y = frame.y_of(v);
        out += fmt::format(R"(<line class="grid" x1="{}" x2="{}" y1="{}" y2="{}"/>)", kLeft,
                           kLeft + kPlotWidth, number(y), number(y));
        out += fmt::format(R"(<text class="tick" x="{}" y="{}" text-anchor="end">{}</text>)",
                           kLeft - 6, number(y + 4), number(v, decimals));
    }
    for (int q = 0; q <= 4; ++q) {
        const double x = x_of(q / 4.0);
        out += fmt::format(R"(<line class="grid" x1="{0}" x2="{0}" y1="{1}" y2="{2}"/>)", number(x),
                           number(plot_top), number(plot_top + kPlotHeight));
        out += fmt::format(R"(<text class="tick" x="{}" y="{}" text-anchor="middle">{}</text>)",
                           number(x), number(plot_top + kPlotHeight + 14),
                           q == 4 ? "t = 1" : number(q / 4.0));
    }
    out += fmt::format(R"(<line class="seam" x1="{0}" x2="{0}" y1="{1}" y2="{2}"/>)",
                       number(x_of(1)), number(plot_top - 4), number(plot_top + kPlotHeight + 4));
}

void render_curve(std::string& out, const PlotCurve& curve, const ChartFrame& frame,
                  const std::string& clip) {
    const std::string colour = colour_of(curve.variable);
    const std::string_view variable = variable_name(curve.variable);
    std::string d;
    for (const auto& piece : curve.pieces) {
        for (std::size_t i = 0; i < piece.size(); ++i) {
            // `nearest` holds a value, then jumps: join its runs with risers (steps). A linear
            // curve that jumps (an angle's shortest path) is broken there instead.
            const bool join =
                i > 0 || (!d.empty() && curve.interpolation == Interpolation::nearest);
            d += fmt::format("{}{} {}", join ? "L" : "M", number(x_of(piece[i].t)),
                             number(frame.y_of(piece[i].value)));
        }
    }
    // Up to t = 1 from the left: the value is only approached there.
    if (!d.empty() && std::isfinite(curve.value_before_one)) {
        d += fmt::format("L{} {}", number(x_of(1)), number(frame.y_of(curve.value_before_one)));
    }
    out += fmt::format(R"(<path class="curve" data-clip="{}" data-joint="{}" data-variable="{}" )"
                       R"(data-interpolation="{}" stroke="{}" d="{}"/>)",
                       clip, escape_markup(curve.joint), variable,
                       interpolation_name(curve.interpolation), colour, d);
    for (const SampleDot& dot : curve.dots) {
        if (!std::isfinite(dot.value)) continue;
        out += fmt::format(
            R"(<circle class="sample" data-joint="{}" data-variable="{}" data-sample="{}" )"
            R"(data-t="{}" data-value="{}" cx="{}" cy="{}" r="3.2" fill="{}"/>)",
            escape_markup(curve.joint), variable, dot.index, number(dot.t, 6),
            format_float(static_cast<float>(dot.value)), number(x_of(dot.t)),
            number(frame.y_of(dot.value)), colour);
    }
    if (std::isfinite(curve.value_at_one)) {
        // The value Forge computes at exactly t = 1: time wrapped to 0. An open circle marks
        // the value that is approached but not taken when the two differ.
        if (std::fabs(curve.value_at_one - curve.value_before_one) >
            1e-6 * (frame.max - frame.min)) {
            out +=
                fmt::format(R"(<circle class="approached" cx="{}" cy="{}" r="3.6" stroke="{}"/>)",
                            number(x_of(1)), number(frame.y_of(curve.value_before_one)), colour);
        }
        out += fmt::format(
            R"(<circle class="at-one" data-joint="{}" data-variable="{}" data-value="{}" )"
            R"(cx="{}" cy="{}" r="3.6" fill="{}"/>)",
            escape_markup(curve.joint), variable,
            format_float(static_cast<float>(curve.value_at_one)), number(x_of(1)),
            number(frame.y_of(curve.value_at_one)), colour);
    }
    if (curve.error) {
        out +=
            fmt::format(R"(<text class="error" x="{}" y="{}">Forge throws: {}</text>)", kLeft + 8,
                        number(frame.top + kPlotTop + 16), escape_markup(curve.error->detail));
    }
}

void render_chart_legend(std::string& out, const PlotChart& chart, double top) {
    double y = top + kPlotTop + 12;
    for (const PlotCurve& curve : chart.curves) {
        out += fmt::format(R"(<text class="legend" x="{}" y="{}" fill="{}">{}{}</text>)",
                           kLeft + kPlotWidth + 14, number(y), colour_of(curve.variable),
                           variable_name(curve.variable),
                           curve.interpolation == Interpolation::nearest ? " (nearest)" : "");
        y += 15;
    }
}

double clip_height(const PlotClip& clip) {
    if (clip.charts.empty()) return kHeaderHeight;  // one line saying why
    return kHeaderHeight + static_cast<double>(clip.charts.size()) * kChartHeight;
}

// A long path keeps its end (the pack-relative part), which says most.
std::string shortened(const std::string& text, std::size_t keep) {
    const std::string shown = printable(text);
    if (shown.size() <= keep) return shown;
    std::size_t from = shown.size() - keep;
    while (from < shown.size() && (static_cast<unsigned char>(shown[from]) & 0xC0) == 0x80)
        ++from;  // not inside a UTF-8 sequence
    return "\u2026" + shown.substr(from);
}

void render_events(std::string& out, const PlotClip& clip) {
    const double bottom = clip_height(clip) - 20;
    double last_x = -1e9;
    int row = 0;
    for (std::size_t i = 0; i < clip.events.size(); ++i) {
        const StoredEvent& event = clip.events[i];
        const bool on_axis = std::isfinite(event.time) && event.time >= 0 && event.time <= 1;
        // An event no poll fires (A718) is drawn greyed, and says so.
        const bool never = i < clip.never_fires.size() && clip.never_fires[i];
        out += fmt::format(R"(<g class="event{}" data-event="{}" data-time="{}"{}>)",
                           never ? " never" : "", escape_markup(event.text),
                           format_float(event.time), never ? R"( data-fires="never")" : "");
        const std::string suffix = never ? " (never fires)" : "";
        if (on_axis) {
            const double x = x_of(event.time);
            row = x - last_x < 110 ? 1 - row : 0;  // stagger labels that would overlap
            last_x = x;
            const double label_y = kHeaderHeight - 22 + 12.0 * row;
            out += fmt::format(R"(<line x1="{0}" x2="{0}" y1="{1}" y2="{2}"/>)", number(x),
                               number(label_y + 3), number(bottom));
            out += fmt::format(R"(<text x="{}" y="{}">{} @ {}{}</text>)", number(x + 3),
                               number(label_y), escape_markup(event.text), format_float(event.time),
                               suffix);
        } else {
            out += fmt::format(R"(<text x="{}" y="{}">{} @ {} (outside the axis)</text>)",
                               kLeft + kPlotWidth - 200, kHeaderHeight - 22,
                               escape_markup(event.text), format_float(event.time));
        }
        out += "</g>";
    }
}

std::string clip_summary(const PlotClip& clip) {
    if (clip.loop) return "loops: the last sample interpolates back to sample 0 at t = 1";
    return "plays once: Forge wraps t at 1 too, so t = 1 is sample 0 again";
}

// One clip's charts, drawn from y = 0 down (clip_height tall).
void render_clip(std::string& out, const PlotClip& clip) {
    const std::string name = escape_markup(clip.name);
    out += fmt::format(R"(<text class="clip-title" x="{}" y="18">clip {}</text>)", kLeft, name);
    // 15px bold runs at about 9px a character.
    const double title_width = 9.2 * static_cast<double>(printable(clip.name).size() + 5);
    out += fmt::format(R"(<text class="summary" x="{}" y="18">{}</text>)",
                       number(kLeft + title_width + 10), clip_summary(clip));
    if (clip.error) {
        out += fmt::format(
            R"(<text class="error" x="{}" y="{}">Forge fails to start this clip: {}</text>)", kLeft,
            kHeaderHeight - 22, escape_markup(clip.error->detail));
    } else if (clip.charts.empty()) {
        out += fmt::format(R"(<text class="summary" x="{}" y="{}">no animated variable</text>)",
                           kLeft, kHeaderHeight - 22);
    }
    double top = kHeaderHeight;
    for (const PlotChart& chart : clip.charts) {
        const ChartFrame frame{top, chart.min, chart.max};
        render_axes(out, chart, frame);
        for (const PlotCurve& curve : chart.curves)
            render_curve(out, curve, frame, name);
        render_chart_legend(out, chart, top);
        top += kChartHeight;
    }
    render_events(out, clip);
}

constexpr const char* kPlotCss =
    ".armlint-plot{font:12px sans-serif;background:#fff}"
    ".armlint-plot .clip-title{font-size:15px;font-weight:bold;fill:#222}"
    ".armlint-plot .file-title{font-size:14px;fill:#444}"
    ".armlint-plot .summary{fill:#666}"
    ".armlint-plot .chart-title{font-weight:bold;fill:#333}"
    ".armlint-plot .plot{fill:#fafaf7;stroke:#b8b2a6}"
    ".armlint-plot .grid{stroke:#e4e0d8}"
    ".armlint-plot .tick{fill:#666;font-size:11px}"
    ".armlint-plot .seam{stroke:#6b6458;stroke-dasharray:4 3}"
    ".armlint-plot .curve{fill:none;stroke-width:2;stroke-linejoin:round}"
    ".armlint-plot .approached{fill:#fff;stroke-width:1.6}"
    ".armlint-plot .at-one{stroke:#fff;stroke-width:1}"
    ".armlint-plot .sample{stroke:#fff;stroke-width:1}"
    ".armlint-plot .event line{stroke:#c0392b;stroke-dasharray:2 2}"
    ".armlint-plot .event text{fill:#c0392b;font-size:11px}"
    ".armlint-plot .event.never line{stroke:#999}"
    ".armlint-plot .event.never text{fill:#999;font-style:italic}"
    ".armlint-plot .legend{font-size:12px}"
    ".armlint-plot .error{fill:#b00;font-weight:bold}";

std::string svg_open(double height, const std::string& extra) {
    return fmt::format(R"(<svg xmlns="http://www.w3.org/2000/svg" class="armlint-plot" )"
                       R"(width="{0}" height="{1}" viewBox="0 0 {0} {1}"{2}>)",
                       kWidth, number(std::ceil(height)), extra);
}

}  // namespace

std::string render_plot_svg(const std::string& title, const std::vector<PlotClip>& clips) {
    double height = kTitleHeight;
    for (const PlotClip& clip : clips)
        height += clip_height(clip) + kClipGap;
    std::string out = svg_open(height, "");
    out += "<style>" + std::string(kPlotCss) + "</style>";
    out += R"(<rect width="100%" height="100%" fill="#fff"/>)";
    out += fmt::format(R"(<text class="file-title" x="{}" y="22">armlint plot · {}</text>)", kLeft,
                       escape_markup(shortened(title, 80)));
    double top = kTitleHeight;
    for (const PlotClip& clip : clips) {
        out += fmt::format(R"~(<g data-clip="{}" transform="translate(0 {})">)~",
                           escape_markup(clip.name), number(top));
        render_clip(out, clip);
        out += "</g>";
        top += clip_height(clip) + kClipGap;
    }
    return out + "</svg>\n";
}

std::string render_plot_html(const std::string& title, const std::vector<PlotClip>& clips) {
    std::string out = fmt::format(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
        "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; "
        "style-src 'unsafe-inline'\"><title>armlint plot: {0}</title><style>"
        "body{{margin:0;font:14px/1.4 system-ui,sans-serif;background:#f1efeb;color:#222}}"
        "main{{max-width:860px;margin:0 auto;padding:16px}}h1{{font-size:17px;"
        "word-break:break-all}}section{{background:#fff;border:1px solid #d6d1c7;"
        "border-radius:6px;margin:0 0 14px;overflow-x:auto}}svg{{display:block}}{1}"
        "</style></head><body><main><h1>armlint plot: {0}</h1><nav>clips:",
        escape_markup(title), kPlotCss);
    for (std::size_t c = 0; c < clips.size(); ++c) {
        out += fmt::format(R"( <a href="#clip-{}">{}</a>)", c, escape_markup(clips[c].name));
    }
    out += "</nav>";
    for (std::size_t c = 0; c < clips.size(); ++c) {
        out += fmt::format(R"(<section id="clip-{}">)", c);
        out += svg_open(clip_height(clips[c]) + 8,
                        fmt::format(R"( data-clip="{}")", escape_markup(clips[c].name)));
        render_clip(out, clips[c]);
        out += "</svg></section>\n";
    }
    return out + "</main></body></html>\n";
}

}  // namespace armlint::render
