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

TEST(Glob, FollowsGitignoreForNamesAndFolders) {
    EXPECT_TRUE(glob_match("build", "build/resources/main/a.json"));
    EXPECT_TRUE(glob_match("build", "sub/build/resources/a.json"));  // a name at any depth
    EXPECT_TRUE(glob_match("build", "a/build"));                     // a file named build too
    EXPECT_FALSE(glob_match("build", "buildings/a.json"));
    EXPECT_TRUE(glob_match("build/", "x/build/a.json"));
    EXPECT_FALSE(glob_match("build/", "x/build"));  // a trailing '/' means folders only
    EXPECT_TRUE(glob_match("assets/legacy", "assets/legacy/armatures/a.json"));
    EXPECT_FALSE(glob_match("assets/legacy", "src/assets/legacy/a.json"));  // anchored
    EXPECT_TRUE(glob_match("/out", "out/x.json"));
    EXPECT_FALSE(glob_match("/out", "a/out/x.json"));
    EXPECT_TRUE(glob_match("gen*", "assets/generated/a.json"));
}

TEST(Policy, SelectorsByCodeNamePrefixAndAll) {
    EXPECT_EQ(rules_matching("V401"), std::vector<RuleId>{RuleId::unknown_variable});
    EXPECT_EQ(rules_matching("unknown-variable"), std::vector<RuleId>{RuleId::unknown_variable});
    EXPECT_EQ(rules_matching("v401"), std::vector<RuleId>{RuleId::unknown_variable});
    EXPECT_EQ(rules_matching("V4").size(), 11u);  // V401-V411
    EXPECT_EQ(rules_matching("ALL").size(), all_rules().size());
    EXPECT_TRUE(rules_matching("X1").empty());
    EXPECT_TRUE(rules_matching("").empty());
}

TEST(Policy, GivesEachFileItsRules) {
    Policy policy;
    policy.set_severity(RuleId::unknown_variable, Severity::warning);
    policy.turn_off({RuleId::empty_clip});
    policy.per_file_ignores.push_back({"legacy/**", {RuleId::unknown_key}});
    const FileRules fresh = policy.for_file("assets/a.json");
    EXPECT_EQ(fresh.severity(RuleId::unknown_variable), Severity::warning);
    EXPECT_EQ(fresh.severity(RuleId::unknown_key), Severity::warning);
    EXPECT_EQ(fresh.severity(RuleId::empty_clip), std::nullopt);
    EXPECT_EQ(fresh.severity(RuleId::not_json), Severity::error);
    const FileRules legacy = policy.for_file("legacy/x/a.json");
    EXPECT_EQ(legacy.severity(RuleId::unknown_key), std::nullopt);
    EXPECT_EQ(legacy.severity(RuleId::unknown_variable), Severity::warning);
    policy.select_only({RuleId::empty_clip});
    const FileRules selected = policy.for_file("assets/a.json");
    EXPECT_EQ(selected.severity(RuleId::empty_clip), Severity::info);  // select_only replaces
    EXPECT_EQ(selected.severity(RuleId::unknown_variable), std::nullopt);
}

}  // namespace
}  // namespace armlint
