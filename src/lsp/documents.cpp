#include "lsp/documents.hpp"

namespace armlint::lsp {

std::string apply_changes(std::string text, const std::vector<TextChange>& changes) {
    for (const TextChange& c : changes) {
        if (!c.start || !c.end) {
            text = c.text;
            continue;
        }
        const LineIndex index(text);
        std::size_t begin = index.offset(*c.start);
        std::size_t end = index.offset(*c.end);
        if (end < begin) std::swap(begin, end);  // a reversed range: the same bytes
        text.replace(begin, end - begin, c.text);
    }
    return text;
}

void Documents::open(Document document) {
    std::lock_guard lock(mutex_);
    std::string uri = document.uri;
    by_uri_[uri] = std::move(document);
}

bool Documents::change(const std::string& uri, std::int64_t version,
                       const std::vector<TextChange>& changes) {
    std::shared_ptr<const std::string> before;
    {
        std::lock_guard lock(mutex_);
        const auto it = by_uri_.find(uri);
        if (it == by_uri_.end()) return false;
        before = it->second.text;
    }
    // The edit itself is done unlocked: a large text does not hold up the checking thread.
    auto after = std::make_shared<const std::string>(apply_changes(*before, changes));
    std::lock_guard lock(mutex_);
    const auto it = by_uri_.find(uri);
    if (it == by_uri_.end()) return false;
    it->second.text = std::move(after);
    it->second.version = version;
    return true;
}

void Documents::close(const std::string& uri) {
    std::lock_guard lock(mutex_);
    by_uri_.erase(uri);
}

std::optional<Document> Documents::find(const std::string& uri) const {
    std::lock_guard lock(mutex_);
    const auto it = by_uri_.find(uri);
    if (it == by_uri_.end()) return std::nullopt;
    return it->second;
}

std::optional<Document> Documents::at_path(const std::string& path) const {
    std::lock_guard lock(mutex_);
    for (const auto& [uri, d] : by_uri_) {
        if (d.path == path) return d;
    }
    return std::nullopt;
}

std::vector<Document> Documents::all() const {
    std::lock_guard lock(mutex_);
    std::vector<Document> out;
    for (const auto& [uri, d] : by_uri_)
        out.push_back(d);
    return out;
}

std::shared_ptr<const Overlays> Documents::overlays() const {
    auto overlays = std::make_shared<Overlays>();
    std::lock_guard lock(mutex_);
    for (const auto& [uri, d] : by_uri_)
        (*overlays)[d.path] = d.text;
    return overlays;
}

}  // namespace armlint::lsp
