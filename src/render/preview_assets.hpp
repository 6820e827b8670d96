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

namespace armlint::render {

struct PreviewAssets {
    std::string model_path;
    ResolvedModel model;
    std::vector<PreviewTexture> textures;
    std::vector<std::array<int, 6>> face_texture;  // per element, by Facing: index or -1
    std::vector<std::string> notes;                // for standard error and the page
    std::vector<std::string> legend_notes;         // what the picture itself must say
};

// `model_option` empty: models/<P>.json for armatures/<P>.json. `asset_folders`: the --assets
// folders, searched after the pack for parents and textures. `read_file` reads the model, its
// parents and the textures (a file, or a member of the jar the armature is in). Nullopt when
// the model cannot be found or read, with why in `error`.
std::optional<PreviewAssets> load_preview_assets(const std::string& armature_path,
                                                 const std::string& model_option,
                                                 const std::vector<std::string>& asset_folders,
                                                 const ReadFile& read_file, std::string& error);

}  // namespace armlint::render
