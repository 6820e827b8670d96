#include "pack/resource_location.hpp"

#include <algorithm>

namespace armlint::pack {

std::string lower_ascii(std::string_view text) {
    std::string out(text);
    std::transform(out.begin(), out.end(), out.begin(), [](char c) {
        return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
    });
    return out;
}

namespace {

constexpr std::string_view kAssets = "assets/";

// Where the last "assets/<ns>/" part that begins before `end` starts (at the path's start or
// after a '/', with a non-empty namespace), or npos.
std::size_t assets_part_before(std::string_view path, std::size_t end) {
    for (std::size_t from = end; from-- > 0;) {
        const std::size_t at = path.rfind(kAssets, from);
        if (at == std::string_view::npos) break;
        const std::string_view rest = path.substr(at + kAssets.size());
        const std::size_t slash = rest.find('/');
        if ((at == 0 || path[at - 1] == '/') && slash != std::string_view::npos && slash != 0) {
            return at;
        }
        from = at;
    }
    return std::string_view::npos;
}

bool ends_with(std::string_view text, std::string_view suffix) {
    return text.size() >= suffix.size() && text.substr(text.size() - suffix.size()) == suffix;
}

}  // namespace

ResourceLocation parse_resource_location(std::string_view text) {
    ResourceLocation location{"minecraft", std::string(text)};
    const std::size_t colon = text.find(':');
    if (colon != std::string_view::npos) {
        location.path = std::string(text.substr(colon + 1));
        // ResourceLocation.splitObjectName keeps "minecraft" for a colon at index 0 or 1.
        if (colon > 1) location.domain = std::string(text.substr(0, colon));
    }
    location.domain = lower_ascii(location.domain);
    location.path = lower_ascii(location.path);
    return location;
}

std::string to_string(const ResourceLocation& location) {
    return location.domain + ":" + location.path;
}

std::optional<AssetFile> split_asset_path(std::string_view file_path, std::string_view folder,
                                          std::string_view extension) {
    if (!ends_with(file_path, extension)) return std::nullopt;
    // The last "assets/<ns>/" part whose folder is `folder`.
    for (std::size_t at = assets_part_before(file_path, file_path.size());
         at != std::string_view::npos; at = assets_part_before(file_path, at)) {
        const std::string_view rest = file_path.substr(at + kAssets.size());
        const std::size_t slash = rest.find('/');
        const std::string_view after_domain = rest.substr(slash + 1);
        // No folder asked for: whichever folder the file is in.
        const std::string_view wanted =
            folder.empty() ? after_domain.substr(0, after_domain.find('/')) : folder;
        if (wanted.empty() || after_domain.substr(0, wanted.size()) != wanted ||
            after_domain.substr(wanted.size(), 1) != "/") {
            continue;
        }
        const std::string_view sub_path = after_domain.substr(wanted.size() + 1);
        if (sub_path.size() <= extension.size()) continue;
        return AssetFile{std::string(file_path.substr(0, at)),
                         std::string(wanted),
                         {std::string(rest.substr(0, slash)),
                          std::string(sub_path.substr(0, sub_path.size() - extension.size()))}};
    }
    return std::nullopt;
}

std::string asset_path(const AssetFile& file, std::string_view extension) {
    return asset_folder_path(file.pack_root, file.location.domain, file.folder) + "/" +
           file.location.path + std::string(extension);
}

std::string asset_folder_path(std::string_view pack_root, std::string_view domain,
                              std::string_view folder) {
    return std::string(pack_root) + std::string(kAssets) + std::string(domain) + "/" +
           std::string(folder);
}

std::optional<AssetFolder> asset_folder_of(std::string_view folders) {
    const std::size_t assets = folders.rfind("/" + std::string(kAssets));
    if (assets == std::string_view::npos) return std::nullopt;
    const std::string_view rest = folders.substr(assets + 1 + kAssets.size());
    const std::size_t slash = rest.find('/');
    if (slash == std::string_view::npos) return std::nullopt;
    const std::string_view after_domain = rest.substr(slash + 1);
    return AssetFolder{rest.substr(0, slash), after_domain.substr(0, after_domain.find('/'))};
}

bool is_builtin(const ResourceLocation& location) {
    return location.path.starts_with("builtin/");
}

std::optional<std::string> model_path_for_armature(std::string_view armature_path) {
    std::optional<AssetFile> armature = split_asset_path(armature_path, "armatures", ".json");
    if (!armature) return std::nullopt;
    armature->folder = "models";
    return asset_path(*armature, ".json");
}

std::optional<std::string> parent_model_path(std::string_view pack_root, std::string_view parent) {
    const ResourceLocation location = parse_resource_location(parent);
    if (is_builtin(location)) return std::nullopt;
    return asset_path({std::string(pack_root), "models", location}, ".json");
}

std::string texture_path(std::string_view pack_root, std::string_view texture) {
    return asset_path({std::string(pack_root), "textures", parse_resource_location(texture)},
                      ".png");
}

std::optional<ModelClipReference> split_model_clip(std::string_view text) {
    const std::size_t at = text.rfind('@');
    if (at == std::string_view::npos) return std::nullopt;
    return ModelClipReference{std::string(text.substr(0, at)), std::string(text.substr(at + 1))};
}

std::optional<ModelClipFiles> model_clip_files(std::string_view pack_root,
                                               std::string_view location) {
    if (location.find('#') != std::string_view::npos) return std::nullopt;
    ModelClipFiles files;
    files.location = parse_resource_location(location);
    if (is_builtin(files.location)) return std::nullopt;
    files.model = asset_path({std::string(pack_root), "models", files.location}, ".json");
    files.armature = asset_path({std::string(pack_root), "armatures", files.location}, ".json");
    return files;
}

std::optional<std::string> pack_root_of(std::string_view file_path) {
    const std::size_t at = assets_part_before(file_path, file_path.size());
    if (at == std::string_view::npos) return std::nullopt;
    return std::string(file_path.substr(0, at));
}

std::string asset_folder_root(std::string_view dir) {
    while (dir.size() > 1 && dir.back() == '/')
        dir.remove_suffix(1);
    const std::size_t slash = dir.rfind('/');
    const std::string_view last = slash == std::string_view::npos ? dir : dir.substr(slash + 1);
    if (last == "assets") dir = dir.substr(0, dir.size() - last.size());
    std::string root(dir);
    if (!root.empty() && !root.ends_with('/')) root += '/';
    return root;
}

bool forge_can_find(const AssetFile& file) {
    return lower_ascii(file.location.domain) == file.location.domain &&
           lower_ascii(file.location.path) == file.location.path;
}

}  // namespace armlint::pack
