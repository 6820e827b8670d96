// The safe fix of K106 pair-array-map: `[["a", 1], ["b", 2]]` becomes `{"a": 1, "b": 2}`, which
// Gson loads the same way (the same keys, values and order), built from the brackets, keys and
// commas the walker meets. A pair list with a repeated key (Gson fails on it) or a malformed pair
// gets no fix.
#include "fix/make_fix.hpp"
#include "json/walker_core.hpp"

namespace armlint::json {

namespace {
Edit replace_byte(std::size_t at, std::string content) {
    return Edit::replace(Span::exact_range(at, at + 1), std::move(content));
}
}  // namespace

void WalkerCore::start_pair_rewrite(bool kept, std::size_t open_bracket) {
    PairRewrite rewrite;
    if (kept) rewrite.diagnostic = sink_.kept_count() - 1;
    rewrite.edits.push_back(replace_byte(open_bracket, "{"));
    pair_rewrites_.push_back(std::move(rewrite));
}

void WalkerCore::rewrite_pair_open(std::size_t open_bracket) {
    if (!pair_rewrites_.empty())
        pair_rewrites_.back().edits.push_back(replace_byte(open_bracket, ""));
}

// Gson's String adapter reads a number or boolean key as its literal text.
void WalkerCore::rewrite_pair_key(JsonKind kind, std::string_view text, Span span) {
    if (pair_rewrites_.empty() || kind == JsonKind::string) return;
    pair_rewrites_.back().edits.push_back(Edit::replace(span, fix::json_string(text)));
}

// The comma between a pair's key and its value becomes the colon (the walker is at the value,
// the key ended at last_token_end_). Anything but blanks around it (a comment) gives up.
void WalkerCore::rewrite_pair_separator() {
    if (pair_rewrites_.empty()) return;
    char c = 0;
    std::size_t comma = SIZE_MAX;
    for (std::size_t i = last_token_end_; stream_.byte_at(i, c); ++i) {
        if (c == ',' && comma == SIZE_MAX) {
            comma = i;
        } else if (c != ' ' && c != '\t' && c != '\n' && c != '\r') {
            break;
        }
    }
    if (comma == SIZE_MAX) {
        pair_rewrite_impossible();
        return;
    }
    pair_rewrites_.back().edits.push_back(replace_byte(comma, ":"));
}

void WalkerCore::rewrite_pair_close(const Frame& frame, std::size_t close_bracket) {
    if (pair_rewrites_.empty()) return;
    PairRewrite& rewrite = pair_rewrites_.back();
    if (frame.mode == FrameMode::pair_entry) {
        rewrite.edits.push_back(replace_byte(close_bracket, ""));
        return;
    }
    rewrite.edits.push_back(replace_byte(close_bracket, "}"));
    if (rewrite.possible && rewrite.diagnostic != SIZE_MAX) {
        Fix fix;
        fix.edits = std::move(rewrite.edits);
        sink_.kept(rewrite.diagnostic).fix = std::move(fix);
    }
    pair_rewrites_.pop_back();
}

}  // namespace armlint::json
