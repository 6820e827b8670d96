#include "armlint/suggest.hpp"

#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

namespace armlint {

namespace {
std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}
}  // namespace

std::size_t edit_distance(std::string_view a, std::string_view b) {
    const std::size_t n = a.size(), m = b.size();
    std::vector<std::size_t> prev2(m + 1), prev(m + 1), cur(m + 1);
    for (std::size_t j = 0; j <= m; ++j)
        prev[j] = j;
    for (std::size_t i = 1; i <= n; ++i) {
        cur[0] = i;
        for (std::size_t j = 1; j <= m; ++j) {
            std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
                cur[j] = std::min(cur[j], prev2[j - 2] + 1);
            }
        }
        std::swap(prev2, prev);
        std::swap(prev, cur);
    }
    return prev[m];
}

std::optional<std::string_view> closest_name(std::string_view written,
                                             std::span<const std::string_view> candidates) {
    const std::string folded = lower(written);
    for (std::string_view c : candidates) {
        if (lower(c) == folded) return c;
    }
    // A prefix of a real name (`interp`) means the rest was left off.
    if (folded.size() >= 3) {
        for (std::string_view c : candidates) {
            if (lower(c).starts_with(folded)) return c;
        }
    }
    std::optional<std::string_view> best;
    std::size_t best_distance = std::max<std::size_t>(1, written.size() / 3);
    for (std::string_view c : candidates) {
        std::size_t d = edit_distance(folded, lower(c));
        if (d <= best_distance) {
            if (!best || d < best_distance) best = c;
            best_distance = d;
        }
    }
    return best;
}

std::optional<std::string_view> sole_closest_name(std::string_view written,
                                                  std::span<const std::string_view> candidates) {
    const std::optional<std::string_view> best = closest_name(written, candidates);
    if (!best) return std::nullopt;
    const std::string folded = lower(written);
    const std::size_t distance = edit_distance(folded, lower(*best));
    for (std::string_view c : candidates) {
        if (c == *best) continue;
        const std::string other = lower(c);
        if (other == folded) return std::nullopt;
        if (folded.size() >= 3 && other.starts_with(folded)) return std::nullopt;
        if (edit_distance(folded, other) <= distance) return std::nullopt;
    }
    return best;
}

std::string did_you_mean(std::string_view written, std::span<const std::string_view> candidates,
                         std::string_view fallback) {
    if (auto best = closest_name(written, candidates)) {
        return "did you mean `" + std::string(*best) + "`?";
    }
    std::string help(fallback);
    for (std::size_t i = 0; i < candidates.size(); ++i) {
        help += i == 0 ? "`" : ", `";
        help += candidates[i];
        help += '`';
    }
    return help;
}

}  // namespace armlint
