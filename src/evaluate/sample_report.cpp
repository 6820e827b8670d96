// Building the `armlint sample` result: which clips, joints, elements and polls to evaluate.
// All arithmetic lives in the evaluator functions; this file only selects and collects.
#include "armlint/sample_report.hpp"

#include <algorithm>

namespace armlint {

namespace {

bool wanted(const std::vector<std::string>& filter, const std::string& name) {
    return filter.empty() || std::find(filter.begin(), filter.end(), name) != filter.end();
}

JointSample sample_joint(const Clip& clip, const JointClip& joint_clip, float t, bool with_matrix) {
    JointSample sample;
    sample.joint = joint_clip.joint;
    EvalResult<JointPose> pose = evaluate_joint_clip(joint_clip, clip.loop, t);
    if (!pose) {
        sample.error = pose.error();
        sample.error->clip = clip.name;
        return sample;
    }
    for (int slot = 0; slot < kVariableCount; ++slot) {
        const std::optional<float>& value = pose->track_values[static_cast<std::size_t>(slot)];
        if (value) sample.variables.push_back({static_cast<Variable>(slot), *value});
    }
    if (with_matrix) sample.matrix = pose_matrix(*pose);
    return sample;
}

std::vector<ElementSample> sample_elements(const Armature& armature, const Clip& clip, float t,
                                           std::optional<std::size_t> model_elements) {
    std::vector<ElementSample> elements;
    for (std::int32_t index : element_indices(armature)) {
        if (model_elements && (index < 0 || static_cast<std::size_t>(index) >= *model_elements)) {
            continue;
        }
        ElementSample element;
        element.index = index;
        EvalResult<std::optional<Matrix4>> matrix = element_transform(armature, clip, index, t);
        if (matrix) {
            element.matrix = *matrix;
        } else {
            element.error = matrix.error();
        }
        elements.push_back(std::move(element));
    }
    return elements;
}

TimeSample sample_time(const Armature& armature, const Clip& clip, float t,
                       const SampleRequest& request) {
    TimeSample sample;
    sample.t = t;
    for (const JointClip& joint_clip : clip.joint_clips) {
        if (!wanted(request.joints, joint_clip.joint)) continue;
        sample.joints.push_back(sample_joint(clip, joint_clip, t, request.with_matrix));
    }
    if (request.with_elements)
        sample.elements = sample_elements(armature, clip, t, request.model_elements);
    return sample;
}

PollSample sample_poll(const Clip& clip, PollWindow window) {
    PollSample poll;
    poll.window = window;
    EvalResult<std::vector<FiredEvent>> fired = past_events(clip, window.from, window.to);
    if (fired) {
        poll.fired = *fired;
    } else {
        poll.error = fired.error();
    }
    return poll;
}

ClipSample sample_clip(const Armature& armature, const Clip& clip, const SampleRequest& request) {
    ClipSample result;
    result.name = clip.name;
    result.loop = clip.loop;
    // A clip whose initialisation throws fails on every apply and poll alike.
    result.error = clip_init_error(clip);
    if (result.error) return result;
    for (float t : request.times)
        result.samples.push_back(sample_time(armature, clip, t, request));
    for (PollWindow window : request.poll_windows)
        result.polls.push_back(sample_poll(clip, window));
    return result;
}

ClipSample unknown_clip(const std::string& name) {
    ClipSample result;
    result.name = name;
    EvalError error;
    error.kind = EvalErrorKind::unknown_clip;
    error.clip = name;
    error.detail = "the armature has no such clip (Forge logs an error and uses the identity clip)";
    result.error = error;
    return result;
}

}  // namespace

SampleReport sample_armature(const Armature& armature, std::string_view file,
                             const SampleRequest& request) {
    SampleReport report;
    report.file = std::string(file);
    report.with_matrix = request.with_matrix;
    report.with_elements = request.with_elements;
    report.with_events = !request.poll_windows.empty();
    if (request.clips.empty()) {
        for (const Clip& clip : armature.clips) {
            report.clips.push_back(sample_clip(armature, clip, request));
        }
        return report;
    }
    for (const std::string& name : request.clips) {
        auto clip = std::find_if(armature.clips.begin(), armature.clips.end(),
                                 [&](const Clip& c) { return c.name == name; });
        report.clips.push_back(clip == armature.clips.end()
                                   ? unknown_clip(name)
                                   : sample_clip(armature, *clip, request));
    }
    return report;
}

void render_sample_piece(std::string& out, const SampleReport& report, SampleFormat format,
                         SamplePiece piece, bool first_clip) {
    switch (format) {
        case SampleFormat::table:
            return render_sample_table_piece(out, report, piece);
        case SampleFormat::csv:
            return render_sample_csv_piece(out, report, piece);
        case SampleFormat::json:
            return render_sample_json_piece(out, report, piece, first_clip);
    }
}

std::string render_sample(const SampleReport& report, SampleFormat format) {
    switch (format) {
        case SampleFormat::table:
            return render_sample_table(report);
        case SampleFormat::csv:
            return render_sample_csv(report);
        case SampleFormat::json:
            return render_sample_json(report);
    }
    return render_sample_table(report);
}

}  // namespace armlint
