#include "armlint/policy.hpp"

#include <algorithm>
#include <cctype>

#include "armlint/glob.hpp"

namespace armlint {

namespace {
std::size_t index_of(RuleId id) {
    return static_cast<std::size_t>(id);
}

bool is_code_prefix(std::string_view selector, std::string_view code) {
    if (selector.empty() || selector.size() > code.size()) return false;
    for (std::size_t i = 0; i < selector.size(); ++i) {
        if (std::toupper(static_cast<unsigned char>(selector[i])) != code[i]) return false;
    }
    return true;
}
}  // namespace

std::vector<RuleId> rules_matching(std::string_view selector) {
    std::vector<RuleId> out;
    for (const Rule& r : all_rules()) {
        if (selector == "ALL" || r.name == selector || is_code_prefix(selector, r.code)) {
            out.push_back(r.id);
        }
    }
    return out;
}

Policy::Policy() : enabled(all_rules().size(), true) {
    for (const Rule& r : all_rules())
        severity.push_back(r.severity);
}

void Policy::select_only(const std::vector<RuleId>& rules) {
    std::fill(enabled.begin(), enabled.end(), false);
    for (RuleId id : rules)
        enabled[index_of(id)] = true;
}

void Policy::turn_off(const std::vector<RuleId>& rules) {
    for (RuleId id : rules)
        enabled[index_of(id)] = false;
}

void Policy::set_severity(RuleId rule, Severity s) {
    severity[index_of(rule)] = s;
}

FileRules Policy::for_file(std::string_view relative_path) const {
    FileRules rules;
    rules.show_from(lowest_shown);
    for (const Rule& r : all_rules()) {
        if (enabled[index_of(r.id)]) {
            rules.set(r.id, severity[index_of(r.id)]);
        } else {
            rules.turn_off(r.id);
        }
    }
    for (const PerFileIgnore& p : per_file_ignores) {
        if (!glob_match(p.glob, relative_path)) continue;
        for (RuleId id : p.rules)
            rules.turn_off(id);
    }
    return rules;
}

}  // namespace armlint
