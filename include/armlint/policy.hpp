// What configuration and flags change about the rules: which are on, their severities, and
// per-file ignores. Applied to a file's diagnostics after checking, before reporting.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "armlint/diagnostic.hpp"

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

    Policy();  // every rule on, at its default severity
    void select_only(const std::vector<RuleId>& rules);
    void turn_off(const std::vector<RuleId>& rules);
    void set_severity(RuleId rule, Severity severity);
};

// Drops the diagnostics the policy turns off for this file and sets the severities.
// `relative_path` is the file's path relative to the folder per-file globs are written for.
void apply_policy(const Policy& policy, std::string_view relative_path, FileReport& report);

}  // namespace armlint
