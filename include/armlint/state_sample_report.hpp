// `armlint sample ASM --state NAME`: what a state's clip tree plays at chosen ASM times and what
// its polls fire (evaluate_state_machine.hpp), and the armature clip it plays sampled at the
// clip times the tree computes (sample_report.hpp), rendered as a table, CSV or JSON. Pure
// functions, no I/O: the caller resolves model clips and names the armature file.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "armlint/evaluate_state_machine.hpp"
#include "armlint/sample_report.hpp"

namespace armlint {

struct StateSampleRequest {
    std::string state;
    std::vector<float> times;  // ASM times (seconds for blocks)
    std::vector<PollWindow> poll_windows;
    // For the armature clip: joints, with_matrix, with_elements (its clips, times and poll
    // windows are the ones the tree computes).
    SampleRequest armature;
};

struct StateTimeSample {
    float t = 0;
    std::optional<float> clip_time;  // the time the armature clip is sampled at (model leaf)
    std::optional<EvalError> error;  // Forge throws
};

struct StatePollSample {
    PollWindow window;
    StatePoll poll;
};

struct StateSampleReport {
    std::string file;
    std::string state;
    std::size_t table_width = kDefaultTableWidth;
    bool with_events = false;
    // What the tree plays (from the first time that evaluated): the model clip reference as
    // written, empty for an #identity leaf (or when no time evaluated).
    std::string reference;
    bool model_missing = false;  // a model clip Forge does not find: it plays the identity clip
    std::vector<StateTimeSample> times;
    std::vector<StatePollSample> polls;
    // The armature clip at the clip times (and the poll windows mapped through the tree);
    // `file` is left for the caller to name.
    std::optional<SampleReport> armature;
    // A tree that blends (a slerp): each joint's matrix at every time that evaluated, from the
    // state's root (TimeSample.joints with a matrix or an error, no variables).
    bool blend = false;
    std::vector<TimeSample> blend_samples;
};

StateSampleReport sample_state(const MachineContext& context, std::string_view file,
                               const StateSampleRequest& request);

std::string render_state_sample(const StateSampleReport& report, SampleFormat format);

// Every evaluation error of the report (the armature part included), as messages; the
// not_evaluated results separately.
void collect_state_errors(const StateSampleReport& report, std::vector<std::string>& errors,
                          std::vector<std::string>& not_evaluated);

std::string_view state_event_effect_name(StateEvent::Effect effect);

}  // namespace armlint
