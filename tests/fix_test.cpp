// The fixer's parts on their own: which diagnostics get a fix (and when a later key takes it
// back), how edits are applied, the texts the fixes write, and the unified diff.
#include <gtest/gtest.h>

#include <cmath>

#include "fix/apply.hpp"
#include "fix/make_fix.hpp"
#include "fix/unified_diff.hpp"
#include "support/checking.hpp"

namespace armlint {
namespace {

using testing::check_text;

std::string armature_with_joint(const std::string& joint) {
    return R"({"joints": {"lid": )" + joint + R"(}, "clips": {}})";
}

std::string armature_with_events(const std::string& events) {
    return R"({"joints": {"lid": {"0": [1]}}, "clips": {"open": {"loop": true, )"
           R"("joint_clips": {}, "events": )" +
           events + "}}}";
}

// The text after every fix of `code` is applied (one round).
std::string fixed(const std::string& json, bool unsafe = false) {
    const auto checked = check_text(json);
    return fix::apply_fixes(json, checked.diagnostics, unsafe).text;
}

bool has_fix(const std::string& json, std::string_view code) {
    const auto checked = check_text(json);
    const auto found = checked.with_code(code);
    EXPECT_FALSE(found.empty()) << code << ": " << checked.describe();
    return !found.empty() && found.front()->fix.has_value();
}

TEST(FixSites, AnIndexKeyIsRewrittenUnlessTwoKeysNameOneElement) {
    EXPECT_TRUE(has_fix(armature_with_joint(R"({"01": [1]})"), "J203"));
    EXPECT_EQ(fixed(armature_with_joint(R"({"+2": [1]})")), armature_with_joint(R"({"2": [1]})"));
    // Forge fails on "01" with "1" (IllegalArgumentException): one plain key would hide it.
    EXPECT_FALSE(has_fix(armature_with_joint(R"({"01": [1], "1": [0.5]})"), "J203"));
    // A negative index never names an element: nothing evident to write.
    EXPECT_FALSE(has_fix(armature_with_joint(R"({"-1": [1]})"), "J203"));
}

TEST(FixSites, EventTimesAreRewrittenOnlyWhenNoOtherKeyShareTheirFloat) {
    EXPECT_EQ(fixed(armature_with_events(R"({".5": "a"})")),
              armature_with_events(R"({"0.5": "a"})"));
    EXPECT_EQ(fixed(armature_with_events(R"({"1e-5": "a"})")),
              armature_with_events(R"({"0.00001": "a"})"));
    EXPECT_FALSE(has_fix(armature_with_events(R"({".5": "a", "0.5": "b"})"), "E504"));
    EXPECT_FALSE(has_fix(armature_with_events(R"({"-0": "a"})"), "E504"));
}

TEST(FixSites, TheEarlierOfTwoCollapsingTimesIsDeletedUnlessARawKeyRepeats) {
    EXPECT_EQ(fixed(armature_with_events(R"({"0.5": "a", "0.50": "b"})")),
              armature_with_events(R"({"0.50": "b"})"));
    // "0.50" again keeps its last value at its first position, before "0.5": it wins there.
    EXPECT_FALSE(
        has_fix(armature_with_events(R"({"0.50": "a", "0.5": "b", "0.50": "c"})"), "E505"));
}

TEST(FixSites, ADuplicateInAMapGoesOnlyWhenTheCopiesAreAdjacent) {
    EXPECT_EQ(fixed(armature_with_joint(R"({"0": [1], "0": [0.5]})")),
              armature_with_joint(R"({"0": [0.5]})"));
    EXPECT_FALSE(has_fix(armature_with_joint(R"({"0": [1], "1": [1], "0": [0.5]})"), "K101"));
    // In a clip object the position does not count.
    const std::string clip = R"({"joints": {}, "clips": {"a": {"loop": true, "joint_clips": {}, )"
                             R"("events": {}, "loop": false}}})";
    EXPECT_EQ(
        fixed(clip),
        R"({"joints": {}, "clips": {"a": {"joint_clips": {}, "events": {}, "loop": false}}})");
}

TEST(FixSites, NumbersKeepTheirDouble) {
    EXPECT_EQ(fix::json_number_literal(" 2 ", 2), "2");
    EXPECT_EQ(fix::json_number_literal("1f", 1), "1");
    EXPECT_EQ(fix::json_number_literal(".5", 0.5), "0.5");
    EXPECT_EQ(fix::json_number_literal("-0", -0.0), "-0.0");  // Gson reads -0 as the long 0
    EXPECT_EQ(fix::json_number_literal("1e400", HUGE_VAL), std::nullopt);
    EXPECT_EQ(fix::plain_decimal(0.1f), "0.1");
    EXPECT_EQ(fix::plain_decimal(1e-5f), "0.00001");
    EXPECT_EQ(fix::plain_decimal(1.0f), "1");
}

TEST(FixSites, APairArrayBecomesAnObjectUnlessAKeyRepeats) {
    EXPECT_EQ(fixed(R"({"joints": [["lid", {"0": [1]}], [2, {"0": [1]}]], "clips": {}})"),
              R"({"joints": {"lid": {"0": [1]}, "2": {"0": [1]}}, "clips": {}})");
    EXPECT_FALSE(
        has_fix(R"({"joints": [["lid", {"0": [1]}], ["lid", {"0": [1]}]], "clips": {}})", "K106"));
}

TEST(FixApply, OverlappingFixesWaitAndUnsafeOnesNeedTheirFlag) {
    Diagnostic a, b, c;
    a.fix = fix::one_edit(Applicability::safe, Edit::replace(Span::exact_range(0, 3), "x"));
    b.fix = fix::one_edit(Applicability::safe, Edit::replace(Span::exact_range(2, 4), "y"));
    c.fix = fix::one_edit(Applicability::unsafe, Edit::insert(5, "z"));
    const auto safe = fix::apply_fixes("abcdef", {a, b, c}, false);
    EXPECT_EQ(safe.text, "xdef");
    EXPECT_EQ(safe.fixed.size(), 1u);
    EXPECT_EQ(fix::apply_fixes("abcdef", {a, b, c}, true).text, "xdezf");
}

TEST(UnifiedDiff, MarksAMissingFinalNewlineAndKeepsCarriageReturns) {
    EXPECT_EQ(fix::unified_diff("a\nb", "a\nc", "f.json"),
              "--- f.json\n+++ f.json\n@@ -1,2 +1,2 @@\n a\n-b\n\\ No newline at end of "
              "file\n+c\n\\ No newline at end of file\n");
    EXPECT_EQ(fix::unified_diff("a\r\nb\r\n", "a\r\n", "f"),
              "--- f\n+++ f\n@@ -1,2 +1 @@\n a\r\n-b\r\n");
    EXPECT_EQ(fix::unified_diff("same", "same", "f"), "");
}

TEST(UnifiedDiff, SplitsDistantChangesIntoHunks) {
    std::string before, after;
    for (int i = 0; i < 20; ++i) {
        before += std::to_string(i) + "\n";
        after += (i == 1 || i == 18 ? "x" : std::to_string(i)) + "\n";
    }
    const std::string diff = fix::unified_diff(before, after, "f");
    EXPECT_NE(diff.find("@@ -1,5 +1,5 @@\n"), std::string::npos) << diff;
    EXPECT_NE(diff.find("@@ -16,5 +16,5 @@\n"), std::string::npos) << diff;
}

}  // namespace
}  // namespace armlint
