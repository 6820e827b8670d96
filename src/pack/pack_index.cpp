#include "pack/pack_index.hpp"

#include <filesystem>
#include <system_error>

#include "armlint/utf8.hpp"
#include "kinds/registry.hpp"

namespace armlint::pack {

namespace fs = std::filesystem;

namespace {

// The kind a pack folder holds, for files listed from disk (a file's content may still say
// otherwise: it is judged when it is read).
FileKind kind_of_folder(std::string_view folder) {
    const kinds::Kind* kind = kinds::kind_of_folder(folder);
    return kind != nullptr ? kind->id : FileKind::armature;
}

// The parts that tell files apart come first, the tree (shared by thousands of files) last:
// a lookup in the map compares a few bytes of each key instead of the pack's whole path.
std::string key(std::string_view tree, std::string_view folder, std::string_view domain,
                std::string_view path) {
    std::string k;
    k.reserve(folder.size() + domain.size() + path.size() + tree.size() + 3);
    k.append(folder).append("\n").append(domain).append("\n").append(path).append("\n").append(
        tree);
    return k;
}

std::string absolute_folder(const std::string& path) {
    // A path a listing built from an absolute folder is already absolute and normal: no `.` or
    // `..` part (nor any hidden folder, to keep the test simple) and no doubled '/'. Normalising
    // it again was 8 % of a one-file check (every file of the pack listed for its dependents).
    if (path.starts_with('/') && path.find("/.") == std::string::npos &&
        path.find("//") == std::string::npos) {
        return path.ends_with('/') ? path : path + '/';
    }
    std::error_code ec;
    std::string out = fs::absolute(path, ec).lexically_normal().generic_string();
    if (!out.ends_with('/')) out += '/';
    return out;
}

}  // namespace

namespace {

// The working folder with a trailing '/', or empty when it cannot be told.
std::string working_folder() {
    std::error_code ec;
    const std::string cwd = fs::current_path(ec).generic_string() + "/";
    return ec ? std::string() : cwd;
}

std::string display_from(const std::string& absolute, const std::string& cwd) {
    return printable(!cwd.empty() && absolute.starts_with(cwd) ? absolute.substr(cwd.size())
                                                               : absolute);
}

}  // namespace

std::string display_of(const std::string& absolute) {
    return display_from(absolute, working_folder());
}

std::string tree_of(const std::string& path, const AssetFile& asset, bool in_archive) {
    if (in_archive) {
        const std::string archive = absolute_folder(path);
        return archive.substr(0, archive.size() - 1) + "!/" + asset.pack_root;
    }
    return absolute_folder(asset.pack_root.empty() ? "." : asset.pack_root);
}

PackEntry* PackIndex::add(FileId id, FileKind kind, const std::string& path) {
    if (PackEntry* known = entry(id)) return known;
    const bool archive = sources_.in_archive(id);
    // A file is indexed in the folder it is in, whatever it holds: Forge finds armatures by
    // folder (an ASM under armatures/ is found as a broken armature).
    const std::string name = archive ? sources_.member(id) : path;
    std::optional<AssetFile> asset = split_asset_path(name, "", ".json");
    if (!asset) return nullptr;
    auto e = std::make_unique<PackEntry>();
    e->id = id;
    e->kind = kind;
    e->tree = tree_of(archive ? sources_.path(id) : asset->pack_root, *asset, archive);
    // A tree inside an archive is searched through the archive's member list only.

    e->asset = std::move(*asset);
    PackEntry* raw = e.get();
    by_location_.emplace(
        key(raw->tree, raw->asset.folder, raw->asset.location.domain, raw->asset.location.path),
        raw);
    if (by_id_.size() <= id) by_id_.resize(id + 1, nullptr);
    by_id_[id] = raw;
    entries_.push_back(std::move(e));
    return raw;
}

void PackIndex::set_facts(FileId id, const FileFacts& facts) {
    if (PackEntry* e = entry(id)) e->facts = &facts;
}

PackEntry* PackIndex::find(const std::string& tree, std::string_view folder,
                           const ResourceLocation& location) {
    const std::string k = key(tree, folder, location.domain, location.path);
    if (auto it = by_location_.find(k); it != by_location_.end()) return it->second;
    if (tree.find("!/") == std::string::npos) {
        // A file a walk did not list (an explicit-file run): ask the disk once.
        const std::string path = asset_path({tree, std::string(folder), location}, ".json");
        // A path asked about and not found is not asked again (one stat per file).
        if (listed_.count(tree + std::string(folder) + "/" + location.domain) == 0 &&
            not_on_disk_.insert(path).second && folder_exists(path.substr(0, path.rfind('/')))) {
            ++disk_reads_;
            std::error_code ec;
            if (fs::is_regular_file(path, ec)) {
                not_on_disk_.erase(path);
                return add(sources_.add_file(path, display_of(path)), kind_of_folder(folder), path);
            }
        }
    }
    return nullptr;
}

bool PackIndex::folder_exists(const std::string& folder) {
    auto [it, is_new] = folder_on_disk_.try_emplace(folder, false);
    if (is_new) {
        ++disk_reads_;
        std::error_code ec;
        it->second = fs::is_directory(folder, ec);
    }
    return it->second;
}

std::vector<const PackEntry*> PackIndex::in_folder(const std::string& tree, std::string_view folder,
                                                   std::string_view domain) {
    if (tree.find("!/") == std::string::npos) list_disk_folder(tree, folder, domain);
    std::vector<const PackEntry*> out;
    const std::string prefix = std::string(folder) + "\n" + std::string(domain) + "\n";
    for (auto it = by_location_.lower_bound(prefix);
         it != by_location_.end() && it->first.starts_with(prefix); ++it) {
        if (it->second->tree == tree) out.push_back(it->second);
    }
    return out;
}

void PackIndex::list_disk_folder(const std::string& tree, std::string_view folder,
                                 std::string_view domain) {
    const std::string id = tree + std::string(folder) + "/" + std::string(domain);
    if (listed_[id]) return;
    listed_[id] = true;
    ++disk_reads_;
    const fs::path root = asset_folder_path(tree, domain, folder);
    std::error_code ec;
    const auto options = fs::directory_options::skip_permission_denied;
    const FileKind kind = kind_of_folder(folder);
    const std::string cwd = working_folder();  // once for the folder, not once per file
    for (fs::recursive_directory_iterator it(root, options, ec), end; !ec && it != end;
         it.increment(ec)) {
        std::error_code type_ec;
        const std::string path = it->path().generic_string();
        if (!path.ends_with(".json") || !it->is_regular_file(type_ec)) continue;
        const std::optional<AssetFile> asset = split_asset_path(path, folder, ".json");
        if (!asset) continue;
        if (by_location_.count(key(tree, folder, asset->location.domain, asset->location.path))) {
            continue;
        }
        add(sources_.add_file(path, display_from(path, cwd)), kind, path);
    }
}

void PackIndex::list_tree(const std::string& tree, const std::vector<std::string_view>& folders) {
    if (tree.find("!/") != std::string::npos || folders.empty()) return;
    std::error_code ec;
    for (fs::directory_iterator it(tree + "assets", ec), end; !ec && it != end; it.increment(ec)) {
        std::error_code type_ec;
        if (!it->is_directory(type_ec)) continue;
        const std::string domain = it->path().filename().string();
        for (std::string_view folder : folders)
            list_disk_folder(tree, folder, domain);  // once per folder: it remembers
    }
}

std::vector<PackEntry*> PackIndex::entries_in(const std::string& tree) {
    std::vector<PackEntry*> out;
    for (const auto& e : entries_) {
        if (e->tree == tree) out.push_back(e.get());
    }
    return out;
}

void PackIndex::add_asset_folder(const std::string& dir) {
    std::error_code ec;
    // An `assets/` folder itself, or a folder that holds one (an extracted jar), as `preview
    // --assets` reads it.
    extra_trees_.push_back(
        asset_folder_root(fs::absolute(dir, ec).lexically_normal().generic_string()));
}

std::vector<PackEntry*> PackIndex::entries_of(FileKind kind) {
    std::vector<PackEntry*> out;
    for (const auto& e : entries_) {
        if (e->kind == kind) out.push_back(e.get());
    }
    return out;
}

PackEntry* PackIndex::entry(FileId id) {
    return id < by_id_.size() ? by_id_[id] : nullptr;
}

}  // namespace armlint::pack
