#include "render/preview_data.hpp"

#include <fmt/format.h>

namespace armlint::render {

std::vector<float> cycle_times(int frame_count) {
    std::vector<float> times;
    for (int i = 0; i < frame_count; ++i)
        times.push_back(static_cast<float>(i) / static_cast<float>(frame_count));
    return times;
}

ClipFrames clip_frames(const Armature& armature, const Clip& clip, std::size_t element_count,
                       const std::vector<float>& times) {
    ClipFrames out;
    out.name = clip.name;
    out.loop = clip.loop;
    if (std::optional<EvalError> init = clip_init_error(clip)) {
        // The clip fails on every use: Forge draws nothing moved.
        out.errors.push_back(*init);
        for (float t : times)
            out.frames.push_back({t, std::vector<std::optional<Matrix4>>(element_count)});
        return out;
    }
    out.events = stored_events(clip);
    for (float t : times) {
        PreviewFrame frame{t, {}};
        for (std::size_t i = 0; i < element_count; ++i) {
            EvalResult<std::optional<Matrix4>> m =
                element_transform(armature, clip, static_cast<std::int32_t>(i), t);
            if (m) {
                frame.transforms.push_back(*m);
            } else {
                frame.transforms.emplace_back();
                if (out.errors.empty()) out.errors.push_back(m.error());
            }
        }
        out.frames.push_back(std::move(frame));
    }
    return out;
}

std::vector<bool> moved_elements(const ClipFrames& clip, std::size_t element_count) {
    std::vector<bool> moved(element_count, false);
    for (const PreviewFrame& frame : clip.frames) {
        for (std::size_t i = 0; i < element_count && i < frame.transforms.size(); ++i)
            moved[i] = moved[i] || frame.transforms[i].has_value();
    }
    return moved;
}

std::vector<std::optional<std::size_t>> element_joints(const Armature& armature,
                                                       std::size_t element_count) {
    std::vector<std::optional<std::size_t>> owner(element_count);
    std::vector<float> best(element_count, 0);
    for (std::size_t j = 0; j < armature.joints.size(); ++j) {
        for (const JointElement& e : armature.joints[j].elements) {
            if (e.element_index < 0 || static_cast<std::size_t>(e.element_index) >= element_count) {
                continue;
            }
            const auto i = static_cast<std::size_t>(e.element_index);
            const float weight = e.weights.empty() ? 0 : e.weights[0];  // Forge reads weights[0]
            if (!owner[i] || weight > best[i]) owner[i] = j, best[i] = weight;
        }
    }
    return owner;
}

std::vector<std::string> out_of_range_indices(const Armature& armature, std::size_t element_count) {
    std::vector<std::string> notes;
    for (const Joint& joint : armature.joints) {
        for (const JointElement& e : joint.elements) {
            if (e.element_index >= 0 && static_cast<std::size_t>(e.element_index) < element_count) {
                continue;
            }
            notes.push_back(fmt::format(
                "joint `{}` names element {}, but the model has {} element{}: Forge moves "
                "nothing for it",
                joint.name, e.element_index, element_count, element_count == 1 ? "" : "s"));
        }
    }
    return notes;
}

}  // namespace armlint::render
