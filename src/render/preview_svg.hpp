// A preview frame as SVG: each element a <g data-element="N"> holding its visible faces, textured
// faces as an embedded PNG mapped by an affine transform and clipped to the face, other faces in
// their joint's colour; vanilla's shading on both. Pure.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "render/geometry.hpp"
#include "render/scene.hpp"

namespace armlint::render {

struct PreviewTexture {
    std::string png;        // the file's bytes
    double uv_height = 16;  // the image's height in UV units (taller for animation strips)
};

struct ElementLook {
    std::string colour = "#b0a898";  // "#rrggbb", for faces without a texture
    std::string joint;               // the joint that holds it, "" for none
    bool greyed = false;             // --highlight-moving and the clip never moves it
    std::array<int, 6> face_texture{-1, -1, -1, -1, -1, -1};  // by Facing, index into textures
};

struct LegendEntry {
    std::string label;
    std::string colour;
};

// What stays the same from frame to frame.
struct PreviewStyle {
    ViewKind view = ViewKind::iso;
    std::vector<PreviewTexture> textures;
    std::vector<ElementLook> elements;  // by element index
    std::vector<LegendEntry> legend;
    std::vector<std::string> legend_notes;  // lines under the legend: why faces are flat, ...
    Bounds bounds;                          // screen area every frame fits in (blocks)
    double scale = 256;                     // pixels per block
};

// Pixel scale and bounds that fit `bounds` (and the block's floor) into about `size` pixels.
PreviewStyle fit_style(PreviewStyle style, double size);

struct FrameLabel {
    std::string clip;  // "" when the armature has no clips
    float t = 0;
};

// One frame: the root <svg data-t data-clip data-view data-scale data-centre> (pixels per block,
// the block centre's pixel position). `standalone`: a complete SVG file with its textures, style,
// caption and legend; otherwise a frame for the HTML page, which holds those once (textures as
// #armlint-tex-K).
std::string render_preview_frame(const PreviewStyle& style, const Scene& scene,
                                 const FrameLabel& label, bool standalone);

// The <style> rules and the <defs> holding the textures, shared by every frame.
std::string preview_css();
std::string texture_defs(const PreviewStyle& style);

}  // namespace armlint::render
