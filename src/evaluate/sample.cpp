// One track at one time: the loop body of MBJointClip.apply (forge-behaviour.md, "Evaluation").
#include <cmath>
#include <string>

#include "armlint/evaluate.hpp"
#include "java_float.hpp"
#include "sample_track.hpp"

namespace armlint {

namespace {

struct Segment {
    int first = 0;   // s1
    int second = 0;  // s2
    float progress = 0;
};

// length = loop ? n : n-1; ts = t*length in float; s1 = clamp(floor(ts), 0, length-1) with
// the minimum checked first; s2 = s1+1 wraps to 0 only when looping.
Segment locate_segment(int sample_count, bool loop, float wrapped_t) {
    int length = loop ? sample_count : sample_count - 1;
    float time_scaled = wrapped_t * static_cast<float>(length);
    int rounded = java::round_integral_to_int(std::floor(static_cast<double>(time_scaled)));
    Segment segment;
    segment.first = java::clamp_int(rounded, 0, length - 1);
    segment.progress = time_scaled - static_cast<float>(segment.first);
    segment.second = segment.first + 1;
    if (segment.second == length && loop) segment.second = 0;
    return segment;
}

EvalError out_of_bounds(const Track& track, bool loop, int index) {
    EvalError error;
    error.kind = EvalErrorKind::sample_out_of_bounds;
    error.variable = track.variable;
    std::size_t count = track.samples.size();
    error.detail = "samples[" + std::to_string(index) + "] does not exist (" +
                   (loop ? "looping " : "non-looping ") +
                   std::string(interpolation_name(track.interpolation)) + " track of " +
                   std::to_string(count) + (count == 1 ? " sample" : " samples") +
                   "): Forge throws ArrayIndexOutOfBoundsException on every evaluation";
    return error;
}

// Java evaluates samples[s1] before samples[s2], so s1 is the index an exception names.
std::optional<float> sample_at(const Track& track, int index) {
    if (index < 0 || static_cast<std::size_t>(index) >= track.samples.size()) return std::nullopt;
    return track.samples[static_cast<std::size_t>(index)];
}

}  // namespace

float wrap_clip_time(float t) {
    // `time -= Math.floor(time)`: a compound assignment, so the subtraction is done in double
    // and narrowed once. t=1 gives 0 and -0.25 gives 0.75, for non-looping clips too.
    return static_cast<float>(static_cast<double>(t) - std::floor(static_cast<double>(t)));
}

EvalResult<float> sample_wrapped_time(const Track& track, bool loop, float wrapped_t) {
    Segment segment = locate_segment(static_cast<int>(track.samples.size()), loop, wrapped_t);
    if (track.interpolation == Interpolation::nearest) {
        int index = segment.progress < 0.5f ? segment.first : segment.second;
        auto value = sample_at(track, index);
        if (!value) return out_of_bounds(track, loop, index);
        return *value;
    }
    auto a = sample_at(track, segment.first);
    if (!a) return out_of_bounds(track, loop, segment.first);
    auto b = sample_at(track, segment.second);
    if (!b) return out_of_bounds(track, loop, segment.second);
    float p = segment.progress;
    if (track.variable == Variable::angle) {
        // Shortest path, not normalised: Java `%` keeps the dividend's sign, like fmodf.
        float diff = std::fmod(std::fmod(*b - *a, 360.0f) + 540.0f, 360.0f) - 180.0f;
        return *a + diff * p;
    }
    return *a * (1.0f - p) + *b * p;
}

EvalResult<float> sample_variable(const Track& track, bool loop, float t) {
    return sample_wrapped_time(track, loop, wrap_clip_time(t));
}

}  // namespace armlint
