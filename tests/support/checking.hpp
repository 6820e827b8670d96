// Helpers shared by the tests: check a JSON text or a file and get located diagnostics.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "armlint/check.hpp"

namespace armlint {
// How GoogleTest names a Rule parameter (defined in rule_samples_test.cpp).
void PrintTo(const Rule& rule, std::ostream* os);
}  // namespace armlint

namespace armlint::testing {

struct Checked {
    std::vector<Diagnostic> diagnostics;  // in file order, located
    Tally tally;
    FileCheck check;  // its sink emptied into `diagnostics`
    // The diagnostics with the given rule code.
    std::vector<const Diagnostic*> with_code(std::string_view code) const;
    std::size_t count(Severity severity) const;
    std::string describe() const;  // one line per diagnostic, for failure messages
};

Checked check_text(const std::string& json, CheckOptions options = {});
// The options a rule's examples and sample assume: the defaults, except for A712, which needs
// the configuration's `asm-parameters` (click_time and cycle_length).
CheckOptions options_for_examples(RuleId rule);
Checked check_file(const std::string& path, CheckOptions options = {});
std::string read_file(const std::string& path);
std::string source_dir();                                        // the project's root
std::vector<std::string> json_files_in(const std::string& dir);  // sorted

// Compares `actual` with tests/golden/<name>; ARMLINT_UPDATE_GOLDEN=1 rewrites the file instead.
// Returns a failure message, or an empty string when they agree.
std::string golden_mismatch(const std::string& name, const std::string& actual);

}  // namespace armlint::testing
