// `armlint sample`: evaluate clips of an Armature at chosen times (Forge-exact, evaluate.hpp)
// and render the numbers as a table, CSV or JSON. Pure functions, no I/O.
#pragma once

#include <cstdint>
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
    std::vector<std::string> clips;   // clip names; empty: every clip, in file order
    std::vector<float> times;         // clip times to evaluate, in this order
    std::vector<std::string> joints;  // joint filter; empty: every joint clip of the clip
    bool with_matrix = false;         // add each joint's 4x4 transform
    bool with_elements = false;       // add the blended transform of every element index
    // With with_elements: the model's element count when known; indices at or past it name no
    // element (Forge never asks for them) and are left out.
    std::optional<std::size_t> model_elements;
    std::vector<PollWindow> poll_windows;
};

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

enum class SampleFormat : std::uint8_t { table, csv, json };

std::string render_sample(const SampleReport& report, SampleFormat format);

// The document in pieces, so that `armlint sample` can evaluate and print one clip at a time in
// bounded memory: the begin piece (needs only `file` and the flags of the report), the clips of
// the report (`first_clip`: no separator before them), and the end piece.
enum class SamplePiece : std::uint8_t { begin, clips, end };
void render_sample_piece(std::string& out, const SampleReport& report, SampleFormat format,
                         SamplePiece piece, bool first_clip);
void render_sample_json_piece(std::string& out, const SampleReport& report, SamplePiece piece,
                              bool first_clip);
void render_sample_csv_piece(std::string& out, const SampleReport& report, SamplePiece piece);
void render_sample_table_piece(std::string& out, const SampleReport& report, SamplePiece piece);
std::string render_sample_table(const SampleReport& report);
std::string render_sample_csv(const SampleReport& report);
std::string render_sample_json(const SampleReport& report);

}  // namespace armlint
