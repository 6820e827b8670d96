#include "render/preview_assets.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/name_list.hpp"
#include "pack/input_path.hpp"
#include "pack/resource_location.hpp"

namespace armlint::render {

namespace {

// The PNG's size from its IHDR chunk, or nothing when the bytes are not a PNG.
std::optional<std::pair<unsigned, unsigned>> png_size(const std::string& png) {
    if (png.size() < 24 || png.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0 ||
        png.compare(12, 4, "IHDR") != 0) {
        return std::nullopt;
    }
    const auto big_endian = [&](std::size_t at) {
        unsigned value = 0;
        for (std::size_t i = 0; i < 4; ++i)
            value = value << 8 | static_cast<unsigned char>(png[at + i]);
        return value;
    };
    return std::pair{big_endian(16), big_endian(20)};
}

struct TextureLoader {
    const std::vector<std::string>& roots;  // the pack's, then the --assets folders'
    const ReadFile& read_file;
    PreviewAssets& assets;
    std::map<std::string, int> by_location;  // location -> index or -1
    std::set<std::string> missing, undefined;

    // The PNG of a location in the first root that has one.
    std::optional<std::pair<std::string, std::string>> find(const std::string& location) const {
        for (const std::string& root : roots) {
            const std::string path = pack::texture_path(root, location);
            if (std::optional<std::string> png = read_file(path)) return std::pair{path, *png};
        }
        return std::nullopt;
    }

    int load(const std::string& location) {
        if (auto it = by_location.find(location); it != by_location.end()) return it->second;
        const auto found = find(location);
        const auto size = found ? png_size(found->second) : std::nullopt;
        int index = -1;
        if (!size || size->first == 0) {
            missing.insert(pack::to_string(pack::parse_resource_location(location)));
        } else {
            // An animated texture (with a .mcmeta) is a strip of square frames; UV 0..16 is
            // its first frame.
            const bool strip = std::filesystem::exists(found->first + ".mcmeta") &&
                               size->second > size->first && size->second % size->first == 0;
            const double height = strip ? 16.0 * size->second / size->first : 16.0;
            assets.textures.push_back({found->second, height});
            index = static_cast<int>(assets.textures.size()) - 1;
        }
        by_location[location] = index;
        return index;
    }

    void assign_faces() {
        for (const ModelElement& element : assets.model.elements) {
            std::array<int, 6> faces{-1, -1, -1, -1, -1, -1};
            for (std::size_t f = 0; f < 6; ++f) {
                if (!element.faces[f]) continue;
                const std::string& variable = element.faces[f]->texture;
                const auto location = resolve_texture(assets.model, variable);
                if (!location) {
                    undefined.insert("#" + variable);
                } else {
                    faces[f] = load(*location);
                }
            }
            assets.face_texture.push_back(faces);
        }
    }

    void add_notes() const {
        const auto list = [](const std::set<std::string>& names) {
            return name_list({names.begin(), names.end()});
        };
        // The picture says it too, shortly: a flat face is no texture of the model.
        const auto shortly = [](const std::set<std::string>& names) {
            constexpr std::size_t kShown = 3;
            std::vector<std::string> shown;
            for (const std::string& name : names) {
                if (shown.size() == kShown) break;
                shown.push_back(name);
            }
            std::string out = name_list(shown);
            if (names.size() > kShown)
                out += " and " + std::to_string(names.size() - kShown) + " more";
            return out;
        };
        const bool other_roots = roots.size() > 1;
        if (!missing.empty()) {
            assets.notes.push_back(std::string("textures not in the pack") +
                                   (other_roots ? " or the --assets folders" : "") +
                                   ", drawn in flat joint colours: " + list(missing));
            const bool vanilla = std::any_of(missing.begin(), missing.end(), [](const auto& name) {
                return name.starts_with("minecraft:");
            });
            assets.legend_notes.push_back(
                "flat colours: textures not found: " + shortly(missing) +
                (vanilla && !other_roots ? " (vanilla textures: give --assets DIR)" : ""));
        }
        if (!undefined.empty()) {
            assets.notes.push_back(
                "texture variables the model never defines (vanilla draws "
                "the missing texture): " +
                list(undefined));
            assets.legend_notes.push_back("flat colours: texture variables never defined: " +
                                          shortly(undefined));
        }
    }
};

std::optional<std::string> find_model(const std::string& armature_path,
                                      const std::string& model_option, std::string& error) {
    if (!model_option.empty()) return model_option;
    // The armature's real place says where its pack is, whatever the working folder.
    std::optional<std::string> path = pack::model_path_for_armature(real_input_path(armature_path));
    if (path) path = shown_from_working_folder(*path);
    if (!path) {
        error = armature_path +
                " is not at assets/<modid>/armatures/<path>.json, so its model cannot be found; "
                "give it with --model";
    }
    return path;
}

}  // namespace

std::optional<PreviewAssets> load_preview_assets(const std::string& armature_path,
                                                 const std::string& model_option,
                                                 const std::vector<std::string>& asset_folders,
                                                 const ReadFile& read_file, std::string& error) {
    const std::optional<std::string> model_path = find_model(armature_path, model_option, error);
    if (!model_path) return std::nullopt;
    const auto model_file = pack::split_asset_path(*model_path, "models", ".json");
    const std::string pack_root = model_file ? model_file->pack_root : "";
    // The same folders `check --assets` searches, in the order given.
    std::vector<std::string> roots{pack_root};
    for (const std::string& dir : asset_folders)
        roots.push_back(pack::asset_folder_root(dir));
    ModelResolution resolution =
        resolve_model(*model_path, pack_root, read_file, {roots.begin() + 1, roots.end()});
    if (!resolution.model) {
        error = resolution.error + (model_option.empty()
                                        ? " (the model Forge reads for " + armature_path +
                                              "; give another with --model)"
                                        : "");
        return std::nullopt;
    }
    PreviewAssets assets;
    assets.model_path = *model_path;
    assets.model = std::move(*resolution.model);
    assets.notes = assets.model.notes;
    if (model_file && !pack::forge_can_find(*model_file)) {
        assets.notes.push_back("Forge looks models up lower-cased, so it never finds " +
                               *model_path + " in a mod jar");
    }
    const std::string& unresolved = assets.model.unresolved_parent;
    if (!unresolved.empty()) {
        // Forge takes the parent's elements at bake time; armlint cannot see them (M603).
        assets.legend_notes.push_back(
            "nothing drawn: the elements are in the parent `" + unresolved + "`, " +
            (assets.model.unresolved_builtin ? "which is built into the game"
             : roots.size() > 1              ? "which no --assets folder has"
                                             : "not in the pack: give --assets DIR"));
    } else if (assets.model.elements.empty()) {
        assets.notes.push_back("the model has no elements this pack can see: nothing to draw");
        assets.legend_notes.push_back("nothing drawn: the model has no elements");
    } else if (assets.model.elements_file != *model_path) {
        assets.notes.push_back("elements from the parent " + assets.model.elements_file);
    }
    TextureLoader loader{roots, read_file, assets, {}, {}, {}};
    loader.assign_faces();
    loader.add_notes();
    return assets;
}

}  // namespace armlint::render
