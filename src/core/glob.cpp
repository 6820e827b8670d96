#include "armlint/glob.hpp"

#include <cstdint>
#include <vector>

namespace armlint {

namespace {

// Matches `[...]` at pattern[p] against c; sets p past the class. False if malformed.
bool match_class(std::string_view pattern, std::size_t& p, char c, bool& matched) {
    std::size_t i = p + 1;
    bool negate = i < pattern.size() && (pattern[i] == '!' || pattern[i] == '^');
    if (negate) ++i;
    bool hit = false;
    bool first = true;
    for (; i < pattern.size() && (first || pattern[i] != ']'); first = false) {
        char lo = pattern[i], hi = lo;
        if (i + 2 < pattern.size() && pattern[i + 1] == '-' && pattern[i + 2] != ']') {
            hi = pattern[i + 2];
            i += 3;
        } else {
            ++i;
        }
        if (c >= lo && c <= hi) hit = true;
    }
    if (i >= pattern.size()) return false;
    p = i + 1;
    matched = hit != negate;
    return true;
}

// Backtracking over `*` and `**`, with every (pattern, path) position that failed remembered:
// each is tried once, so a pattern of many stars costs polynomial, not exponential, time (a
// configuration file from a pull request must not hang CI).
class Matcher {
  public:
    Matcher(std::string_view pattern, std::string_view path, std::size_t& tries)
        : pattern_(pattern),
          path_(path),
          failed_((pattern.size() + 1) * (path.size() + 1), 0),
          tries_(tries) {}
    bool at(std::size_t p, std::size_t s) {
        std::uint8_t& failed = failed_[p * (path_.size() + 1) + s];
        if (failed) return false;
        ++tries_;
        const bool ok = match_here(p, s);
        failed = !ok;
        return ok;
    }

  private:
    bool match_here(std::size_t p, std::size_t s);
    std::string_view pattern_, path_;
    std::vector<std::uint8_t> failed_;
    std::size_t& tries_;
};

bool Matcher::match_here(std::size_t p, std::size_t s) {
    const std::string_view pattern = pattern_, path = path_;
    while (p < pattern.size()) {
        const char pc = pattern[p];
        if (pc == '*' && p + 1 < pattern.size() && pattern[p + 1] == '*') {
            // `**/` may match nothing; `**` otherwise matches anything, slashes included.
            std::size_t rest = p + 2;
            if (rest < pattern.size() && pattern[rest] == '/') {
                if (at(rest + 1, s)) return true;
            }
            for (std::size_t k = s; k <= path.size(); ++k) {
                if (at(rest, k)) return true;
            }
            return false;
        }
        if (pc == '*') {
            for (std::size_t k = s; k <= path.size(); ++k) {
                if (at(p + 1, k)) return true;
                if (k < path.size() && path[k] == '/') break;
            }
            return false;
        }
        if (s >= path.size()) return false;
        if (pc == '?') {
            if (path[s] == '/') return false;
            ++p, ++s;
            continue;
        }
        if (pc == '[') {
            bool matched = false;
            std::size_t q = p;
            if (match_class(pattern, q, path[s], matched)) {
                if (!matched || path[s] == '/') return false;
                p = q, ++s;
                continue;
            }
        }
        if (pc != path[s]) return false;
        ++p, ++s;
    }
    return s == path.size();
}

}  // namespace

bool glob_match(std::string_view pattern, std::string_view path, std::size_t* tries) {
    std::size_t ignored = 0;
    std::size_t& counted = tries != nullptr ? *tries : ignored;
    if (pattern.starts_with("./")) pattern.remove_prefix(2);
    if (path.starts_with("./")) path.remove_prefix(2);
    const bool directories_only = pattern.ends_with('/');
    if (directories_only) pattern.remove_suffix(1);
    bool anchored = pattern.starts_with('/');
    if (anchored) pattern.remove_prefix(1);
    anchored = anchored || pattern.find('/') != std::string_view::npos;
    // Like .gitignore: a pattern that matches a folder matches everything below it, so try
    // every folder on the way down and then the path itself.
    auto matches = [&](std::string_view candidate) {
        if (!anchored) candidate.remove_prefix(candidate.rfind('/') + 1);
        return Matcher(pattern, candidate, counted).at(0, 0);
    };
    for (std::size_t slash = path.find('/'); slash != std::string_view::npos;
         slash = path.find('/', slash + 1)) {
        if (matches(path.substr(0, slash))) return true;
    }
    return !directories_only && matches(path);
}

}  // namespace armlint
