// Turns byte spans into line:column and source excerpts, reading the source a second time. Only
// files with diagnostics pay for this; the check itself never counts lines.
#include <algorithm>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "armlint/check.hpp"
#include "json/token_start.hpp"

namespace armlint {

namespace {

constexpr std::size_t kLookback = 4096;    // longest token start we search back for
constexpr std::size_t kWindowBefore = 60;  // bytes shown before the token on long lines
constexpr std::size_t kWindowBytes = 200;  // bytes of a line shown at most

bool is_continuation(char c) {
    return (static_cast<unsigned char>(c) & 0xC0) == 0x80;
}

// The source, read through a few cached blocks: every diagnostic looks back from its token and
// copies its line, and those reads cluster, so a file is read about once however many
// diagnostics it has (not once per diagnostic), with memory bounded on a huge file.
class BlockCache final : public Source {
  public:
    explicit BlockCache(Source& inner) : Source(inner.name()), inner_(inner) {}
    std::size_t read_at(std::size_t offset, char* buffer, std::size_t size) override {
        std::size_t copied = 0;
        while (copied < size) {
            const Block& block = block_at((offset + copied) / kBlock);
            const std::size_t in_block = (offset + copied) % kBlock;
            if (in_block >= block.size) break;
            const std::size_t n = std::min(size - copied, block.size - in_block);
            std::memcpy(buffer + copied, block.bytes.get() + in_block, n);
            copied += n;
        }
        return copied;
    }

