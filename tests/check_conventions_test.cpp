// Conventions the checker keeps across rules: keys starting with `_` are comments (S002's advice,
// never K102), event times that fire at the same instant are reported even when Forge keeps
// both (-0 and 0), and text copied from the file into a message is printable.
#include <gtest/gtest.h>

#include "support/checking.hpp"

namespace armlint {
namespace {

using testing::check_text;

const std::string kClip =
    R"("loop": true, "joint_clips": {"lid": [{"variable": "offset_x", "type": "uniform", )"
    R"("interpolation": "linear", "samples": [0, 1]}]})";

std::string with_events(const std::string& events) {
    return R"({"joints": {"lid": {"0": [1]}}, "clips": {"c": {)" + kClip + R"(, "events": )" +
           events + "}}}";
}

TEST(Conventions, UnderscoreKeysAreCommentsInEveryFixedObject) {
    const auto checked = check_text(
        R"({"_comment": "root", "joints": {"lid": {"0": [1]}}, "clips": {"c": {"_why": 1, )" +
        kClip + R"(, "events": {}}}})");
    EXPECT_TRUE(checked.diagnostics.empty()) << checked.describe();
    const auto typo = check_text(R"({"comment": "root", "joints": {}, "clips": {}})");
    ASSERT_EQ(typo.with_code("K102").size(), 1u) << typo.describe();
    EXPECT_NE(typo.with_code("K102")[0]->help.find("start it with `_`"), std::string::npos);
}

TEST(Conventions, CommentHelpPointsAtTheCommentKeyConvention) {
    const auto checked = check_text("{\"joints\": {}, // why\n\"clips\": {}}");
    ASSERT_EQ(checked.with_code("S002").size(), 1u) << checked.describe();
    EXPECT_NE(checked.with_code("S002")[0]->help.find("\"_comment\""), std::string::npos)
        << checked.with_code("S002")[0]->help;
}

TEST(Conventions, MinusZeroAndZeroFireAtTheSameInstant) {
    const auto checked = check_text(with_events(R"({"-0": "a", "0": "b"})"));
    const auto e505 = checked.with_code("E505");
    ASSERT_EQ(e505.size(), 1u) << checked.describe();
    EXPECT_NE(e505[0]->message.find("same instant"), std::string::npos) << e505[0]->message;
    EXPECT_NE(e505[0]->note.find("keeps both"), std::string::npos) << e505[0]->note;
    ASSERT_EQ(e505[0]->related.size(), 1u);
    EXPECT_EQ(e505[0]->related[0].location.start.column, e505[0]->location.start.column - 11);
    // Forge keeps both as two events: the evaluator's model must too.
    CheckOptions build;
    build.build_armature = true;
    const auto model = check_text(with_events(R"({"-0": "a", "0": "b"})"), build);
    ASSERT_TRUE(model.check.armature.has_value());
    EXPECT_EQ(model.check.armature->clips[0].events.size(), 2u);
    // "0" and "0.0" are one Float key: one event, the later text.
    const auto same = check_text(with_events(R"({"0": "a", "0.0": "b"})"), build);
    ASSERT_EQ(same.with_code("E505").size(), 1u);
    EXPECT_NE(same.with_code("E505")[0]->message.find("same float"), std::string::npos);
    ASSERT_TRUE(same.check.armature.has_value());
    ASSERT_EQ(same.check.armature->clips[0].events.size(), 1u);
    EXPECT_EQ(same.check.armature->clips[0].events[0].text, "b");
}

TEST(Conventions, ThreeTimesAtOneInstantAreReportedOncePerKey) {
    const auto checked = check_text(with_events(R"({"-0": "a", "0": "b", "0.0": "c"})"));
    EXPECT_EQ(checked.with_code("E505").size(), 2u) << checked.describe();
}

TEST(Conventions, InputTextInMessagesIsPrintable) {
    const auto checked =
        check_text("{\"joints\": {}, \"clips\": {}, \"a\\u001b[31mb\\nc\xFF\": 1}");
    const auto k102 = checked.with_code("K102");
    ASSERT_EQ(k102.size(), 1u) << checked.describe();
    EXPECT_EQ(k102[0]->message, "unknown key `a\\x1B[31mb\\nc\\xFF` in the armature");
    const auto loop = check_text(with_events("{}").replace(with_events("{}").find("\"loop\": true"),
                                                           12, "\"loop\": \"tr\xFF\\u0001e\""));
    ASSERT_EQ(loop.with_code("C302").size(), 1u) << loop.describe();
    EXPECT_NE(loop.with_code("C302")[0]->note.find("\"tr\\xFF\\x01e\""), std::string::npos)
        << loop.with_code("C302")[0]->note;
}

}  // namespace
}  // namespace armlint
