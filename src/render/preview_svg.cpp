#include "render/preview_svg.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "armlint/float_format.hpp"
#include "armlint/utf8.hpp"
#include "render/markup.hpp"

namespace armlint::render {

namespace {

constexpr double kMargin = 24;     // pixels around the model
constexpr double kLegendRow = 22;  // pixels per legend line (standalone frames)
constexpr double kLegendGap = 14;  // pixels from the margin's end to the caption's baseline

struct Pixels {
    const PreviewStyle& style;
    Point2 operator()(Point2 p) const {
        return {(p[0] - style.bounds.min_x) * style.scale + kMargin,
                (p[1] - style.bounds.min_y) * style.scale + kMargin};
    }
};

std::string path_data(const std::array<Point2, 4>& screen, const Pixels& to_px) {
    std::string d;
    for (std::size_t i = 0; i < 4; ++i) {
        const Point2 p = to_px(screen[i]);
        d += fmt::format("{}{} {}", i == 0 ? "M" : "L", number(p[0]), number(p[1]));
    }
    return d + "Z";
}

std::string shaded(const std::string& colour, double brightness) {
    unsigned rgb = 0;
    std::sscanf(colour.c_str() + 1, "%6x", &rgb);
    const auto channel = [&](int shift) {
        return static_cast<int>(std::lround(((rgb >> shift) & 0xFF) * brightness));
    };
    return fmt::format("#{:02x}{:02x}{:02x}", channel(16), channel(8), channel(0));
}

// The affine map from UV units to pixels that takes vertex 0, 1 and 3's UV to their screen
// points. An orthographic view keeps parallelograms parallelograms, so it is exact for the
// whole face. Empty when the face's UV rectangle has no area.
std::optional<std::array<double, 6>> uv_to_screen(const SceneFace& face, const Pixels& to_px) {
    const Point2 s0 = to_px(face.screen[0]), s1 = to_px(face.screen[1]), s3 = to_px(face.screen[3]);
    const Uv& t0 = face.uv[0];
    const double du1 = face.uv[1][0] - t0[0], dv1 = face.uv[1][1] - t0[1];
    const double du3 = face.uv[3][0] - t0[0], dv3 = face.uv[3][1] - t0[1];
    const double det = du1 * dv3 - du3 * dv1;
    if (std::fabs(det) < 1e-9) return std::nullopt;
    const double x1 = s1[0] - s0[0], y1 = s1[1] - s0[1], x3 = s3[0] - s0[0], y3 = s3[1] - s0[1];
    // [a c; b d] = [x1 x3; y1 y3] * inverse([du1 du3; dv1 dv3])
    const double a = (x1 * dv3 - x3 * dv1) / det, c = (x3 * du1 - x1 * du3) / det;
    const double b = (y1 * dv3 - y3 * dv1) / det, d = (y3 * du1 - y1 * du3) / det;
    return std::array<double, 6>{
        a, b, c, d, s0[0] - a * t0[0] - c * t0[1], s0[1] - b * t0[0] - d * t0[1]};
}

void render_face(std::string& out, const SceneFace& face, const ElementLook& look,
                 std::size_t element, const Pixels& to_px) {
    const std::string d = path_data(face.screen, to_px);
    const auto facing = static_cast<std::size_t>(face.facing);
    const std::string_view name = kFacingNames[facing];
    const int texture = look.face_texture[facing];
    const auto affine = texture >= 0 ? uv_to_screen(face, to_px) : std::nullopt;
    if (!affine) {
        out += fmt::format(R"(<path class="face" data-face="{}" d="{}" fill="{}"/>)", name, d,
                           shaded(look.colour, face.brightness));
        return;
    }
    const std::string clip_id = fmt::format("armlint-clip-{}-{}", element, name);
    const auto& m = *affine;
    out += fmt::format(
        R"~(<clipPath id="{0}"><path d="{1}"/></clipPath><g class="face" data-face="{2}" )~"
        R"~(clip-path="url(#{0})"><use href="#armlint-tex-{3}" transform="matrix({4} {5} {6} {7} )~"
        R"~({8} {9})"/><path class="shade" d="{1}" fill-opacity="{10}"/></g>)~",
        clip_id, d, name, texture, number(m[0], 4), number(m[1], 4), number(m[2], 4),
        number(m[3], 4), number(m[4], 3), number(m[5], 3), number(1 - face.brightness, 3));
}

// The block's floor (y = 0) as a 4-pixel grid, under the model.
void render_floor(std::string& out, const PreviewStyle& style, const Pixels& to_px) {
    const View view = make_view(style.view);
    const auto at = [&](double x, double z) {
        const ScreenPoint p = project(view, {x, 0, z});
        return to_px({p.x, p.y});
    };
    out += R"(<g class="floor">)";
    for (int i = 0; i <= 4; ++i) {
        const double f = i / 4.0;
        for (const auto& [a, b] : {std::pair{at(f, 0), at(f, 1)}, std::pair{at(0, f), at(1, f)}}) {
            out += fmt::format(R"(<line x1="{}" y1="{}" x2="{}" y2="{}"{}/>)", number(a[0]),
                               number(a[1]), number(b[0]), number(b[1]),
                               i == 0 || i == 4 ? R"( class="edge")" : "");
        }
    }
    out += "</g>";
}

// The compass points, to tell the views apart. A direction the view shows across the screen is
// named in the margin, where the line from the floor's centre through the middle of that floor
// edge leaves the model's area: never over the model (whose area every frame fits in) nor the
// legend, like the letters on a map's border. The two that point at and away from the camera
// (front, side) are named in the top margin, as where the camera is and where it looks.
void render_compass(std::string& out, const PreviewStyle& style, const Pixels& to_px, double width,
                    double height) {
    const View view = make_view(style.view);
    const auto at = [&](double x, double z) {
        const ScreenPoint p = project(view, {x, 0, z});
        return to_px({p.x, p.y});
    };
    struct Direction {
        const char* letter;
        double x, z;  // the middle of its floor edge
    };
    constexpr std::array<Direction, 4> kCompass = {
        {{"N", 0.5, 0}, {"E", 1, 0.5}, {"S", 0.5, 1}, {"W", 0, 0.5}}};
    constexpr double kInset = 12;  // pixels from the model's area into the margin
    const Point2 centre = at(0.5, 0.5);
    const char* near = nullptr;
    const char* far = nullptr;
    out += R"(<g class="compass">)";
    for (const Direction& d : kCompass) {
        const Point2 edge = at(d.x, d.z);
        const double dx = edge[0] - centre[0], dy = edge[1] - centre[1];
        const double length = std::hypot(dx, dy);
        if (length < 1) {  // edge-on: the direction points at or away from the camera
            const double depth = project(view, {d.x, 0, d.z}).depth;
            (depth > project(view, {0.5, 0, 0.5}).depth ? near : far) = d.letter;
            continue;
        }
        const double ux = dx / length, uy = dy / length;
        // How far the line runs inside the model's area [margin, size - margin].
        double run = std::numeric_limits<double>::max();
        if (ux > 1e-9) run = std::min(run, (width - kMargin - centre[0]) / ux);
        if (ux < -1e-9) run = std::min(run, (kMargin - centre[0]) / ux);
        if (uy > 1e-9) run = std::min(run, (height - kMargin - centre[1]) / uy);
        if (uy < -1e-9) run = std::min(run, (kMargin - centre[1]) / uy);
        // The letter's middle there, kept inside the picture; 4 pixels above its baseline.
        const double x = std::clamp(centre[0] + ux * (run + kInset), 8.0, width - 8);
        const double y = std::clamp(centre[1] + uy * (run + kInset), 8.0, height - 8);
        out += fmt::format(R"(<text class="compass" data-direction="{}" x="{}" y="{}">{}</text>)",
                           d.letter, number(x), number(y + 4), d.letter);
    }
    if (near != nullptr && far != nullptr) {
        out +=
            fmt::format(R"(<text class="compass camera" data-direction="{0} {1}" x="{2}" y="16">)"
                        R"(seen from the {0}, looking {1}</text>)",
                        near, far, number(kMargin));
    }
    out += "</g>";
}

// The legend notes as lines of at most `width` pixels (7 pixels a character, 13px text), broken
// between words.
std::vector<std::string> note_lines(const PreviewStyle& style, double width) {
    const auto fits = static_cast<std::size_t>(std::max(width / 7, 20.0));
    std::vector<std::string> lines;
    for (const std::string& note : style.legend_notes) {
        std::string line;
        std::size_t from = 0;
        while (from < note.size()) {
            const std::size_t space = std::min(note.find(' ', from), note.size());
            const std::string word = note.substr(from, space - from);
            if (!line.empty() && printable(line + " " + word).size() > fits) {
                lines.push_back(line);
                line.clear();
            }
            line += (line.empty() ? "" : " ") + word;
            from = space + 1;
        }
        if (!line.empty()) lines.push_back(line);
    }
    return lines;
}

// Where each legend entry goes: rows that fit `width` pixels. Text width is estimated at 7.5
// pixels a character (13px sans-serif), enough to keep entries apart.
std::vector<Point2> legend_positions(const PreviewStyle& style, double width) {
    std::vector<Point2> positions;
    double x = 0, y = kLegendRow;
    for (const LegendEntry& entry : style.legend) {
        const double entry_width = 28 + 7.5 * static_cast<double>(printable(entry.label).size());
        if (x > 0 && x + entry_width > width) x = 0, y += kLegendRow;
        positions.push_back({x, y});
        x += entry_width;
    }
    return positions;
}

// The baseline of the last entry row (the caption's, 0, when there are no entries).
double last_entry_row(const PreviewStyle& style, double width) {
    const std::vector<Point2> positions = legend_positions(style, width);
    return positions.empty() ? 0 : positions.back()[1];
}

double legend_height(const PreviewStyle& style, double width) {
    const auto notes = static_cast<double>(note_lines(style, width).size());
    return last_entry_row(style, width) + (notes + 1) * kLegendRow;
}

void render_legend(std::string& out, const PreviewStyle& style, const FrameLabel& label, double top,
                   double width) {
    out +=
        fmt::format(R"~(<g class="legend" transform="translate({} {})">)~", kMargin, number(top));
    out +=
        fmt::format(R"(<text class="caption" y="0">{}t = {} · {} view</text>)",
                    label.clip.empty() ? "no clip · " : "clip " + escape_markup(label.clip) + " · ",
                    format_float(label.t), kViewNames[static_cast<std::size_t>(style.view)]);
    const std::vector<Point2> positions = legend_positions(style, width);
    for (std::size_t i = 0; i < style.legend.size(); ++i) {
        const auto [x, y] = positions[i];
        out += fmt::format(
            R"(<rect x="{}" y="{}" width="12" height="12" fill="{}"/><text x="{}" y="{}">{}</text>)",
            number(x), number(y - 10), style.legend[i].colour, number(x + 16), number(y),
            escape_markup(style.legend[i].label));
    }
    double y = last_entry_row(style, width);
    for (const std::string& line : note_lines(style, width)) {
        y += kLegendRow;
        out +=
            fmt::format(R"(<text class="note" y="{}">{}</text>)", number(y), escape_markup(line));
    }
    out += "</g>";
}

}  // namespace

PreviewStyle fit_style(PreviewStyle style, double size) {
    const View view = make_view(style.view);
    for (double x : {0.0, 1.0}) {
        for (double z : {0.0, 1.0}) {
            const ScreenPoint p = project(view, {x, 0, z});
            style.bounds.include({p.x, p.y});
        }
    }
    const double extent = std::max(
        {style.bounds.max_x - style.bounds.min_x, style.bounds.max_y - style.bounds.min_y, 1e-3});
    style.scale = std::clamp(size / extent, 16.0, 1024.0);
    return style;
}

std::string preview_css() {
    return ".armlint-preview{background:#f4f2ee;font:13px sans-serif}"
           ".armlint-preview .face{stroke:#000;stroke-opacity:.28;stroke-width:1;"
           "stroke-linejoin:round;vector-effect:non-scaling-stroke}"
           ".armlint-preview .shade{fill:#000;stroke:#000;stroke-opacity:.28;"
           "vector-effect:non-scaling-stroke}"
           ".armlint-preview .greyed{filter:grayscale(1);opacity:.35}"
           ".armlint-preview .floor line{stroke:#cfc8bb;stroke-width:1}"
           ".armlint-preview .floor line.edge{stroke:#a79f90}"
           ".armlint-preview .compass text{fill:#8a8274;font-size:12px;text-anchor:middle}"
           ".armlint-preview .compass text.camera{text-anchor:start}"
           ".armlint-preview .legend text{fill:#333}"
           ".armlint-preview .legend .caption{font-weight:bold}"
           ".armlint-preview .legend .note{fill:#6b5a2e}";
}

std::string texture_defs(const PreviewStyle& style) {
    std::string out;
    for (std::size_t k = 0; k < style.textures.size(); ++k) {
        out += fmt::format(
            R"(<image id="armlint-tex-{}" width="16" height="{}" preserveAspectRatio="none" )"
            R"(style="image-rendering:pixelated" href="data:image/png;base64,{}"/>)",
            k, number(style.textures[k].uv_height, 4), base64(style.textures[k].png));
    }
    return out;
}

std::string render_preview_frame(const PreviewStyle& style, const Scene& scene,
                                 const FrameLabel& label, bool standalone) {
    const Pixels to_px{style};
    const double width = (style.bounds.max_x - style.bounds.min_x) * style.scale + 2 * kMargin;
    const double model_height =
        (style.bounds.max_y - style.bounds.min_y) * style.scale + 2 * kMargin;
    const double legend_width = std::max(width - 2 * kMargin, 240.0);
    const double height =
        model_height +
        (standalone ? kLegendGap + legend_height(style, legend_width) - kLegendRow / 2 : 0);
    // Pixels per block and where the block's centre is: a point p of the block is drawn at
    // centre + scale * (p - 0.5) along the view's right and down.
    const Point2 centre = to_px({0, 0});
    std::string out = fmt::format(
        R"(<svg xmlns="http://www.w3.org/2000/svg" class="armlint-preview" width="{0}" )"
        R"(height="{1}" viewBox="0 0 {0} {1}" data-t="{2}" data-clip="{3}" data-view="{4}" )"
        R"(data-scale="{5}" data-centre="{6} {7}">)",
        number(std::ceil(width)), number(std::ceil(height)), format_float(label.t),
        escape_markup(label.clip), kViewNames[static_cast<std::size_t>(style.view)],
        number(style.scale, 4), number(centre[0], 4), number(centre[1], 4));
    if (standalone) {
        out += "<style>" + preview_css() + "</style><defs>" + texture_defs(style) + "</defs>";
        out += fmt::format(R"(<rect width="100%" height="100%" fill="#f4f2ee"/>)");
    }
    render_floor(out, style, to_px);
    for (const SceneElement& element : scene.elements) {
        const ElementLook& look = style.elements.at(element.index);
        out += fmt::format(R"(<g data-element="{}" data-joint="{}" data-moved="{}"{}>)",
                           element.index, escape_markup(look.joint), element.moved,
                           look.greyed ? R"( class="greyed")" : "");
        for (const SceneFace& face : element.faces)
            render_face(out, face, look, element.index, to_px);
        out += "</g>";
    }
    render_compass(out, style, to_px, width, model_height);
    if (standalone) render_legend(out, style, label, model_height + kLegendGap, legend_width);
    return out + "</svg>\n";
}

}  // namespace armlint::render
