// `armlint sample`: evaluate clips of an Armature at chosen times (Forge-exact, evaluate.hpp)
// and render the numbers as a table, CSV or JSON (src/render/sample). Pure functions, no I/O:
// a streamed document goes to a TextOutput the caller provides.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "armlint/armature.hpp"
#include "armlint/evaluate.hpp"

namespace armlint {

// One pastEvents(from, to) call.
struct PollWindow {
    float from = 0;
    float to = 0;
};

struct SampleRequest {
    std::vector<std::string> clips;  // clip names; empty: every clip, in file order
    std::vector<float> times;        // clip times to evaluate, in this order
    // With no `times`: t = i / steps for i = 0 .. steps - 1, made one at a time when they are
    // evaluated (no list, so that memory does not grow with the number of steps). At most
    // kMaxSampleSteps, so that every i is exact in float32, Forge's time type.
    std::uint32_t steps = 0;
    std::vector<std::string> joints;  // joint filter; empty: every joint clip of the clip
    bool with_matrix = false;         // add each joint's 4x4 transform
    bool with_elements = false;       // add the blended transform of every element index
    // With with_elements: the model's element count when known; indices at or past it name no
    // element (Forge never asks for them) and are left out.
    std::optional<std::size_t> model_elements;
    std::vector<PollWindow> poll_windows;
};

inline constexpr std::uint32_t kMaxSampleSteps = 1u << 24;

// The times a request evaluates: `times`, or the steps.
std::size_t request_time_count(const SampleRequest& request);
float request_time(const SampleRequest& request, std::size_t i);

struct VariableValue {
    Variable variable = Variable::offset_x;
    float value = 0;
};

struct JointSample {
    std::string joint;
    // The variables the joint clip's tracks animate, in Variable enum order, each with its
    // sampled value at t (angle in degrees, origin as written, before Forge's -0.5).
    std::vector<VariableValue> variables;
    std::optional<Matrix4> matrix;  // only with with_matrix (and no error)
    std::optional<EvalError> error;
};

struct ElementSample {
    std::int32_t index = 0;
    std::optional<Matrix4> matrix;  // std::nullopt: drawn untransformed (or error)
    std::optional<EvalError> error;
};

struct TimeSample {
    float t = 0;
    std::vector<JointSample> joints;      // the clip's joint_clips order
    std::vector<ElementSample> elements;  // only with with_elements; ascending index
};

struct PollSample {
    PollWindow window;
    std::vector<FiredEvent> fired;  // newest first
    std::optional<EvalError> error;
};

struct ClipSample {
    std::string name;
    bool loop = false;
    std::optional<EvalError> error;  // clip init failed or unknown clip: nothing else is filled
    std::vector<TimeSample> samples;
    std::vector<PollSample> polls;
};

// The table format fits this many columns unless told otherwise (not a terminal, no $COLUMNS).
inline constexpr std::size_t kDefaultTableWidth = 100;

struct SampleReport {
    std::string file;
    std::size_t table_width = kDefaultTableWidth;  // the table format splits wider tables
    bool with_matrix = false;
    bool with_elements = false;
    bool with_events = false;  // the request had poll windows
    std::vector<ClipSample> clips;
};

SampleReport sample_armature(const Armature& armature, std::string_view file,
                             const SampleRequest& request);

// One clip of a report whose time samples are made on demand, one at a time, instead of held:
// `armlint sample` prints each time as soon as it is evaluated, so its memory does not grow with
// the number of times. `header` has the clip's name, loop flag, error and polls (its `samples`
// stay empty). `for_each_time` calls the sink with every time's sample in request order, anew on
// each call (the table format walks the times more than once), and stops and returns false as
// soon as the sink returns false.
using TimeSampleSink = std::function<bool(const TimeSample&)>;
// What a walk over the times needs: everything, or the joints' variables only (no matrices or
// elements, which the table's variable columns do not show).
enum class TimeParts : std::uint8_t { all, variables };
struct ClipStream {
    ClipSample header;
    std::function<bool(TimeParts, const TimeSampleSink&)> for_each_time;
};

// The armature's first clip called `name` (none: the unknown-clip error and no times) as a
// stream. The armature and the request must outlive it.
ClipStream stream_clip(const Armature& armature, std::string_view name,
                       const SampleRequest& request);
// A clip already sampled, replayed from `clip` (which must outlive the stream).
ClipStream stored_clip(const ClipSample& clip);

// Where a streamed document goes.
class TextOutput {
  public:
    virtual ~TextOutput() = default;
    // The next piece of the document; false when nobody reads it any more (stop writing).
    virtual bool write(std::string_view text) = 0;
    // A cheap check between writes that somebody still reads: the table format walks every time
    // once before its first row.
    virtual bool still_read() { return true; }
};

enum class SampleFormat : std::uint8_t { table, csv, json };

std::string render_sample(const SampleReport& report, SampleFormat format);

// The document in pieces: the begin piece (needs only `file` and the flags of the header
// report), each clip as a stream (`first_clip`: no separator before it; false when `out`
// stopped reading), and the end piece.
void render_sample_begin(std::string& out, const SampleReport& header, SampleFormat format);
bool render_sample_clip(TextOutput& out, const ClipStream& clip, const SampleReport& header,
                        SampleFormat format, bool first_clip);
void render_sample_end(std::string& out, SampleFormat format);

std::string render_sample_table(const SampleReport& report);
std::string render_sample_csv(const SampleReport& report);
std::string render_sample_json(const SampleReport& report);

}  // namespace armlint
