// --fix and --diff at the edge: the pipeline has worked out each file's fixed text in memory
// and, with --fix, handed it to replace_file (write_fixed below); this counts what was fixed,
// says what could not be, and for --diff turns the texts into a unified diff. Archive members
// are never modified.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "armlint/diagnostic.hpp"
#include "fix/replace_file.hpp"

namespace armlint::cli {

struct FixResults {
    std::size_t fixed = 0;  // fixes applied (or, with --diff, that would be)
    std::map<RuleId, std::size_t> by_rule;
    std::size_t files_changed = 0;
    bool write_failed = false;
    std::optional<std::string> standard_input;  // its fixed text
    std::string diff;                           // --diff
};

// `written`: --fix (the run wrote the files); else --diff (the diff is collected). Files that
// could not be written and archive members are reported on standard error.
FixResults settle_fixes(const std::vector<FileReport>& reports, bool written);

// What RunOptions::write_fixed does for --fix: the file replaced atomically (replace_file).
bool write_fixed_file(const std::string& path, const std::string& text, std::string& error);

// How fixed files and reports replace their targets; ARMLINT_TEST_FAIL_RENAME in the environment
// (tests only) makes the final rename fail.
fix::ReplaceOptions replace_options();

// "fixed: 3 (2 number-as-string, 1 trailing-comma)", or, with --diff, what would be.
std::string fixed_line(const FixResults& results, bool would);

}  // namespace armlint::cli
