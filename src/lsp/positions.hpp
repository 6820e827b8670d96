// LSP positions are (line, character) with the character counted in UTF-16 code units (the
// protocol's default encoding); armlint's spans are byte offsets into UTF-8 text. A LineIndex
// converts both ways over one text. Lines end at '\n' (a '\r' before it belongs to the line
// end), as in armlint's own line numbers; a UTF-8 byte order mark at the start takes no column,
// as editors do not show it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace armlint::lsp {

struct LspPosition {
    std::uint32_t line = 0;
    std::uint32_t character = 0;
    friend bool operator==(const LspPosition&, const LspPosition&) = default;
};

class LineIndex {
  public:
    explicit LineIndex(std::string_view text);
    // The position of a byte offset (past the end: the end). An offset inside a UTF-8 sequence
    // is the position of that character.
    LspPosition position(std::size_t offset) const;
    // The byte offset of a position; a character past its line's end is the line's end (before
    // its '\r\n'), a line past the last is the end of the text, as the protocol asks.
    std::size_t offset(LspPosition position) const;

  private:
    std::size_t line_end(std::size_t line) const;  // before '\r\n' or '\n'
    std::string_view text_;
    std::vector<std::size_t> starts_;  // the first byte of each line
};

}  // namespace armlint::lsp
