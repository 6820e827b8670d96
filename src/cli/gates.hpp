// What makes `armlint check` exit 1 besides errors (--fail-on, --max-warnings), and the one line
// on standard error that says why a run failed, in every format.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "armlint/diagnostic.hpp"

namespace armlint::cli {

struct Gates {
    Severity fail_on = Severity::error;
    std::optional<std::size_t> max_warnings;
    // Where each gate was set, for the reason line: "--fail-on warning" or
    // "fail-on = \"warning\" in armlint.toml".
    std::string fail_on_origin;
    std::string max_warnings_origin;
    bool exit_zero = false;  // --exit-zero: diagnostics never fail the run

    // The lowest severity that can fail the run: such diagnostics are always shown.
    Severity lowest_gated() const;
    // Whether the warnings fail the run (--fail-on warning, or more than --max-warnings).
    bool warnings_fail(const Summary& summary) const;
};

struct Outcome {
    int status = 0;      // 0, 1 or 2 (commands.hpp)
    std::string reason;  // "exit 1: 1 warning and --fail-on warning"; empty for 0
};

Outcome judge(const Summary& summary, const Gates& gates);

}  // namespace armlint::cli
