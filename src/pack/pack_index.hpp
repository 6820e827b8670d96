// Every file of the packs a run reads, keyed the way Forge finds it: a tree (a folder that holds
// `assets/`, or an archive) and a resource location (namespace, folder, path). Forge's own rules
// for locations (resource_location.hpp) are the only ones used, so that a file armlint finds is
// a file Forge finds. The cross-file rules run on this index and the files' facts alone.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "armlint/diagnostic.hpp"
#include "armlint/facts.hpp"
#include "core/source_manager.hpp"
#include "pack/resource_location.hpp"

namespace armlint::pack {

struct PackEntry {
    FileId id = 0;
    FileKind kind = FileKind::armature;
    // The folder holding assets/ (absolute, ends with '/'), or "<archive>!/<folder in it>/".
    std::string tree;
    AssetFile asset;                   // as written on disk (case kept); its folder as found
    const FileFacts* facts = nullptr;  // set once the file was read
    // Read only for another file's verdict (the pack of a named file): its own findings are
    // not wanted, and the pack rules do not judge it.
    bool quiet = false;
};

// A file's facts, for a rule's question about it; nullptr when it was not read (or cannot be).
using FactsOf = std::function<const FileFacts*(PackEntry& file)>;

// A related location in another file of the pack (a cross-file diagnostic's second place).
inline Related related_in(const PackEntry& file, Span span, std::string message) {
    span.file = file.id;
    return Related::at(span, std::move(message));
}

class PackIndex {
  public:
    explicit PackIndex(SourceManager& sources) : sources_(sources) {}

    // Indexes a file; nullptr when its path is not `.../assets/<ns>/<folder>/<path>.json`.
    PackEntry* add(FileId id, FileKind kind, const std::string& path);
    void set_facts(FileId id, const FileFacts& facts);

    // The file Forge would read for this location in `tree` (its name must be the location
    // exactly: Forge asks for lower-case names). Folders of disk trees not walked yet are
    // listed the first time they are asked about.
    PackEntry* find(const std::string& tree, std::string_view folder,
                    const ResourceLocation& location);
    // Every file of one folder of one namespace of a tree, for did-you-mean suggestions.
    std::vector<const PackEntry*> in_folder(const std::string& tree, std::string_view folder,
                                            std::string_view domain);
    // Also look up parents in these extracted `assets/` folders (--assets), as extra trees.
    void add_asset_folder(const std::string& dir);
    const std::vector<std::string>& extra_trees() const { return extra_trees_; }

    std::vector<PackEntry*> entries_of(FileKind kind);
    // Every file of a tree indexed so far.
    std::vector<PackEntry*> entries_in(const std::string& tree);
    // Indexes the files of `folders` (armatures, models, asms) of a disk tree, in every
    // namespace (each folder once).
    void list_tree(const std::string& tree, const std::vector<std::string_view>& folders);
    PackEntry* entry(FileId id);
    // How many times the index has asked the disk (a folder listed, a path looked up): the
    // pipeline runs the cross-file rules again until a run asks nothing new of it.
    std::size_t disk_reads() const { return disk_reads_; }

  private:
    using Key = std::string;  // folder + '\n' + domain + '\n' + path + '\n' + tree
    // Whether a folder is on disk, asked once per folder (folder_on_disk_).
    bool folder_exists(const std::string& folder);
    void list_disk_folder(const std::string& tree, std::string_view folder,
                          std::string_view domain);

    SourceManager& sources_;
    std::vector<std::unique_ptr<PackEntry>> entries_;
    std::map<Key, PackEntry*> by_location_;
    std::vector<PackEntry*> by_id_;       // by FileId (dense); nullptr: not indexed
    std::map<std::string, bool> listed_;  // disk folders already listed
    std::set<std::string> not_on_disk_;   // paths looked up and not found
    // Folders of paths looked up: whether each is on disk (one stat for all the files that a
    // missing folder would hold: a pack without models/ costs one, not one per armature).
    std::map<std::string, bool> folder_on_disk_;
    std::size_t disk_reads_ = 0;
    std::vector<std::string> extra_trees_;
};

// How messages name a file of a tree: relative to the current directory when below it.
std::string display_of(const std::string& absolute);

// The tree a file belongs to: for a member "<archive>!/x/assets/...", "<archive>!/x/"; for a
// file, its absolute folder above `assets/`.
std::string tree_of(const std::string& path, const AssetFile& asset, bool in_archive);

}  // namespace armlint::pack
