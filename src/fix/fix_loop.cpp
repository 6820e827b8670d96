#include "fix/fix_loop.hpp"

#include <algorithm>

#include "fix/apply.hpp"

namespace armlint::fix {

namespace {
std::size_t errors_in(const std::vector<Diagnostic>& diagnostics) {
    return static_cast<std::size_t>(
        std::count_if(diagnostics.begin(), diagnostics.end(),
                      [](const Diagnostic& d) { return d.severity == Severity::error; }));
}
}  // namespace

bool has_fixes(const std::vector<Diagnostic>& diagnostics, bool unsafe) {
    return std::any_of(diagnostics.begin(), diagnostics.end(),
                       [&](const Diagnostic& d) { return applies(d, unsafe); });
}

FixOutcome fix_until_stable(std::string text, std::vector<Diagnostic> diagnostics, bool unsafe,
                            const Recheck& recheck) {
    FixOutcome out;
    for (int round = 0; round < kMaxRounds && has_fixes(diagnostics, unsafe); ++round) {
        Applied applied = apply_fixes(text, diagnostics, unsafe);
        if (applied.fixed.empty() || applied.text == text) break;
        std::vector<Diagnostic> after = recheck(applied.text);
        // A fix never adds an error (it would have broken the file): keep the last good text.
        if (errors_in(after) > errors_in(diagnostics)) {
            out.verified = false;
            break;
        }
        ++out.rounds;
        text = std::move(applied.text);
        out.fixed.insert(out.fixed.end(), applied.fixed.begin(), applied.fixed.end());
        diagnostics = std::move(after);
    }
    out.text = std::move(text);
    return out;
}

}  // namespace armlint::fix
