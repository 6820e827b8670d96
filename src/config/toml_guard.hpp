// A check of armlint.toml's text before toml++ reads it. toml++ 3.3.0 (Debian bookworm's) asks
// whether a character is whitespace with a table that reaches __builtin_unreachable for many
// non-ASCII characters (U+00A1 to U+0499, for one: `café = 1` is undefined behaviour). It asks
// for every character outside strings and comments, and for the first one after a line-ending
// backslash in a multi-line string. TOML allows non-ASCII characters only inside strings and
// comments anyway, so such a file is wrong, and is reported without being parsed. In a file that
// is wrong in other ways toml++ may ask about characters inside strings and comments too, so the
// characters it cannot classify are refused wherever they are (until a toml++ with the fix).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace armlint {

struct TomlHazard {
    std::uint32_t line = 1;    // 1-based
    std::uint32_t column = 1;  // 1-based, in characters
    std::string message;
};

// The first non-ASCII character that toml++ would classify, if there is one.
std::optional<TomlHazard> find_toml_hazard(std::string_view text);

}  // namespace armlint
