// The files open in the editor: their text as the editor holds it, by URI, with the version the
// editor gave it. Texts are immutable once stored (an edit makes a new one), so a check can hold
// a snapshot while the editor goes on typing.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "core/source_manager.hpp"
#include "lsp/positions.hpp"

namespace armlint::lsp {

struct Document {
    std::string uri;
    std::string path;  // absolute
    std::int64_t version = 0;
    std::shared_ptr<const std::string> text;
};

// One change of a didChange notification: a range replaced, or (no range) the whole text.
struct TextChange {
    std::optional<LspPosition> start;
    std::optional<LspPosition> end;
    std::string text;
};

// Applies the changes in order (each range is in the text the previous ones left).
std::string apply_changes(std::string text, const std::vector<TextChange>& changes);

// Thread-safe: the reader's thread edits, the checking thread reads.
class Documents {
  public:
    void open(Document document);
    // False when the document is not open.
    bool change(const std::string& uri, std::int64_t version,
                const std::vector<TextChange>& changes);
    void close(const std::string& uri);
    std::optional<Document> find(const std::string& uri) const;
    // The open document at an absolute path, if any.
    std::optional<Document> at_path(const std::string& path) const;
    std::vector<Document> all() const;
    // Every open text by path, for the pipeline (RunOptions::overlays).
    std::shared_ptr<const Overlays> overlays() const;

  private:
    mutable std::mutex mutex_;
    std::map<std::string, Document> by_uri_;
};

}  // namespace armlint::lsp
