// What a preview needs from the armature, computed by the evaluator only: each model element's
// Forge transform at each frame time (element_transform: the blended matrices that
// `sample --elements` prints), the clip's events, and which joint an element belongs to.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "armlint/armature.hpp"
#include "armlint/evaluate.hpp"

namespace armlint::render {

struct PreviewFrame {
    float t = 0;
    std::vector<std::optional<Matrix4>> transforms;  // by element index; nullopt: untransformed
};

struct ClipFrames {
    std::string name;
    bool loop = false;
    std::vector<StoredEvent> events;  // as MBClip.initialize stores them
    std::vector<PreviewFrame> frames;
    std::vector<EvalError> errors;  // what Forge would throw (those elements stay untransformed)
};

// t = 0, 1/N, ..., (N-1)/N in float32, as `sample --steps N` takes them.
std::vector<float> cycle_times(int frame_count);

ClipFrames clip_frames(const Armature& armature, const Clip& clip, std::size_t element_count,
                       const std::vector<float>& times);

// Elements that any frame of the clip moves.
std::vector<bool> moved_elements(const ClipFrames& clip, std::size_t element_count);

// For each element, the joint that holds it with the greatest weight (the first such joint in
// file order), by index into armature.joints; nullopt for elements no joint holds.
std::vector<std::optional<std::size_t>> element_joints(const Armature& armature,
                                                       std::size_t element_count);

// Joints that name element indices the model does not have: Forge moves nothing for them.
std::vector<std::string> out_of_range_indices(const Armature& armature, std::size_t element_count);

}  // namespace armlint::render
