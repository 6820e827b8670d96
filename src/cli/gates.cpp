#include "cli/gates.hpp"

#include <fmt/format.h>

#include "armlint/plural.hpp"

#include "cli/commands.hpp"

namespace armlint::cli {

namespace {
std::string count(std::size_t n, std::string_view word) {
    return counted(n, word);
}
}  // namespace

Severity Gates::lowest_gated() const {
    return max_warnings ? std::min(fail_on, Severity::warning) : fail_on;
}

bool Gates::warnings_fail(const Summary& summary) const {
    if (summary.warnings == 0) return false;
    return fail_on <= Severity::warning || (max_warnings && summary.warnings > *max_warnings);
}

Outcome judge(const Summary& summary, const Gates& gates) {
    if (summary.unreadable > 0) {
        return {kExitUsage,
                fmt::format("exit 2: {} could not be read", count(summary.unreadable, "path"))};
    }
    if (gates.exit_zero) return {kExitClean, ""};
    if (summary.errors > 0) return {kExitErrors, "exit 1: " + count(summary.errors, "error")};
    const std::string warnings = count(summary.warnings, "warning");
    if (gates.fail_on <= Severity::warning && summary.warnings > 0) {
        return {kExitErrors, fmt::format("exit 1: {} and {}", warnings, gates.fail_on_origin)};
    }
    if (gates.max_warnings && summary.warnings > *gates.max_warnings) {
        return {kExitErrors,
                fmt::format("exit 1: {}, more than {}", warnings, gates.max_warnings_origin)};
    }
    return {kExitClean, ""};
}

}  // namespace armlint::cli
