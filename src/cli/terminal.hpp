// What the environment says about the terminal: whether to colour, and how wide it is.
#pragma once

#include <cstddef>
#include <string>

namespace armlint::cli {

// --color auto|always|never for output to `fd`. `auto` colours a terminal, in this order of
// precedence: FORCE_COLOR or CLICOLOR_FORCE (set, and not "0" or "false") colour even a pipe;
// NO_COLOR (set and not empty) never colours; TERM=dumb never colours; else only a terminal.
bool use_color(const std::string& choice, int fd);

// The width for tables on `fd`: $COLUMNS when it is a positive number, else the terminal's
// width, else 100.
std::size_t terminal_width(int fd);

}  // namespace armlint::cli
