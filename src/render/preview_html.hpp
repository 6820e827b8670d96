// The interactive preview page: every frame of every clip as an inert <template> holding an SVG
// frame, a clip selector, play/pause, a time slider and the clip's events on the timeline. One
// offline file: no network, no external files (a Content-Security-Policy forbids both). Pure.
#pragma once

#include <string>
#include <vector>

#include "armlint/evaluate.hpp"
#include "render/preview_svg.hpp"
#include "render/scene.hpp"

namespace armlint::render {

struct HtmlClip {
    std::string name;
    bool loop = false;
    std::vector<StoredEvent> events;
    std::vector<float> times;   // of the frames
    std::vector<Scene> frames;  // same length as times
    std::vector<bool> greyed;   // by element index: drawn greyed in this clip's frames
};

struct HtmlPreview {
    std::string title;               // the armature's path
    std::vector<std::string> notes;  // the model's source, what was left out, ...
    std::vector<HtmlClip> clips;     // at least one (a clip-less armature: its rest pose)
};

std::string render_preview_html(const PreviewStyle& style, const HtmlPreview& page);

}  // namespace armlint::render
