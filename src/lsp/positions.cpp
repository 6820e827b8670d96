#include "lsp/positions.hpp"

#include <algorithm>

namespace armlint::lsp {

namespace {

// The bytes a UTF-8 sequence starting with `lead` takes, 1 for a stray byte (which the text's
// checks report; here it is one unit wide, as editors show a replacement character).
std::size_t sequence_length(unsigned char lead) {
    if (lead >= 0xF0 && lead <= 0xF4) return 4;
    if (lead >= 0xE0) return lead <= 0xEF ? 3 : 1;
    if (lead >= 0xC2) return 2;
    return 1;
}

// UTF-16 units of the character starting with `lead`: two for those beyond the BMP.
std::uint32_t utf16_units(std::size_t length) {
    return length == 4 ? 2 : 1;
}

bool has_bom(std::string_view text) {
    return text.starts_with("\xEF\xBB\xBF");
}

}  // namespace

LineIndex::LineIndex(std::string_view text) : text_(text) {
    starts_.push_back(has_bom(text) ? 3 : 0);
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '\n') starts_.push_back(i + 1);
    }
}

std::size_t LineIndex::line_end(std::size_t line) const {
    if (line + 1 >= starts_.size()) return text_.size();
    std::size_t end = starts_[line + 1] - 1;  // the '\n'
    if (end > starts_[line] && text_[end - 1] == '\r') --end;
    return end;
}

LspPosition LineIndex::position(std::size_t offset) const {
    offset = std::min(offset, text_.size());
    const auto next = std::upper_bound(starts_.begin(), starts_.end(), offset);
    const std::size_t line = next == starts_.begin() ? 0 : (next - starts_.begin()) - 1;
    std::uint32_t units = 0;
    for (std::size_t i = starts_[line]; i < offset;) {
        const std::size_t length = sequence_length(static_cast<unsigned char>(text_[i]));
        if (i + length > offset) break;  // inside this character: its position
        units += utf16_units(length);
        i += length;
    }
    return {static_cast<std::uint32_t>(line), units};
}

std::size_t LineIndex::offset(LspPosition position) const {
    if (position.line >= starts_.size()) return text_.size();
    const std::size_t end = line_end(position.line);
    std::size_t i = starts_[position.line];
    std::uint32_t units = 0;
    while (i < end && units < position.character) {
        const std::size_t length = sequence_length(static_cast<unsigned char>(text_[i]));
        units += utf16_units(length);
        i = std::min(i + length, end);
    }
    return i;
}

}  // namespace armlint::lsp
