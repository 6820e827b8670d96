// `armlint preview ARMATURE`: the model's cuboids moved by the evaluator's element transforms,
// one frame as SVG or every frame of every clip as an interactive offline page.
#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <memory>

#include "armlint/java_numbers.hpp"
#include "cli/commands.hpp"
#include "cli/render_io.hpp"
#include "cli/usage.hpp"
#include "pack/input_path.hpp"
#include "render/preview_assets.hpp"
#include "render/preview_data.hpp"
#include "render/preview_html.hpp"

namespace armlint::cli {

namespace {

struct PreviewSettings {
    std::string file;
    std::string model;
    std::vector<std::string> asset_folders;  // --assets, as `check --assets`
    std::vector<std::string> clips;          // HTML: these (default every one); SVG: at most one
    std::string at;                          // float32 as Java reads it; default 0
    std::string view = "iso";
    int frames = 60;
    bool highlight_moving = false;
    std::string format;
    std::string output;
};

// Tableau's ten colours without its grey, which is kept for elements no joint holds.
constexpr std::array<const char*, 9> kJointColours = {"#4e79a7", "#f28e2b", "#e15759",
                                                      "#76b7b2", "#59a14f", "#edc948",
                                                      "#b07aa1", "#ff9da7", "#9c755f"};
constexpr const char* kNoJointColour = "#bab0ac";

// Joint j's colour: the palette, then darker, then lighter, so that up to 27 joints differ.
std::string joint_colour(std::size_t joint) {
    const std::string base = kJointColours[joint % kJointColours.size()];
    const std::size_t round = joint / kJointColours.size() % 3;
    if (round == 0) return base;
    unsigned rgb = 0;
    std::sscanf(base.c_str() + 1, "%6x", &rgb);
    std::string out = "#";
    for (int shift : {16, 8, 0}) {
        const unsigned c = rgb >> shift & 0xFF;
        const unsigned mixed = round == 1 ? c * 6 / 10 : c + (255 - c) / 2;
        out += fmt::format("{:02x}", mixed);
    }
    return out;
}

render::PreviewStyle base_style(const Armature& armature, const render::PreviewAssets& assets,
                                render::ViewKind view) {
    render::PreviewStyle style;
    style.view = view;
    style.textures = assets.textures;
    const std::size_t count = assets.model.elements.size();
    const auto owners = render::element_joints(armature, count);
    std::vector<bool> in_legend(armature.joints.size() + 1, false);
    for (std::size_t i = 0; i < count; ++i) {
        render::ElementLook look;
        look.face_texture = assets.face_texture[i];
        const std::size_t slot = owners[i] ? *owners[i] : armature.joints.size();
        look.colour = owners[i] ? joint_colour(*owners[i]) : kNoJointColour;
        if (owners[i]) look.joint = armature.joints[*owners[i]].name;
        const auto& faces = assets.model.elements[i].faces;
        for (std::size_t f = 0; f < faces.size(); ++f) {
            if (faces[f] && look.face_texture[f] < 0) in_legend[slot] = true;  // a flat face
        }
        style.elements.push_back(look);
    }
    for (std::size_t j = 0; j < in_legend.size(); ++j) {
        if (!in_legend[j]) continue;
        style.legend.push_back(j < armature.joints.size()
                                   ? render::LegendEntry{armature.joints[j].name, joint_colour(j)}
                                   : render::LegendEntry{"no joint", kNoJointColour});
    }
    style.legend_notes = assets.legend_notes;
    return style;
}

struct RenderedClip {
    render::ClipFrames frames;
    std::vector<render::Scene> scenes;
};

RenderedClip render_clip(const Armature& armature, const Clip* clip,
                         const render::PreviewAssets& assets, const std::vector<float>& times,
                         const render::View& view) {
    RenderedClip out;
    const std::size_t count = assets.model.elements.size();
    if (clip) {
        out.frames = render::clip_frames(armature, *clip, count, times);
    } else {
        out.frames.frames.push_back({0, std::vector<std::optional<Matrix4>>(count)});
    }
    for (const render::PreviewFrame& frame : out.frames.frames)
        out.scenes.push_back(render::build_scene(assets.model.elements, frame.transforms, view));
    return out;
}

render::PreviewStyle clip_style(render::PreviewStyle style, const RenderedClip& clip,
                                bool highlight_moving) {
    if (!highlight_moving) return style;
    const auto moved = render::moved_elements(clip.frames, style.elements.size());
    for (std::size_t i = 0; i < style.elements.size(); ++i)
        style.elements[i].greyed = !moved[i];
    return style;
}

// Every frame fits one frame size, so that the model does not jump from frame to frame.
render::PreviewStyle fitted(render::PreviewStyle style, const std::vector<RenderedClip>& clips,
                            const render::Scene& rest) {
    style.bounds = rest.bounds;
    for (const RenderedClip& clip : clips) {
        for (const render::Scene& scene : clip.scenes)
            style.bounds.merge(scene.bounds);
    }
    return render::fit_style(style, 560);
}

bool report_errors(const std::vector<RenderedClip>& clips) {
    bool any = false;
    for (const RenderedClip& clip : clips) {
        for (const EvalError& error : clip.frames.errors)
            print_error(error.message()), any = true;
    }
    return any;
}

std::optional<render::ViewKind> parse_view(const std::string& name) {
    for (std::size_t v = 0; v < render::kViewNames.size(); ++v) {
        if (render::kViewNames[v] == name) return static_cast<render::ViewKind>(v);
    }
    return std::nullopt;
}

const Clip* find_clip(const Armature& armature, const std::string& name) {
    auto it = std::find_if(armature.clips.begin(), armature.clips.end(),
                           [&](const Clip& c) { return c.name == name; });
    return it == armature.clips.end() ? nullptr : &*it;
}

// --clip names clips of the armature, and one clip only for an SVG frame; else a usage error.
bool clips_exist(const Armature& armature, const PreviewSettings& s) {
    for (const std::string& name : s.clips) {
        if (find_clip(armature, name)) continue;
        std::vector<std::string> names;
        for (const Clip& clip : armature.clips)
            names.push_back(clip.name);
        print_error("no clip `" + name + "` in " + s.file + "; its clips are: " + name_list(names));
        return false;
    }
    if (s.clips.size() > 1 && picture_format(s.format, s.output) != "html") {
        print_error("an SVG frame shows one clip, and --clip names " +
                    std::to_string(s.clips.size()) +
                    "; give one, or play several in an HTML page (--format html)");
        return false;
    }
    return true;
}

std::string render_html(const Armature& armature, const render::PreviewAssets& assets,
                        const PreviewSettings& s, render::PreviewStyle style, bool& failed) {
    const render::View view = render::make_view(style.view);
    const std::vector<float> times = render::cycle_times(s.frames);
    std::vector<const Clip*> chosen;
    for (const Clip& clip : armature.clips) {
        if (s.clips.empty() ||
            std::find(s.clips.begin(), s.clips.end(), clip.name) != s.clips.end()) {
            chosen.push_back(&clip);
        }
    }
    if (chosen.empty()) chosen.push_back(nullptr);  // no clips: the rest pose alone
    std::vector<RenderedClip> clips;
    for (const Clip* clip : chosen)
        clips.push_back(render_clip(armature, clip, assets, times, view));
    failed = report_errors(clips);
    style = fitted(style, clips, render_clip(armature, nullptr, assets, times, view).scenes[0]);
    render::HtmlPreview page{s.file, {"model: " + assets.model_path}, {}};
    page.notes.insert(page.notes.end(), assets.notes.begin(), assets.notes.end());
    for (RenderedClip& clip : clips) {
        page.clips.push_back({clip.frames.name, clip.frames.loop, clip.frames.events, {}, {}, {}});
        for (const render::PreviewFrame& frame : clip.frames.frames)
            page.clips.back().times.push_back(frame.t);
        // Each clip greys what it never moves.
        for (const render::ElementLook& look : clip_style(style, clip, s.highlight_moving).elements)
            page.clips.back().greyed.push_back(look.greyed);
        page.clips.back().frames = std::move(clip.scenes);
    }
    return render::render_preview_html(style, page);
}

std::string render_svg(const Armature& armature, const render::PreviewAssets& assets,
                       const PreviewSettings& s, float t, render::PreviewStyle style,
                       bool& failed) {
    const render::View view = render::make_view(style.view);
    const Clip* clip = s.clips.empty() ? (armature.clips.empty() ? nullptr : &armature.clips[0])
                                       : find_clip(armature, s.clips[0]);
    // The frame fits the whole cycle's frame size, as the same frame of the HTML page does.
    std::vector<RenderedClip> cycle{
        render_clip(armature, clip, assets, render::cycle_times(s.frames), view)};
    RenderedClip frame = render_clip(armature, clip, assets, {t}, view);
    failed = report_errors({frame});
    cycle.push_back(frame);
    style = fitted(style, cycle, render_clip(armature, nullptr, assets, {0}, view).scenes[0]);
    style = clip_style(style, cycle[0], s.highlight_moving);
    return render::render_preview_frame(style, frame.scenes[0], {clip ? clip->name : "", t}, true);
}

int run_preview(const PreviewSettings& s) {
    int status = kExitClean;
    const std::optional<Armature> armature = load_checked_armature(s.file, status);
    if (!armature) return status;
    const std::optional<float> t = s.at.empty() ? std::optional<float>(0) : java_parse_float(s.at);
    if (!t) return print_error("--at: `" + s.at + "` is not a number"), kExitUsage;
    if (!clips_exist(*armature, s)) return kExitUsage;
    // The model, its parents and the textures: files, or members of the armature's jar.
    const render::ReadFile read_file = [](const std::string& path) {
        std::string error;
        return read_input_path(path, kMaxPictureInput, error);
    };
    std::string error;
    const std::optional<render::PreviewAssets> assets =
        render::load_preview_assets(s.file, s.model, s.asset_folders, read_file, error);
    if (!assets) return print_error(error), kExitUsage;  // an unreadable path
    print_note("model " + assets->model_path);
    for (const std::string& note : assets->notes)
        print_note(note);
    // Elements in a parent armlint cannot read are not none: their count is unknown (M603).
    if (assets->model.unresolved_parent.empty()) {
        for (const std::string& note :
             render::out_of_range_indices(*armature, assets->model.elements.size()))
            print_note(note);
    }
    const render::PreviewStyle style = base_style(*armature, *assets, *parse_view(s.view));
    bool failed = false;
    const std::string text = picture_format(s.format, s.output) == "html"
                                 ? render_html(*armature, *assets, s, style, failed)
                                 : render_svg(*armature, *assets, s, *t, style, failed);
    const int written = write_picture(s.output, text);
    return written != kExitClean ? written : failed ? kExitErrors : kExitClean;
}

}  // namespace

Runner add_preview_command(Parser& parser) {
    auto s = std::make_shared<PreviewSettings>();
    Command cmd = parser.add_command(
        "preview", "Draw the model moved by a clip, as Forge moves it (SVG frame, HTML player)");
    cmd.option("ARMATURE", s->file, "The armature file").text("REQUIRED").required();
    cmd.option("--model", s->model,
               "The model JSON (default: models/<P>.json for armatures/<P>.json)")
        .text("PATH");
    cmd.option("--assets", s->asset_folders,
               "An extracted assets/ folder (vanilla's, a dependency's) where model parents "
               "and textures outside the pack are looked up; repeatable")
        .text("DIR")
        .one_value_each()
        .existing_directory();
    add_list_option(cmd, "--clip", s->clips, "NAME[,NAME...]",
                    "Clips to draw (default: SVG the first clip, HTML every clip); an SVG "
                    "frame shows one clip");
    cmd.option("--at", s->at, "SVG: the clip time of the frame (default 0)").text("T");
    std::string views;
    for (std::string_view v : render::kViewNames)
        views += (views.empty() ? "" : "|") + std::string(v);
    cmd.option("--view", s->view,
               "The camera: iso (default; from the north-west, 30 degrees above, the "
               "inventory's angle), front (from the north), side (from the east) or top "
               "(from above, north up)")
        .text(views)
        .one_of(std::vector<std::string>(render::kViewNames.begin(), render::kViewNames.end()));
    cmd.option("--frames", s->frames, "HTML: frames per cycle, 1 to 1000 (default 60)")
        .text("N")
        .in_range(1, 1000);
    cmd.flag("--highlight-moving", s->highlight_moving,
             "Grey out the elements the clip never moves");
    add_picture_output_options(cmd, s->format, s->output);
    return [s](const CommandLine&) { return run_preview(*s); };
}

}  // namespace armlint::cli
