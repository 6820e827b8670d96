// `armlint plot FILE`: the curves of every animated variable of the chosen clips, as SVG or an
// offline HTML page, every value from the evaluator.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <set>

#include "cli/commands.hpp"
#include "cli/render_io.hpp"
#include "cli/usage.hpp"
#include "render/plot_data.hpp"
#include "render/plot_svg.hpp"

namespace armlint::cli {

namespace {

struct PlotSettings {
    std::string file;
    std::vector<std::string> clips;
    std::vector<std::string> joints;
    std::string format;  // "" until given: from -o
    std::string output;
};

// Unknown clip or joint names are usage errors naming the ones that exist.
bool names_exist(const Armature& armature, const PlotSettings& s) {
    std::vector<std::string> clips;
    std::set<std::string> joints;
    for (const Clip& clip : armature.clips) {
        clips.push_back(clip.name);
        for (const JointClip& joint_clip : clip.joint_clips)
            joints.insert(joint_clip.joint);
    }
    for (const std::string& c : s.clips) {
        if (std::find(clips.begin(), clips.end(), c) == clips.end()) {
            print_error("no clip `" + c + "` in " + s.file +
                        "; its clips are: " + name_list(clips));
            return false;
        }
    }
    for (const std::string& j : s.joints) {
        if (joints.count(j) == 0) {
            print_error("no animated joint `" + j + "` in " + s.file +
                        "; its animated joints are: " + name_list({joints.begin(), joints.end()}));
            return false;
        }
    }
    return true;
}

// Prints what Forge would throw while playing the clips; true when there was something.
bool report_eval_errors(const std::vector<render::PlotClip>& clips) {
    std::set<std::string> messages;
    for (const render::PlotClip& clip : clips) {
        if (clip.error) messages.insert(clip.error->message());
        for (const render::PlotChart& chart : clip.charts) {
            for (const render::PlotCurve& curve : chart.curves) {
                if (curve.error) messages.insert(curve.error->message());
            }
        }
    }
    for (const std::string& m : messages)
        print_error(m);
    return !messages.empty();
}

int run_plot(const PlotSettings& s) {
    int status = kExitClean;
    const std::optional<Armature> armature = load_checked_armature(s.file, status);
    if (!armature) return status;
    if (!names_exist(*armature, s)) return kExitUsage;
    std::vector<render::PlotClip> clips;
    for (const Clip& clip : armature->clips) {
        if (s.clips.empty() ||
            std::find(s.clips.begin(), s.clips.end(), clip.name) != s.clips.end()) {
            clips.push_back(render::plot_clip(clip, s.joints));
        }
    }
    if (clips.empty()) print_note(s.file + " has no clips: there is nothing to plot");
    const bool failed = report_eval_errors(clips);
    const std::string text = picture_format(s.format, s.output) == "html"
                                 ? render::render_plot_html(s.file, clips)
                                 : render::render_plot_svg(s.file, clips);
    const int written = write_picture(s.output, text);
    return written != kExitClean ? written : failed ? kExitErrors : kExitClean;
}

}  // namespace

Runner add_plot_command(Parser& parser) {
    auto s = std::make_shared<PlotSettings>();
    Command cmd = parser.add_command(
        "plot", "Draw the curves of every animated variable of clips over one cycle (SVG, HTML)");
    cmd.option("FILE", s->file, "The armature file").text("REQUIRED").required();
    add_list_option(cmd, "--clip", s->clips, "NAME[,NAME...]",
                    "Clips to plot; default: every clip");
    add_list_option(cmd, "--joint", s->joints, "NAME[,NAME...]",
                    "Animated joints to plot; default: every animated joint");
    add_picture_output_options(cmd, s->format, s->output);
    return [s](const CommandLine&) { return run_plot(*s); };
}

}  // namespace armlint::cli
