// Text helpers shared by the SVG and HTML renderers: making user text printable and safe in
// markup, numbers for coordinates, base64 for embedded images. Pure functions.
#pragma once

#include <string>
#include <string_view>

namespace armlint::render {

// Input text in a picture: armlint::printable() (utf8.hpp: names and event texts may hold
// anything), then the one markup escaper, escape_xml (report/escape.hpp).
std::string escape_markup(std::string_view text);

// A coordinate with at most `decimals` decimals, trailing zeros dropped, never "-0".
std::string number(double value, int decimals = 2);

std::string base64(std::string_view bytes);

}  // namespace armlint::render
