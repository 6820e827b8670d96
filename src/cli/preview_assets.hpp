// The files a preview reads besides the armature: the model (found as Forge finds it, or
// given), its parents within the pack or the --assets folders, and the PNG of each face's
// texture.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "render/model_resolve.hpp"
#include "render/preview_svg.hpp"

namespace armlint::cli {

struct PreviewAssets {
    std::string model_path;
    render::ResolvedModel model;
    std::vector<render::PreviewTexture> textures;
    std::vector<std::array<int, 6>> face_texture;  // per element, by Facing: index or -1
    std::vector<std::string> notes;                // for standard error and the page
    std::vector<std::string> legend_notes;         // what the picture itself must say
};

// `model_option` empty: models/<P>.json for armatures/<P>.json. `asset_folders`: the --assets
// folders, searched after the pack for parents and textures. Prints why on failure and sets
// `exit_status` to 2 (a missing or unreadable model is an unreadable path).
std::optional<PreviewAssets> load_preview_assets(const std::string& armature_path,
                                                 const std::string& model_option,
                                                 const std::vector<std::string>& asset_folders,
                                                 int& exit_status);

}  // namespace armlint::cli
