// Text helpers shared by the SVG and HTML renderers: making user text printable and safe in
// markup, numbers for coordinates, base64 for embedded images. Pure functions.
#pragma once

#include <string>
#include <string_view>

namespace armlint::render {

// Names and event texts come from the user's file and may hold anything. Invalid UTF-8 bytes
// become `\xFF`, control characters (C0, DEL, C1) `\x01` / `\u0085`, and the non-characters
// U+FFFE/U+FFFF (which XML forbids) `\uFFFE`, so the result is valid UTF-8 that XML accepts.
std::string printable(std::string_view text);

// printable(), then `&`, `<`, `>`, `"` and `'` as entities: safe in XML and HTML text and in
// quoted attribute values.
std::string escape_markup(std::string_view text);

// A coordinate with at most `decimals` decimals, trailing zeros dropped, never "-0".
std::string number(double value, int decimals = 2);

std::string base64(std::string_view bytes);

}  // namespace armlint::render
