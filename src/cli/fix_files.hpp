// --fix and --diff at the edge: the pipeline has worked out each file's fixed text in memory;
// this writes it back (files in place, standard input to standard output) or turns it into a
// unified diff. Archive members are never modified.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "armlint/diagnostic.hpp"

namespace armlint::cli {

struct FixResults {
    std::size_t fixed = 0;  // fixes applied (or, with --diff, that would be)
    std::map<RuleId, std::size_t> by_rule;
    std::size_t files_changed = 0;
    bool write_failed = false;
    std::optional<std::string> standard_input;  // its fixed text
    std::string diff;                           // --diff
};

// `write`: --fix (files are replaced); else --diff (the diff is collected). Problems and
// archive members are reported on standard error.
FixResults settle_fixes(const std::vector<FileReport>& reports, bool write);

// "fixed: 3 (2 number-as-string, 1 trailing-comma)", or, with --diff, what would be.
std::string fixed_line(const FixResults& results, bool would);

}  // namespace armlint::cli
