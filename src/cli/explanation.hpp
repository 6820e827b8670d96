// `armlint explain CODE`'s text of one rule; `armlint lsp` shows the same text on hover.
#pragma once

#include <string>

#include "armlint/rules.hpp"

namespace armlint::cli {

std::string explanation(const Rule& rule);

}  // namespace armlint::cli
