// Applying the fixes of one file's diagnostics to its text: no parsing, only byte ranges.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "armlint/diagnostic.hpp"

namespace armlint::fix {

struct Applied {
    std::string text;
    std::vector<RuleId> fixed;  // the rule of every fix applied, in file order
};

// Applies every fix `unsafe` allows (safe ones always) whose edits overlap no fix taken before
// it, in file order. A fix is applied whole or not at all; the ones left out are found again
// by the next round's check.
Applied apply_fixes(std::string_view text, const std::vector<Diagnostic>& diagnostics, bool unsafe);

// Whether a diagnostic's fix is one that a run with `unsafe` applies.
bool applies(const Diagnostic& d, bool unsafe);

}  // namespace armlint::fix
