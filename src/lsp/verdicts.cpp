#include "lsp/verdicts.hpp"

namespace armlint::lsp {

void Verdicts::set(const std::string& uri, std::shared_ptr<const Verdict> verdict) {
    std::lock_guard lock(mutex_);
    by_uri_[uri] = std::move(verdict);
}

std::shared_ptr<const Verdict> Verdicts::find(const std::string& uri) const {
    std::lock_guard lock(mutex_);
    const auto it = by_uri_.find(uri);
    return it == by_uri_.end() ? nullptr : it->second;
}

void Verdicts::erase(const std::string& uri) {
    std::lock_guard lock(mutex_);
    by_uri_.erase(uri);
}

std::set<std::string> Verdicts::replace_published(const std::string& root,
                                                  std::set<std::string> uris) {
    std::lock_guard lock(mutex_);
    std::set<std::string>& before = published_by_root_[root];
    std::set<std::string> gone;
    for (const std::string& uri : before) {
        if (!uris.count(uri)) gone.insert(uri);
    }
    // A closed document's empty set is not kept: the map holds only what is published now.
    if (uris.empty()) {
        published_by_root_.erase(root);
    } else {
        before = std::move(uris);
    }
    return gone;
}

}  // namespace armlint::lsp
