// What configuration and flags change about the rules: which are on, their severities, and
// per-file ignores. Policy::for_file gives the checker's DiagnosticSink the rules of one file,
// so the policy decides before the per-file cap does (sink.hpp).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "armlint/diagnostic.hpp"
#include "armlint/sink.hpp"

namespace armlint {

// Rules named by a selector: a code (`V401`), a name (`unknown-variable`), a code prefix
// (`V`, `V4`) or `ALL`. Empty when the selector names no rule.
std::vector<RuleId> rules_matching(std::string_view selector);

struct PerFileIgnore {
    std::string glob;  // matched against the path relative to Policy::base
    std::vector<RuleId> rules;
};

struct Policy {
    // Per rule, indexed by RuleId: whether it is reported and with what severity.
    std::vector<bool> enabled;
    std::vector<Severity> severity;
    std::vector<PerFileIgnore> per_file_ignores;
    // --severity: the lowest severity reported; lower ones are counted, not shown.
    Severity lowest_shown = Severity::info;

    Policy();  // every rule on, at its default severity
    void select_only(const std::vector<RuleId>& rules);
    void turn_off(const std::vector<RuleId>& rules);
    void set_severity(RuleId rule, Severity severity);
    // The rules of one file. `relative_path` is the file's path relative to the folder the
    // per-file globs are written for.
    FileRules for_file(std::string_view relative_path) const;
};

}  // namespace armlint
