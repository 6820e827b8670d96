// Forge 1.12.2's resource locations ("ns:path") and the pack files they name. The one place that
// knows these rules (asm-behaviour.md §1); pure string functions, no file system access.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace armlint::pack {

struct ResourceLocation {
    std::string domain;  // the namespace, "minecraft" when none is given
    std::string path;

    bool operator==(const ResourceLocation&) const = default;
};

// new ResourceLocation(text) in 1.12.2: the namespace is the text before the first ':' only when
// that colon is at index 2 or later (":x" and "z:x" both mean minecraft:x); both parts are
// lower-cased (ASCII only: Java's Locale.ROOT also lower-cases other letters, which resource
// paths do not use in practice). Nothing is trimmed or validated.
ResourceLocation parse_resource_location(std::string_view text);

std::string to_string(const ResourceLocation& location);

// ASCII lower case, as Forge lower-cases locations (resource paths use no other letters).
std::string lower_ascii(std::string_view text);

// A file inside a pack: `<pack_root>assets/<domain>/<folder>/<path><extension>`. pack_root is
// empty or ends with '/'.
struct AssetFile {
    std::string pack_root;
    std::string folder;  // "armatures", "models", "textures", ...
    ResourceLocation location;
};

// Splits a file path at its last "assets/<domain>/<folder>/" part; `extension` (".json") must end
// it. The domain and path are kept as written on disk (not lower-cased). An empty `folder`
// accepts any folder (an ASM can be kept anywhere in a pack).
std::optional<AssetFile> split_asset_path(std::string_view file_path, std::string_view folder,
                                          std::string_view extension);

std::string asset_path(const AssetFile& file, std::string_view extension);

// The folder `<pack_root>assets/<domain>/<folder>` (no trailing '/'), where a pack keeps the files
// of one kind of one namespace.
std::string asset_folder_path(std::string_view pack_root, std::string_view domain,
                              std::string_view folder);

// Where a folder is in a pack, for a walk that sees folders before files: `folders` is
// '/'-separated, starts and ends with '/'. From the last `/assets/` part: the namespace after it
// and the folder after that (`models`; empty for a file in `assets/<ns>/` itself). Nothing when
// there is no `/assets/<ns>/` part.
struct AssetFolder {
    std::string_view domain;
    std::string_view folder;
};
std::optional<AssetFolder> asset_folder_of(std::string_view folders);

// `builtin/` models (item layers, entity renderers) are code, not files:
// ModelLoaderRegistry.getActualLocation leaves them alone.
bool is_builtin(const ResourceLocation& location);

// VanillaLoader reads the armature `armatures/<P>.json` for the model `models/<P>.json` (same
// domain and sub-path). The model file an armature file belongs to, or nothing when the path is
// not `.../assets/<ns>/armatures/<P>.json`.
std::optional<std::string> model_path_for_armature(std::string_view armature_path);

// The file a model's `parent` names, in the same pack: `ns:p` is `assets/ns/models/p.json`.
// Nothing for `builtin/...` parents, which are not files.
std::optional<std::string> parent_model_path(std::string_view pack_root, std::string_view parent);

// The PNG a texture location names: `ns:p` is `assets/ns/textures/p.png`.
std::string texture_path(std::string_view pack_root, std::string_view texture);

// A model clip reference `<location>@<clip>` of an ASM, split at the last '@' (the clip name may
// be empty and never holds an '@'). Nothing when the text has no '@'.
struct ModelClipReference {
    std::string location;  // as written
    std::string clip;
};
std::optional<ModelClipReference> split_model_clip(std::string_view text);

// The files Forge's VanillaLoader reads for a model clip reference's location, in the pack at
// `pack_root`: `ns:P` is the model `assets/ns/models/P.json` and the armature
// `assets/ns/armatures/P.json` (lower-cased, nothing trimmed). Nothing when no JSON model is
// loaded for it: a `#variant` location (a blockstate, no clips) or a `builtin/` one.
struct ModelClipFiles {
    ResourceLocation location;  // as Forge reads it (lower-cased)
    std::string model;
    std::string armature;
};
std::optional<ModelClipFiles> model_clip_files(std::string_view pack_root,
                                               std::string_view location);

// The pack root of a file (the text before its last `assets/<ns>/` part), or nothing when the
// path has no such part.
std::optional<std::string> pack_root_of(std::string_view file_path);

// The pack root an `--assets DIR` folder stands for: DIR without its last part when that part is
// `assets` (the folder itself was given), else DIR (a folder that holds `assets/`, an extracted
// jar). Trailing slashes do not matter; the result is empty or ends with '/'.
std::string asset_folder_root(std::string_view dir);

// Forge looks files up by lower-cased locations, so on a case-sensitive file system (a mod jar)
// it never finds a file whose domain or sub-path has upper-case letters.
bool forge_can_find(const AssetFile& file);

}  // namespace armlint::pack
