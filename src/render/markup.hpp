// Text helpers shared by the SVG and HTML renderers: making user text printable and safe in
// markup, numbers for coordinates, base64 for embedded images. Pure functions.
#pragma once

#include <string>
#include <string_view>

namespace armlint::render {

// armlint::printable() (utf8.hpp: names and event texts may hold anything), then `&`, `<`, `>`, `"`
// and `'` as entities: safe in XML and HTML text and in quoted attribute values.
std::string escape_markup(std::string_view text);

// A coordinate with at most `decimals` decimals, trailing zeros dropped, never "-0".
std::string number(double value, int decimals = 2);

std::string base64(std::string_view bytes);

}  // namespace armlint::render
