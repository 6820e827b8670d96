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
                       const SampleRequest& request, TimeParts parts) {
    TimeSample sample;
    sample.t = t;
    const bool with_matrix = request.with_matrix && parts == TimeParts::all;
    for (const JointClip& joint_clip : clip.joint_clips) {
        if (!wanted(request.joints, joint_clip.joint)) continue;
        sample.joints.push_back(sample_joint(clip, joint_clip, t, with_matrix));
    }
    if (request.with_elements && parts == TimeParts::all)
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

// Everything of the clip but its times: the polls are few (one per --poll window).
ClipSample clip_header(const Clip& clip, const SampleRequest& request) {
    ClipSample result;
    result.name = clip.name;
    result.loop = clip.loop;
    // A clip whose initialisation throws fails on every apply and poll alike.
    result.error = clip_init_error(clip);
    if (result.error) return result;
    for (PollWindow window : request.poll_windows)
        result.polls.push_back(sample_poll(clip, window));
    return result;
}

ClipSample unknown_clip(std::string_view name) {
    ClipSample result;
    result.name = std::string(name);
    EvalError error;
    error.kind = EvalErrorKind::unknown_clip;
    error.clip = result.name;
    error.detail = "the armature has no such clip (Forge logs an error and uses the identity clip)";
    result.error = error;
    return result;
}

bool no_times(TimeParts, const TimeSampleSink&) {
    return true;
}

ClipStream stream_of(const Armature& armature, const Clip& clip, const SampleRequest& request) {
    ClipStream stream{clip_header(clip, request), no_times};
    if (stream.header.error) return stream;
    stream.for_each_time = [&armature, &clip, &request](TimeParts parts,
                                                        const TimeSampleSink& sink) {
        const std::size_t count = request_time_count(request);
        for (std::size_t i = 0; i < count; ++i) {
            if (!sink(sample_time(armature, clip, request_time(request, i), request, parts))) {
                return false;
            }
        }
        return true;
    };
    return stream;
}

ClipSample collected(ClipStream stream) {
    ClipSample clip = std::move(stream.header);
    stream.for_each_time(TimeParts::all, [&clip](const TimeSample& sample) {
        clip.samples.push_back(sample);
        return true;
    });
    return clip;
}

}  // namespace

std::size_t request_time_count(const SampleRequest& request) {
    return request.times.empty() ? request.steps : request.times.size();
}

float request_time(const SampleRequest& request, std::size_t i) {
    if (!request.times.empty()) return request.times[i];
    return static_cast<float>(i) / static_cast<float>(request.steps);
}

ClipStream stream_clip(const Armature& armature, std::string_view name,
                       const SampleRequest& request) {
    auto clip = std::find_if(armature.clips.begin(), armature.clips.end(),
                             [&](const Clip& c) { return c.name == name; });
    if (clip == armature.clips.end()) return {unknown_clip(name), no_times};
    return stream_of(armature, *clip, request);
}

ClipStream stored_clip(const ClipSample& clip) {
    ClipStream stream{ClipSample{clip.name, clip.loop, clip.error, {}, clip.polls}, {}};
    stream.for_each_time = [&clip](TimeParts, const TimeSampleSink& sink) {
        for (const TimeSample& sample : clip.samples) {
            if (!sink(sample)) return false;
        }
        return true;
    };
    return stream;
}

SampleReport sample_armature(const Armature& armature, std::string_view file,
                             const SampleRequest& request) {
    SampleReport report;
    report.file = std::string(file);
    report.with_matrix = request.with_matrix;
    report.with_elements = request.with_elements;
    report.with_events = !request.poll_windows.empty();
    if (request.clips.empty()) {
        for (const Clip& clip : armature.clips)
            report.clips.push_back(collected(stream_of(armature, clip, request)));
    }
    for (const std::string& name : request.clips)
        report.clips.push_back(collected(stream_clip(armature, name, request)));
    return report;
}

}  // namespace armlint
