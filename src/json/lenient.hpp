// Gson's lenient syntax, read the way Forge reads it. RapidJSON stops at the first `#` comment,
// single-quoted string, unquoted name or value, `=`/`=>` or `;`, all of which Forge's lenient
// Gson accepts. When a file does not read as JSON, read_lenient() lexes it the way Gson does and
// finds these forms; the file is then read again through a PatchedSource, in which each form is
// replaced by strict JSON *of the same length*, so every offset the checker records is an offset
// of the file itself, and the locator, the excerpts and the fixes work on the real bytes. Where
// the strict bytes cannot say what Gson reads (`'it\'s'`, an unquoted `offset_x`, a number too
// big for RapidJSON), the walker takes the token's text from here instead.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "armlint/source.hpp"

namespace armlint::json {

// A token whose text the walker takes from here rather than from RapidJSON.
struct LenientToken {
    std::size_t begin = 0;  // its first byte
    std::size_t end = 0;    // one past its last byte: where RapidJSON's event arrives
    std::string text;       // a string's content as Gson reads it, or a number's literal
    bool is_string = true;  // false: a number too big for RapidJSON (Gson reads Infinity)
};

// One lenient form, at its bytes in the file, with the strict JSON that means the same.
struct LenientForm {
    enum class What : std::uint8_t {
        bare_hash,      // a `#` alone on the rest of its line (other `#` comments are `//` to
                        // the walker, which reports them as comments)
        single_quotes,  // a name or string in single quotes
        unquoted,       // a name or string without quotes
        equals,         // `=` between a name and its value
        arrow,          // `=>` between a name and its value
        semicolon,      // `;` between members or elements
        keyword_case,   // `True`, `NULL`: a literal not in lower case
    };
    std::size_t begin = 0;
    std::size_t end = 0;
    What what = What::single_quotes;
    bool name = false;          // a name (key), not a value
    std::string strict;         // what replaces bytes [fix_begin, end) (the fix)
    std::size_t fix_begin = 0;  // begin, or before the blanks a `:` does not need
    std::string original;       // unquoted and keyword forms: the word as written
    // For bare_hash: the bytes its deletion removes (its whole line when it is alone on it).
    std::size_t delete_begin = 0;
    std::size_t delete_end = 0;
};

struct LenientReading {
    struct Patch {
        std::size_t offset;
        std::string bytes;
    };
    std::vector<Patch> patches;              // in file order, not overlapping
    std::vector<LenientToken> tokens;        // in file order
    std::vector<std::size_t> hash_comments;  // offsets of `#` comments, `//` in the patched bytes
    std::vector<LenientForm> forms;          // in file order
    bool changes_anything() const { return !patches.empty(); }
};

// Lexes `source` as Gson's lenient reader does, up to the first thing even Gson (or this reader)
// does not take. Reads the file once, a window at a time.
LenientReading read_lenient(Source& source);

// `base` with the patches of a reading laid over it: strict JSON of the same length.
class PatchedSource final : public Source {
  public:
    PatchedSource(Source& base, const LenientReading& reading)
        : Source(base.name()), base_(base), reading_(reading) {}
    std::size_t read_at(std::size_t offset, char* buffer, std::size_t size) override;

  private:
    Source& base_;
    const LenientReading& reading_;
};

}  // namespace armlint::json
