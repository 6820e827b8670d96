// Every file a run reads, by FileId: where its bytes come from (a path, an archive member,
// standard input) and how messages name it. Spans carry a FileId, so a diagnostic in one file
// can point into another (the model an armature needs); files are opened again only to place
// such spans, as in clang's SourceManager.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "armlint/diagnostic.hpp"
#include "armlint/source.hpp"

namespace armlint {

// Text held in memory for files on disk (an editor's unsaved buffers), by absolute path.
using Overlays = std::map<std::string, std::shared_ptr<const std::string>, std::less<>>;

class SourceManager {
  public:
    // Ids start at 1: kThisFile (0) means "the file the diagnostic belongs to".
    FileId add_file(std::string path, std::string display);
    FileId add_member(std::string archive_path, std::string member, std::string display);
    // Bytes read once (standard input, a pipe), checked as the file at `path` would be.
    FileId add_bytes(std::string display, std::string bytes, std::string path = {});

    const std::string& display(FileId id) const { return entry(id).display; }
    // The path on disk (for an archive member: the archive's), for configuration globs.
    const std::string& path(FileId id) const { return entry(id).path; }
    bool in_archive(FileId id) const { return !entry(id).member.empty(); }
    const std::string& member(FileId id) const { return entry(id).member; }
    bool is_standard_input(FileId id) const {
        return entry(id).member.empty() && entry(id).bytes != nullptr;
    }
    std::size_t size() const { return entries_.size(); }

    // The file's bytes; nullptr and `error` when it cannot be read (any more).
    std::unique_ptr<Source> open(FileId id, std::string& error) const;

    // From now on, open() returns the overlay's text for a file (not an archive member) whose
    // absolute path has one, instead of what the disk holds: an editor's open buffers win over
    // disk for every file a run reads, named or found in the pack.
    void set_overlays(std::shared_ptr<const Overlays> overlays) { overlays_ = std::move(overlays); }

    // Archive members are read into memory, and refused above this size (--max-file-size).
    void set_max_member_size(std::uint64_t bytes) { max_member_size_ = bytes; }
    std::uint64_t max_member_size() const { return max_member_size_; }

  private:
    struct Entry {
        std::string display;
        std::string path;                          // a file, or the archive holding the member
        std::string member;                        // the member's name; empty for a file
        std::shared_ptr<const std::string> bytes;  // standard input, read once
    };
    const Entry& entry(FileId id) const { return entries_.at(id - 1); }
    std::shared_ptr<const std::string> overlay_of(const std::string& path) const;
    std::vector<Entry> entries_;
    std::shared_ptr<const Overlays> overlays_;
    std::uint64_t max_member_size_ = 64ull << 20;
};

// Places every related span that points into another file (span.file != kThisFile), reading
// each such file once; files that cannot be read leave their spans unplaced (line 0).
void locate_related(const SourceManager& sources, std::vector<Diagnostic>& diagnostics);

}  // namespace armlint
