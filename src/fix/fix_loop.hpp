// --fix and --diff on one file's text, in memory: apply the fixes, check the result again, and
// repeat until nothing is left to apply (a fix can make another one possible, or two fixes
// may overlap and wait for the next round).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "armlint/diagnostic.hpp"

namespace armlint::fix {

inline constexpr int kMaxRounds = 10;

struct FixOutcome {
    std::string text;
    std::vector<RuleId> fixed;  // one entry per fix applied, over all rounds
    int rounds = 0;
    // False when a round's result had more errors than its input; that round was undone.
    bool verified = true;
};

// The located diagnostics of `text` checked again (the same kind and policy).
using Recheck = std::function<std::vector<Diagnostic>(const std::string& text)>;

FixOutcome fix_until_stable(std::string text, std::vector<Diagnostic> diagnostics, bool unsafe,
                            const Recheck& recheck);

// Whether any diagnostic has a fix that a run with `unsafe` would apply.
bool has_fixes(const std::vector<Diagnostic>& diagnostics, bool unsafe);

}  // namespace armlint::fix
