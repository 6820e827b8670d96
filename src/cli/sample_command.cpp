// `armlint sample FILE`: dry-run clips exactly as Forge evaluates them.
#include <cstdint>
#include <cstdio>
#include <memory>
#include <set>

#include <filesystem>

#include "armlint/check.hpp"
#include "armlint/java_numbers.hpp"
#include "armlint/report.hpp"
#include "armlint/sample_report.hpp"
#include "armlint/utf8.hpp"
#include "cli/checked_armature.hpp"
#include "cli/commands.hpp"
#include "cli/render_io.hpp"
#include "cli/sample_elements.hpp"
#include "cli/sample_list.hpp"
#include "cli/sample_state_machine.hpp"
#include "cli/sample_stream.hpp"
#include "cli/usage.hpp"
#include "core/name_list.hpp"
#include "pack/input_path.hpp"

namespace armlint::cli {

namespace {

struct SampleSettings {
    std::string file;
    std::string stdin_filename = "<stdin>";
    std::vector<std::string> clips;
    std::vector<std::string> times;  // "0.25,0.5" pieces, parsed as float32
    std::int64_t steps = 8;          // wide, so that a huge N gets the message naming the maximum
    std::vector<std::string> joints;
    bool matrix = false;
    bool elements = false;
    std::vector<std::string> polls;   // "FROM:TO" pieces
    std::string state;                // an ASM's state; empty: its start state
    std::vector<std::string> params;  // an ASM's custom parameters, "name=value"
    std::string format = "table";
    unsigned jobs = 0;  // 0: one per core
    std::string list;   // --list: clips, joints or states; empty: sample
};

// Times are float32, read the way Java's Float.parseFloat reads them.
std::optional<float> parse_time(const std::string& text) {
    return java_parse_float(text);
}

std::string list_names(const std::set<std::string>& names) {
    return name_list({names.begin(), names.end()});
}

// Checks the requested clip and joint names against the armature; prints why not on failure.
bool names_exist(const Armature& armature, const SampleSettings& s, const std::string& file) {
    std::set<std::string> clips, joints;
    for (const Clip& clip : armature.clips) {
        clips.insert(clip.name);
        for (const JointClip& jc : clip.joint_clips)
            joints.insert(jc.joint);
    }
    for (const Joint& joint : armature.joints)
        joints.insert(joint.name);
    for (const std::string& c : s.clips) {
        if (clips.count(c) == 0) {
            print_error("no clip `" + printable(c) + "` in " + file +
                        "; its clips are: " + list_names(clips));
            return false;
        }
    }
    for (const std::string& j : s.joints) {
        if (joints.count(j) == 0) {
            print_error("no joint `" + printable(j) + "` in " + file +
                        "; its joints are: " + list_names(joints));
            return false;
        }
    }
    return true;
}

bool build_request(const SampleSettings& s, SampleRequest& request) {
    request.clips = s.clips;
    request.joints = s.joints;
    request.with_matrix = s.matrix;
    request.with_elements = s.elements;
    for (const std::string& t : s.times) {
        auto time = parse_time(t);
        if (!time) return print_error("--at: `" + t + "` is not a number"), false;
        request.times.push_back(*time);
    }
    if (s.times.empty()) {
        if (s.steps < 1) return print_error("--steps must be at least 1"), false;
        if (s.steps > kMaxSampleSteps) {
            print_error("--steps must be at most " + std::to_string(kMaxSampleSteps) +
                        " (2^24): above it, the step numbers i of t = i/N are no longer exact "
                        "in float32, Forge's time type");
            return false;
        }
        request.steps = static_cast<std::uint32_t>(s.steps);
    }
    for (const std::string& p : s.polls) {
        const auto colon = p.find(':');
        auto from = colon == std::string::npos ? std::nullopt : parse_time(p.substr(0, colon));
        auto to = colon == std::string::npos ? std::nullopt : parse_time(p.substr(colon + 1));
        if (!from || !to) return print_error("--poll: `" + p + "` is not FROM:TO"), false;
        request.poll_windows.push_back({*from, *to});
    }
    return true;
}

// The file to sample, read like `check` reads it: `-` is standard input. A directory is a
// usage error: sample evaluates one armature.
std::unique_ptr<Source> open_input(const SampleSettings& s, std::string& name) {
    name = s.file == "-" ? printable(s.stdin_filename) : printable(s.file);
    if (s.file == "-") return read_stream(stdin, name);
    std::error_code ec;
    if (std::filesystem::is_directory(s.file, ec)) {
        print_error(name +
                    " is a directory; sample evaluates one armature file (to check every "
                    "file of a folder, use 'armlint check')");
        return nullptr;
    }
    std::string open_error;
    auto source = open_input_path(s.file, kMaxPictureInput, open_error);
    if (!source) print_error("cannot read " + name + ": " + open_error);
    return source;
}

SampleFormat sample_format(const SampleSettings& s) {
    return s.format == "json"  ? SampleFormat::json
           : s.format == "csv" ? SampleFormat::csv
                               : SampleFormat::table;
}

// An ASM is sampled through one state's clip tree: --state and --param, never --clip.
int run_state_machine_sample(Source& source, const SampleSettings& s, const std::string& name) {
    if (!s.clips.empty()) {
        print_error(name +
                    " is an animation state machine: choose what it plays with --state "
                    "NAME, not --clip");
        return kExitUsage;
    }
    StateSampleSettings settings;
    settings.path = s.file == "-" ? s.stdin_filename : s.file;
    settings.name = name;
    settings.state = s.state;
    settings.params = s.params;
    settings.format = sample_format(s);
    settings.list = s.list;
    if (!build_request(s, settings.request)) return kExitUsage;
    // A state is sampled whole (not streamed): its times as a list.
    std::vector<float> times;
    for (std::size_t i = 0; i < request_time_count(settings.request); ++i)
        times.push_back(request_time(settings.request, i));
    settings.request.times = std::move(times);
    settings.request.steps = 0;
    return run_sample_state_machine(source, settings);
}

int run_sample(const SampleSettings& s) {
    std::string name;
    std::unique_ptr<Source> source = open_input(s, name);
    if (!source) return kExitUsage;
    int status = kExitClean;
    bool state_machine = false;
    const std::optional<Armature> armature =
        checked_armature(*source, name, "sampling", "it is not sampled", status, &state_machine);
    if (state_machine) return run_state_machine_sample(*source, s, name);
    if (!armature) return status;
    if (!s.list.empty()) return list_armature_names(*armature, s.list, name);
    if (!s.state.empty() || !s.params.empty()) {
        print_error("--state and --param are for animation state machines; " + name +
                    " is an armature (choose its clips with --clip)");
        return kExitUsage;
    }
    SampleRequest request;
    if (!build_request(s, request) || !names_exist(*armature, s, name)) return kExitUsage;
    ModelElements elements;
    if (s.elements) {
        elements = model_elements(s.file == "-" ? s.stdin_filename : s.file);
        request.model_elements = elements.count;
    }
    const StreamResult result = stream_sample(*armature, name, request, sample_format(s), s.jobs);
    // A reader that stopped early (`| head`) asked for no more: no notes, no errors, exit 0.
    if (result.reader_gone) return kExitClean;
    if (s.elements) note_element_indices(*armature, elements);
    for (const std::string& m : result.errors)
        print_error(m);
    return result.errors.empty() ? kExitClean : kExitErrors;
}

}  // namespace

Runner add_sample_command(Parser& parser) {
    auto s = std::make_shared<SampleSettings>();
    Command cmd = parser.add_command(
        "sample", "Evaluate clips at chosen times exactly as Forge 1.12.2 does (float32)");
    cmd.option("FILE", s->file,
               "The armature or animation state machine file, or - for standard input")
        .text("REQUIRED")
        .required();
    cmd.option("--stdin-filename", s->stdin_filename,
               "The name standard input (-) gets in messages")
        .text("NAME");
    add_list_option(cmd, "--clip", s->clips, "NAME[,NAME...]",
                    "Clips to sample; default: every clip");
    cmd.option("--state", s->state,
               "ASM only: the state whose clip tree is sampled (default: start_state)")
        .text("NAME");
    add_list_option(cmd, "--param", s->params, "NAME=VALUE[,NAME=VALUE...]",
                    "ASM only: parameters the mod's code supplies, e.g. click_time=2.5");
    add_list_option(cmd, "--at", s->times, "T[,T...]", "Times to sample, e.g. 0,0.25,0.5");
    cmd.option("--steps", s->steps,
               "Without --at: sample t = 0, 1/N, ..., (N-1)/N (default: 8; at most " +
                   std::to_string(kMaxSampleSteps) + ")")
        .text("N");
    add_list_option(cmd, "--joint", s->joints, "NAME[,NAME...]",
                    "Joints to show; default: every joint");
    cmd.flag("--matrix", s->matrix, "Show each joint's 4x4 transform");
    cmd.flag("--elements", s->elements, "Show each model element's blended transform");
    add_list_option(cmd, "--poll", s->polls, "FROM:TO[,FROM:TO...]",
                    "Event polls, e.g. 0:0.5,0.5:1");
    cmd.option("--format", s->format,
               "table (default; as wide as the terminal, or $COLUMNS), csv or json")
        .text("table|csv|json")
        .one_of({"table", "csv", "json"});
    cmd.option("-j,--jobs", s->jobs,
               "Evaluate N clips at a time; 0 (the default) means one per core")
        .text("N")
        .in_range(0u, 1024u);
    cmd.option("--list", s->list,
               "Print the names the file offers, one a line, and sample nothing: clips or "
               "joints of an armature (for --clip, --joint), states of an ASM (--state)")
        .text(kListKinds)
        .one_of({"clips", "joints", "states"});
    return [s](const CommandLine&) { return run_sample(*s); };
}

}  // namespace armlint::cli