  private:
    static constexpr std::size_t kBlock = 1 << 16;
    static constexpr std::size_t kBlocksKept = 8;
    struct Block {
        std::size_t index = 0;
        std::unique_ptr<char[]> bytes;  // not zeroed first: a small file fills a sliver of it
        std::size_t size = 0;
    };
    const Block& block_at(std::size_t index) {
        for (const Block& b : blocks_) {
            if (b.index == index) return b;
        }
        if (blocks_.size() == kBlocksKept) blocks_.erase(blocks_.begin());
        Block block{index, std::make_unique_for_overwrite<char[]>(kBlock), 0};
        while (block.size < kBlock) {
            const std::size_t got = inner_.read_at(
                index * kBlock + block.size, block.bytes.get() + block.size, kBlock - block.size);
            if (got == 0) break;
            block.size += got;
        }
        return blocks_.emplace_back(std::move(block));
    }
    Source& inner_;
    std::vector<Block> blocks_;  // oldest first
};

std::string read_range(Source& source, std::size_t begin, std::size_t end) {
    std::string bytes(end - begin, '\0');
    bytes.resize(source.read_at(begin, bytes.data(), bytes.size()));
    return bytes;
}

void resolve_begin(Source& source, Span& span) {
    if (span.start == SpanStart::exact) return;
    const std::size_t from = span.end > kLookback ? span.end - kLookback : 0;
    const std::string before = read_range(source, from, span.end);
    auto byte_at = [&](std::size_t at, char& c) {
        if (at < from || at - from >= before.size()) return false;
        c = before[at - from];
        return true;
    };
    if (span.start == SpanStart::string_ending && !before.empty()) {
        span.begin = json::string_token_start(span.end - 1, from, byte_at).value_or(from);
    } else {
        span.begin = json::scalar_token_start(span.end, from, byte_at);
    }
    span.start = SpanStart::exact;
}

// An edit's bytes, exact: its begin, and its end where it runs up to the start of a token.
void resolve_edits(Source& source, Fix& fix, std::vector<std::size_t>& targets) {
    for (Edit& e : fix.edits) {
        resolve_begin(source, e.span);
        if (e.until) {
            resolve_begin(source, *e.until);
            e.span.end = e.until->begin;
            e.until.reset();
        }
        targets.push_back(e.span.begin);
        targets.push_back(e.span.end);
    }
}

struct Placed {
    Position position;
    std::size_t line_start = 0;
};

// One pass over the source: the line, column and line start of every offset in `targets`.
std::map<std::size_t, Placed> place_offsets(Source& source, std::vector<std::size_t> targets) {
    std::sort(targets.begin(), targets.end());
    targets.erase(std::unique(targets.begin(), targets.end()), targets.end());
    std::map<std::size_t, Placed> placed;
    char bom[3];
    std::size_t offset = 0;
    if (source.read_at(0, bom, 3) == 3 && std::memcmp(bom, "\xEF\xBB\xBF", 3) == 0) offset = 3;
    std::uint32_t line = 1, column = 1;
    std::size_t line_start = offset;
    auto next = targets.begin();
    while (next != targets.end() && *next < offset)
        placed[*next++] = {{1, 1}, offset};
    std::vector<char> chunk(1 << 16);
    while (next != targets.end()) {
        const std::size_t n = source.read_at(offset, chunk.data(), chunk.size());
        for (std::size_t i = 0; i < n && next != targets.end(); ++i, ++offset) {
            while (next != targets.end() && *next == offset) {
                placed[*next++] = {{line, column}, line_start};
            }
            const char c = chunk[i];
            if (c == '\n') {
                ++line, column = 1, line_start = offset + 1;
            } else if (!is_continuation(c)) {
                ++column;
            }
        }
        if (n == 0) break;
    }
    for (; next != targets.end(); ++next)
        placed[*next] = {{line, column}, line_start};
    return placed;
}

// The source line around `begin`, shortened on long lines, and the column of its first byte.
void fill_excerpt(Source& source, std::size_t begin, const Placed& at, Location& location) {
    std::size_t from = at.line_start;
    if (begin > from && begin - from > kWindowBefore * 2) from = begin - kWindowBefore;
    std::string text = read_range(source, from, from + kWindowBytes + 4);
    std::size_t skip = 0;
    while (skip < text.size() && is_continuation(text[skip]))
        ++skip;
    text.erase(0, skip);
    from += skip;
    if (auto nl = text.find('\n'); nl != std::string::npos) text.resize(nl);
    if (text.size() > kWindowBytes) {
        text.resize(kWindowBytes);
        while (!text.empty() && is_continuation(text.back()))
            text.pop_back();
        if (!text.empty() && static_cast<unsigned char>(text.back()) >= 0xC0) text.pop_back();
    }
    if (!text.empty() && text.back() == '\r') text.pop_back();
    // Columns of the shown part: count the characters between its start and `begin`.
    std::uint32_t chars_before = 0;
    for (std::size_t i = 0; begin > from && i < begin - from && i < text.size(); ++i) {
        if (!is_continuation(text[i])) ++chars_before;
    }
    location.line_text = std::move(text);
    location.text_column = at.position.column - chars_before;
}

}  // namespace

void locate(Source& file, std::vector<Diagnostic>& diagnostics) {
    BlockCache source(file);
    std::vector<std::size_t> targets;
    for (Diagnostic& d : diagnostics) {
        resolve_begin(source, d.span);
        targets.push_back(d.span.begin);
        targets.push_back(d.span.end);
        for (Related& r : d.related) {
            if (r.span.file != kThisFile) continue;  // another file's: locate_related
            resolve_begin(source, r.span);
            targets.push_back(r.span.begin);
            targets.push_back(r.span.end);
        }
        if (d.fix) resolve_edits(source, *d.fix, targets);
    }
    const auto placed = place_offsets(source, std::move(targets));
    auto place = [&](const Span& span, Location& location, bool excerpt) {
        const Placed& start = placed.at(span.begin);
        location.start = start.position;
        location.end = placed.at(span.end).position;
        if (excerpt) fill_excerpt(source, span.begin, start, location);
    };
    for (Diagnostic& d : diagnostics) {
        place(d.span, d.location, true);
        for (Related& r : d.related) {
            if (r.span.file == kThisFile) place(r.span, r.location, false);
        }
        if (d.fix) {
            for (Edit& e : d.fix->edits) {
                e.start = placed.at(e.span.begin).position;
                e.end = placed.at(e.span.end).position;
            }
        }
    }
    std::stable_sort(diagnostics.begin(), diagnostics.end(),
                     [](const Diagnostic& a, const Diagnostic& b) {
                         return std::tie(a.location.start.line, a.location.start.column) <
                                std::tie(b.location.start.line, b.location.start.column);
                     });
}

}  // namespace armlint
