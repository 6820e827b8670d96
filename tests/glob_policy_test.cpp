#include <gtest/gtest.h>

#include "armlint/glob.hpp"
#include "armlint/policy.hpp"

namespace armlint {
namespace {

TEST(Glob, StarsQuestionMarksAndClasses) {
    EXPECT_TRUE(glob_match("assets/legacy/**", "assets/legacy/armatures/block/a.json"));
    EXPECT_FALSE(glob_match("assets/legacy/**", "assets/new/armatures/a.json"));
    EXPECT_TRUE(glob_match("**/old/**", "assets/m/armatures/old/b.json"));
    EXPECT_TRUE(glob_match("a/**/b.json", "a/b.json"));
    EXPECT_TRUE(glob_match("a/**/b.json", "a/x/y/b.json"));
    EXPECT_TRUE(glob_match("extra/*.json", "extra/c.json"));
    EXPECT_FALSE(glob_match("extra/*.json", "extra/sub/c.json"));  // * stays in one folder
    EXPECT_TRUE(glob_match("*.json", "deep/folder/c.json"));       // no '/': the file name
    EXPECT_TRUE(glob_match("f?.json", "f1.json"));
    EXPECT_TRUE(glob_match("f[0-9].json", "f7.json"));
    EXPECT_FALSE(glob_match("f[!0-9].json", "f7.json"));
    EXPECT_TRUE(glob_match("./assets/*", "assets/x"));
}

TEST(Policy, SelectorsByCodeNamePrefixAndAll) {
    EXPECT_EQ(rules_matching("V401"), std::vector<RuleId>{RuleId::unknown_variable});
    EXPECT_EQ(rules_matching("unknown-variable"), std::vector<RuleId>{RuleId::unknown_variable});
    EXPECT_EQ(rules_matching("v401"), std::vector<RuleId>{RuleId::unknown_variable});
    EXPECT_EQ(rules_matching("V4").size(), 10u);
    EXPECT_EQ(rules_matching("ALL").size(), all_rules().size());
    EXPECT_TRUE(rules_matching("X1").empty());
    EXPECT_TRUE(rules_matching("").empty());
}

TEST(Policy, AppliesSeveritiesSelectionAndPerFileIgnores) {
    auto make = [] {
        FileReport r;
        for (RuleId id : {RuleId::unknown_variable, RuleId::unknown_key, RuleId::empty_clip}) {
            Diagnostic d;
            d.rule = id;
            d.severity = rule_info(id).severity;
            r.diagnostics.push_back(d);
        }
        return r;
    };
    Policy policy;
    policy.set_severity(RuleId::unknown_variable, Severity::warning);
    policy.turn_off({RuleId::empty_clip});
    policy.per_file_ignores.push_back({"legacy/**", {RuleId::unknown_key}});
    FileReport fresh = make();
    apply_policy(policy, "assets/a.json", fresh);
    ASSERT_EQ(fresh.diagnostics.size(), 2u);
    EXPECT_EQ(fresh.diagnostics[0].severity, Severity::warning);
    FileReport legacy = make();
    apply_policy(policy, "legacy/x/a.json", legacy);
    ASSERT_EQ(legacy.diagnostics.size(), 1u);
    EXPECT_EQ(legacy.diagnostics[0].rule, RuleId::unknown_variable);
    policy.select_only({RuleId::empty_clip});
    FileReport selected = make();
    apply_policy(policy, "assets/a.json", selected);
    ASSERT_EQ(selected.diagnostics.size(), 1u);  // select_only replaces every earlier choice
    EXPECT_EQ(selected.diagnostics[0].rule, RuleId::empty_clip);
}

}  // namespace
}  // namespace armlint
