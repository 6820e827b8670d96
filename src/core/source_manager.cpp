#include "core/source_manager.hpp"

#include <algorithm>
#include <filesystem>
#include <map>

#include "armlint/check.hpp"
#include "pack/archive.hpp"

namespace armlint {

namespace {

// A shared string as a Source: standard input is read once and may be placed several times.
class SharedBytesSource final : public Source {
  public:
    SharedBytesSource(std::string name, std::shared_ptr<const std::string> bytes)
        : Source(std::move(name)), bytes_(std::move(bytes)) {}
    std::size_t read_at(std::size_t offset, char* buffer, std::size_t size) override {
        if (offset >= bytes_->size()) return 0;
        const std::size_t n = std::min(size, bytes_->size() - offset);
        std::copy_n(bytes_->data() + offset, n, buffer);
        return n;
    }

  private:
    std::shared_ptr<const std::string> bytes_;
};

// Each thread keeps the archive it read last open: phase 1 reads a jar's members one after the
// other, and libzip handles are not shared between threads.
struct OpenArchive {
    std::string path;
    std::unique_ptr<Archive> archive;
};
thread_local OpenArchive tls_archive;

}  // namespace

FileId SourceManager::add_file(std::string path, std::string display) {
    entries_.push_back({std::move(display), std::move(path), {}, nullptr});
    return static_cast<FileId>(entries_.size());
}

FileId SourceManager::add_member(std::string archive_path, std::string member,
                                 std::string display) {
    entries_.push_back({std::move(display), std::move(archive_path), std::move(member), nullptr});
    return static_cast<FileId>(entries_.size());
}

FileId SourceManager::add_bytes(std::string display, std::string bytes, std::string path) {
    if (path.empty()) path = display;
    entries_.push_back({std::move(display),
                        std::move(path),
                        {},
                        std::make_shared<const std::string>(std::move(bytes))});
    return static_cast<FileId>(entries_.size());
}

std::shared_ptr<const std::string> SourceManager::overlay_of(const std::string& path) const {
    if (!overlays_ || overlays_->empty()) return nullptr;
    if (auto it = overlays_->find(path); it != overlays_->end()) return it->second;
    // Paths found in a walk may be relative to the working folder.
    std::error_code ec;
    const std::string absolute = std::filesystem::absolute(path, ec).lexically_normal().string();
    if (auto it = overlays_->find(absolute); !ec && it != overlays_->end()) return it->second;
    return nullptr;
}

std::unique_ptr<Source> SourceManager::open(FileId id, std::string& error) const {
    const Entry& e = entry(id);
    if (e.bytes) return std::make_unique<SharedBytesSource>(e.display, e.bytes);
    if (e.member.empty()) {
        if (auto text = overlay_of(e.path)) {
            return std::make_unique<SharedBytesSource>(e.display, std::move(text));
        }
        return FileSource::open(e.path, error);
    }
    if (tls_archive.path != e.path || !tls_archive.archive) {
        tls_archive.archive = Archive::open(e.path, {max_member_size_, 100}, error);
        tls_archive.path = tls_archive.archive ? e.path : "";
        if (!tls_archive.archive) return nullptr;
    }
    const ArchiveMember* member = tls_archive.archive->find(e.member);
    if (member == nullptr) {
        error = "the member is gone from the archive";
        return nullptr;
    }
    std::optional<std::string> bytes = tls_archive.archive->read(*member, error);
    if (!bytes) return nullptr;
    return std::make_unique<MemorySource>(e.display, std::move(*bytes));
}

void locate_related(const SourceManager& sources, std::vector<Diagnostic>& diagnostics) {
    // Group the foreign spans by file, place each file's in one pass.
    std::map<FileId, std::vector<Related*>> by_file;
    for (Diagnostic& d : diagnostics) {
        for (Related& r : d.related) {
            if (r.span.file != kThisFile && r.span.file != kNoFile) {
                by_file[r.span.file].push_back(&r);
            }
        }
    }
    for (auto& [file, related] : by_file) {
        std::string error;
        std::unique_ptr<Source> source = sources.open(file, error);
        if (!source) continue;
        std::vector<Diagnostic> carriers;  // locate() places diagnostics: lend it the spans
        for (Related* r : related) {
            Diagnostic d;
            d.span = r->span;
            carriers.push_back(std::move(d));
        }
        locate(*source, carriers);  // with the source line: the text format shows it
        // locate() sorts by position; match the carriers back by their (now exact) spans.
        for (Related* r : related) {
            for (const Diagnostic& d : carriers) {
                if (d.span.end == r->span.end) {
                    r->span.begin = d.span.begin;
                    r->span.start = SpanStart::exact;
                    r->location = d.location;
                    break;
                }
            }
        }
        for (Related* r : related)
            r->path = sources.display(file);
    }
}

}  // namespace armlint
