// `armlint sample FILE`: dry-run clips exactly as Forge evaluates them.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <set>
#include <thread>

#include "armlint/check.hpp"
#include "armlint/java_numbers.hpp"
#include "armlint/report.hpp"
#include "armlint/sample_report.hpp"
#include "cli/commands.hpp"

namespace armlint::cli {

namespace {

struct SampleSettings {
    std::string file;
    std::vector<std::string> clips;
    std::vector<std::string> times;  // "0.25,0.5" pieces, parsed as float32
    int steps = 8;
    std::vector<std::string> joints;
    bool matrix = false;
    bool elements = false;
    std::vector<std::string> polls;  // "FROM:TO" pieces
    std::string format = "table";
    unsigned jobs = 0;  // 0: one per core
};

void print_error(const std::string& message) {
    std::fprintf(stderr, "armlint: %s\n", message.c_str());
}

// Times are float32, read the way Java's Float.parseFloat reads them.
std::optional<float> parse_time(const std::string& text) {
    return java_parse_float(text);
}

std::string list_names(const std::set<std::string>& names) {
    std::string out;
    for (const std::string& n : names)
        out += (out.empty() ? "" : ", ") + n;
    return out.empty() ? "(none)" : out;
}

// Checks the requested clip and joint names against the armature; prints why not on failure.
bool names_exist(const Armature& armature, const SampleSettings& s) {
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
            print_error("no clip `" + c + "` in " + s.file +
                        "; its clips are: " + list_names(clips));
            return false;
        }
    }
    for (const std::string& j : s.joints) {
        if (joints.count(j) == 0) {
            print_error("no joint `" + j + "` in " + s.file +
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
        for (int i = 0; i < s.steps; ++i) {
            request.times.push_back(static_cast<float>(i) / static_cast<float>(s.steps));
        }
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

// Every evaluation that would throw (or hang) in Forge in `report`, as messages.
void collect_eval_errors(const SampleReport& report, std::set<std::string>& messages) {
    for (const ClipSample& clip : report.clips) {
        if (clip.error) messages.insert(clip.error->message());
        for (const TimeSample& t : clip.samples) {
            for (const JointSample& j : t.joints) {
                if (j.error) messages.insert(j.error->message());
            }
            for (const ElementSample& e : t.elements) {
                if (e.error) messages.insert(e.error->message());
            }
        }
        for (const PollSample& p : clip.polls) {
            if (p.error) messages.insert(p.error->message());
        }
    }
}

// Evaluates and prints one clip at a time, so memory stays bounded however many clips, joints
// and times are asked for. Returns the evaluation errors met.
std::set<std::string> stream_report(const Armature& armature, const std::string& file,
                                    const SampleRequest& request, SampleFormat format,
                                    unsigned jobs) {
    std::vector<std::string> clips = request.clips;
    if (clips.empty()) {
        for (const Clip& clip : armature.clips)
            clips.push_back(clip.name);
    }
    SampleReport header;
    header.file = file;
    header.with_matrix = request.with_matrix;
    header.with_elements = request.with_elements;
    header.with_events = !request.poll_windows.empty();
    std::string out;
    render_sample_piece(out, header, format, SamplePiece::begin, true);
    std::set<std::string> errors;
    // Clips are independent: evaluate and render `jobs` of them at a time on threads, then
    // print them in order.
    const std::size_t batch = std::max(1u, jobs == 0 ? std::thread::hardware_concurrency() : jobs);
    std::vector<std::string> pieces(batch);
    std::vector<std::set<std::string>> batch_errors(batch);
    for (std::size_t first = 0; first < clips.size(); first += batch) {
        const std::size_t count = std::min(batch, clips.size() - first);
        auto work = [&](std::size_t k) {
            SampleRequest one = request;
            one.clips.assign(1, clips[first + k]);
            const SampleReport report = sample_armature(armature, file, one);
            pieces[k].clear();
            render_sample_piece(pieces[k], report, format, SamplePiece::clips, first + k == 0);
            collect_eval_errors(report, batch_errors[k]);
        };
        std::vector<std::thread> threads;
        for (std::size_t k = 1; k < count; ++k)
            threads.emplace_back(work, k);
        work(0);
        for (std::thread& t : threads)
            t.join();
        write_stdout(out);
        out.clear();
        for (std::size_t k = 0; k < count; ++k) {
            write_stdout(pieces[k]);
            errors.merge(batch_errors[k]);
            batch_errors[k].clear();
        }
    }
    render_sample_piece(out, SampleReport{}, format, SamplePiece::end, false);
    write_stdout(out);
    return errors;
}

int run_sample(const SampleSettings& s) {
    std::string open_error;
    auto source = FileSource::open(s.file, open_error);
    if (!source) return print_error("cannot read " + s.file + ": " + open_error), kExitUsage;
    CheckOptions options;
    options.build_armature = true;
    CheckResult checked = check_source(*source, options);
    if (checked.has_errors() || !checked.armature) {
        locate(*source, checked.diagnostics);
        std::vector<FileReport> reports(1);
        reports[0].path = s.file;
        reports[0].diagnostics = std::move(checked.diagnostics);
        reports[0].tally = std::move(checked.tally);
        std::fputs(render_text(reports, {isatty(STDERR_FILENO) != 0, false}).c_str(), stderr);
        print_error(s.file + " has errors; it is not sampled");
        return kExitErrors;
    }
    SampleRequest request;
    if (!build_request(s, request) || !names_exist(*checked.armature, s)) return kExitUsage;
    const SampleFormat format = s.format == "json"  ? SampleFormat::json
                                : s.format == "csv" ? SampleFormat::csv
                                                    : SampleFormat::table;
    const auto errors = stream_report(*checked.armature, s.file, request, format, s.jobs);
    for (const std::string& m : errors)
        std::fprintf(stderr, "error: %s\n", m.c_str());
    return errors.empty() ? kExitClean : kExitErrors;
}

}  // namespace

Runner add_sample_command(CLI::App& app) {
    auto s = std::make_shared<SampleSettings>();
    CLI::App* cmd = app.add_subcommand(
        "sample", "Evaluate clips at chosen times exactly as Forge 1.12.2 does (float32)");
    cmd->add_option("file", s->file, "The armature file")->required();
    cmd->add_option("--clip", s->clips, "A clip to sample (repeatable); default: every clip")
        ->allow_extra_args(false);
    cmd->add_option("--at", s->times, "Times to sample, e.g. 0,0.25,0.5")
        ->delimiter(',')
        ->allow_extra_args(false);
    cmd->add_option("--steps", s->steps, "Without --at: sample t = 0, 1/N, ..., (N-1)/N")
        ->capture_default_str();
    cmd->add_option("--joint", s->joints, "A joint to show (repeatable); default: every joint")
        ->allow_extra_args(false);
    cmd->add_flag("--matrix", s->matrix, "Show each joint's 4x4 transform");
    cmd->add_flag("--elements", s->elements, "Show each model element's blended transform");
    cmd->add_option("--poll", s->polls, "Event polls FROM:TO, e.g. 0:0.5,0.5:1")
        ->delimiter(',')
        ->allow_extra_args(false);
    cmd->add_option("--format", s->format, "Output format")
        ->check(CLI::IsMember({"table", "csv", "json"}))
        ->capture_default_str();
    cmd->add_option("-j,--jobs", s->jobs, "Clips evaluated in parallel (default: one per core)")
        ->check(CLI::Range(0u, 1024u));
    return [s] { return run_sample(*s); };
}

}  // namespace armlint::cli
