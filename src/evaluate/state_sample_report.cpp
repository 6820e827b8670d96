// Building the `armlint sample ASM` result: the tree's clip time at each ASM time, the polls, and
// the played armature clip sampled with the same code as `armlint sample ARMATURE` (so that a
// state that plays a clip unchanged prints exactly what sampling the clip does).
#include "armlint/state_sample_report.hpp"

#include <algorithm>

namespace armlint {

namespace {

// The armature clip request: the tree's clip times, and the windows whose ends both evaluate.
SampleRequest armature_request(const StateSampleReport& report, const ClipPlay& play,
                               const MachineContext& context, const StateSampleRequest& request) {
    SampleRequest armature = request.armature;
    armature.clips.assign(1, play.clip->name);
    armature.times.clear();
    armature.poll_windows.clear();
    for (const StateTimeSample& t : report.times) {
        if (t.clip_time) armature.times.push_back(*t.clip_time);
    }
    const ClipNode& root = *context.machine.clip(request.state);
    for (PollWindow window : request.poll_windows) {
        // apply maps both ends of a window through its time value, trigger_positive passes
        // them on: the leaf is polled over the ends' clip times.
        EvalResult<ClipPlay> from = play_clip(root, window.from, context);
        EvalResult<ClipPlay> to = play_clip(root, window.to, context);
        if (from && to) armature.poll_windows.push_back({from->time, to->time});
    }
    return armature;
}

// Every joint of the blended tree at each time that evaluated, from the root.
std::vector<TimeSample> blend_samples(const StateSampleReport& report, const ClipNode& root,
                                      const MachineContext& context,
                                      const std::vector<std::string>& wanted) {
    std::vector<std::string> joints = clip_tree_joints(root, context);
    if (!wanted.empty()) {  // --joint: those, in the tree's order
        std::erase_if(joints, [&](const std::string& j) {
            return std::find(wanted.begin(), wanted.end(), j) == wanted.end();
        });
    }
    std::vector<TimeSample> samples;
    for (const StateTimeSample& t : report.times) {
        if (t.error) continue;
        TimeSample sample;
        sample.t = t.t;
        for (const std::string& joint : joints) {
            JointSample j;
            j.joint = joint;
            EvalResult<Matrix4> matrix = clip_joint_matrix(root, joint, t.t, context);
            if (matrix) {
                j.matrix = *matrix;
            } else {
                j.error = matrix.error();
            }
            sample.joints.push_back(std::move(j));
        }
        samples.push_back(std::move(sample));
    }
    return samples;
}

}  // namespace

StateSampleReport sample_state(const MachineContext& context, std::string_view file,
                               const StateSampleRequest& request) {
    StateSampleReport report;
    report.file = std::string(file);
    report.state = request.state;
    report.with_events = !request.poll_windows.empty();
    const ClipNode* root = context.machine.clip(request.state);
    if (root == nullptr) return report;
    std::optional<ClipPlay> played;
    for (float t : request.times) {
        StateTimeSample sample;
        sample.t = t;
        EvalResult<ClipPlay> play = play_clip(*root, t, context);
        if (!play) {
            sample.error = play.error();
        } else {
            if (!played) played = *play;
            if (!play->plays_identity()) sample.clip_time = play->time;
        }
        report.times.push_back(std::move(sample));
    }
    for (PollWindow window : request.poll_windows)
        report.polls.push_back(
            {window, poll_state(request.state, window.from, window.to, context)});
    if (!played) return report;
    if (played->plays_blend()) {
        report.blend = true;
        report.blend_samples = blend_samples(report, *root, context, request.armature.joints);
        return report;
    }
    if (played->model != nullptr) {
        report.reference = played->model->location + "@" + played->model->name;
        report.model_missing = played->plays_identity();
    }
    if (!played->plays_identity()) {
        report.armature = sample_armature(*played->armature, "",
                                          armature_request(report, *played, context, request));
    }
    return report;
}

std::string_view state_event_effect_name(StateEvent::Effect effect) {
    switch (effect) {
        case StateEvent::Effect::for_mod:
            return "for the mod";
        case StateEvent::Effect::transition:
            return "transition";
        case StateEvent::Effect::dropped:
            return "logged and dropped";
        case StateEvent::Effect::failed:
            return "transition throws";
        case StateEvent::Effect::not_reached:
            return "not reached";
    }
    return "";
}

void collect_state_errors(const StateSampleReport& report, std::vector<std::string>& errors,
                          std::vector<std::string>& not_evaluated) {
    auto add = [&](const EvalError& error) {
        std::vector<std::string>& into =
            error.kind == EvalErrorKind::not_evaluated ? not_evaluated : errors;
        std::string message = error.message();
        if (std::find(into.begin(), into.end(), message) == into.end()) into.push_back(message);
    };
    for (const StateTimeSample& t : report.times) {
        if (t.error) add(*t.error);
    }
    for (const StatePollSample& p : report.polls) {
        if (p.poll.error) add(*p.poll.error);
    }
    for (const TimeSample& t : report.blend_samples) {
        for (const JointSample& j : t.joints) {
            if (j.error) add(*j.error);
        }
    }
    if (!report.armature) return;
    for (const ClipSample& clip : report.armature->clips) {
        if (clip.error) add(*clip.error);
        for (const TimeSample& t : clip.samples) {
            for (const JointSample& j : t.joints) {
                if (j.error) add(*j.error);
            }
            for (const ElementSample& e : t.elements) {
                if (e.error) add(*e.error);
            }
        }
        for (const PollSample& p : clip.polls) {
            if (p.error) add(*p.error);
        }
    }
}

}  // namespace armlint
