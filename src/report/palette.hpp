// The colours of the formats for people (text, concise): ANSI SGR sequences, or nothing.
#pragma once

#include <string_view>

#include "armlint/rules.hpp"

namespace armlint {

struct Palette {
    std::string_view bold, red, yellow, cyan, blue, reset;

    std::string_view of(Severity s) const {
        return s == Severity::error ? red : s == Severity::warning ? yellow : cyan;
    }
};

inline constexpr Palette kColorPalette{"\x1b[1m",    "\x1b[1;31m", "\x1b[1;33m",
                                       "\x1b[1;36m", "\x1b[1;34m", "\x1b[0m"};
inline constexpr Palette kPlainPalette{"", "", "", "", "", ""};

inline const Palette& palette(bool color) {
    return color ? kColorPalette : kPlainPalette;
}

}  // namespace armlint
