#include "fix/unified_diff.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <vector>

namespace armlint::fix {

namespace {

constexpr std::size_t kContext = 3;
// Above this many cells the middle of the two texts is shown as one replaced block instead of
// aligned line by line (still a correct diff, only a longer one).
constexpr std::size_t kMaxTable = 4'000'000;

// Lines with their terminators; the last one may have none.
std::vector<std::string_view> split_lines(std::string_view text) {
    std::vector<std::string_view> lines;
    std::size_t at = 0;
    while (at < text.size()) {
        const std::size_t nl = text.find('\n', at);
        const std::size_t end = nl == std::string_view::npos ? text.size() : nl + 1;
        lines.push_back(text.substr(at, end - at));
        at = end;
    }
    return lines;
}

enum class Op : char { keep = ' ', remove = '-', add = '+' };
struct Step {
    Op op;
    std::string_view line;
};

// The middle of the texts (after the common prefix and suffix), aligned by a longest common
// subsequence of lines.
void align(const std::vector<std::string_view>& a, const std::vector<std::string_view>& b,
           std::size_t a0, std::size_t a1, std::size_t b0, std::size_t b1,
           std::vector<Step>& steps) {
    const std::size_t n = a1 - a0, m = b1 - b0;
    if (n == 0 || m == 0 || n * m > kMaxTable) {
        for (std::size_t i = a0; i < a1; ++i)
            steps.push_back({Op::remove, a[i]});
        for (std::size_t j = b0; j < b1; ++j)
            steps.push_back({Op::add, b[j]});
        return;
    }
    // lcs[i][j]: the longest common subsequence of a[a0+i..] and b[b0+j..].
    std::vector<std::uint32_t> lcs((n + 1) * (m + 1), 0);
    auto at = [&](std::size_t i, std::size_t j) -> std::uint32_t& { return lcs[i * (m + 1) + j]; };
    for (std::size_t i = n; i-- > 0;) {
        for (std::size_t j = m; j-- > 0;) {
            at(i, j) = a[a0 + i] == b[b0 + j] ? at(i + 1, j + 1) + 1
                                              : std::max(at(i + 1, j), at(i, j + 1));
        }
    }
    std::size_t i = 0, j = 0;
    while (i < n || j < m) {
        if (i < n && j < m && a[a0 + i] == b[b0 + j]) {
            steps.push_back({Op::keep, a[a0 + i]});
            ++i, ++j;
        } else if (i < n && (j == m || at(i + 1, j) >= at(i, j + 1))) {
            steps.push_back({Op::remove, a[a0 + i++]});
        } else {
            steps.push_back({Op::add, b[b0 + j++]});
        }
    }
}

void append_line(std::string& out, Op op, std::string_view line) {
    out += static_cast<char>(op);
    out.append(line);
    if (line.empty() || line.back() != '\n') out += "\n\\ No newline at end of file\n";
}

// `count` lines from `start` (1-based), written the way unified diffs write an empty range.
std::string range(std::size_t start, std::size_t count) {
    if (count == 0) return fmt::format("{},0", start == 0 ? 0 : start - 1);
    if (count == 1) return fmt::format("{}", start);
    return fmt::format("{},{}", start, count);
}

}  // namespace

std::string unified_diff(std::string_view before, std::string_view after, const std::string& path) {
    if (before == after) return {};
    const auto a = split_lines(before);
    const auto b = split_lines(after);
    std::size_t prefix = 0;
    while (prefix < a.size() && prefix < b.size() && a[prefix] == b[prefix])
        ++prefix;
    std::size_t suffix = 0;
    while (suffix < a.size() - prefix && suffix < b.size() - prefix &&
           a[a.size() - 1 - suffix] == b[b.size() - 1 - suffix]) {
        ++suffix;
    }
    std::vector<Step> steps;
    for (std::size_t i = 0; i < prefix; ++i)
        steps.push_back({Op::keep, a[i]});
    align(a, b, prefix, a.size() - suffix, prefix, b.size() - suffix, steps);
    for (std::size_t i = a.size() - suffix; i < a.size(); ++i)
        steps.push_back({Op::keep, a[i]});

    std::string out = fmt::format("--- {}\n+++ {}\n", path, path);
    std::size_t k = 0;
    while (k < steps.size()) {
        while (k < steps.size() && steps[k].op == Op::keep)
            ++k;
        if (k == steps.size()) break;
        // A hunk: from kContext lines before this change to kContext lines after the last
        // change that is at most 2 * kContext unchanged lines from the one before it.
        const std::size_t first = k >= kContext ? k - kContext : 0;
        std::size_t last = k;  // one past the last change
        for (std::size_t s = k; s < steps.size(); ++s) {
            if (steps[s].op != Op::keep) {
                last = s + 1;
            } else if (s - last >= 2 * kContext) {
                break;
            }
        }
        const std::size_t end = std::min(steps.size(), last + kContext);
        std::size_t a_start = 1, b_start = 1;
        for (std::size_t s = 0; s < first; ++s) {
            if (steps[s].op != Op::add) ++a_start;
            if (steps[s].op != Op::remove) ++b_start;
        }
        std::size_t a_count = 0, b_count = 0;
        for (std::size_t s = first; s < end; ++s) {
            if (steps[s].op != Op::add) ++a_count;
            if (steps[s].op != Op::remove) ++b_count;
        }
        out += fmt::format("@@ -{} +{} @@\n", range(a_start, a_count), range(b_start, b_count));
        for (std::size_t s = first; s < end; ++s)
            append_line(out, steps[s].op, steps[s].line);
        k = end;
    }
    return out;
}

}  // namespace armlint::fix
