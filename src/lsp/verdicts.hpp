// What the last check said about each file, kept for the requests that need it (code actions,
// hover): the diagnostics with their fixes, and the text they were found in.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "armlint/diagnostic.hpp"

namespace armlint::lsp {

struct Verdict {
    std::shared_ptr<const std::string> text;
    std::vector<Diagnostic> diagnostics;
};

class Verdicts {
  public:
    void set(const std::string& uri, std::shared_ptr<const Verdict> verdict);
    std::shared_ptr<const Verdict> find(const std::string& uri) const;
    void erase(const std::string& uri);
    // The URIs a check of `root` published, replacing those of its previous check; returns
    // the ones it no longer covers.
    std::set<std::string> replace_published(const std::string& root, std::set<std::string> uris);

  private:
    mutable std::mutex mutex_;
    std::map<std::string, std::shared_ptr<const Verdict>> by_uri_;
    std::map<std::string, std::set<std::string>> published_by_root_;
};

}  // namespace armlint::lsp
