// The README's rule list is generated from the rule table; this keeps them in step.
#include <gtest/gtest.h>

#include "support/checking.hpp"
#include "support/process.hpp"

namespace armlint {
namespace {

TEST(Readme, RuleListMatchesTheRuleTable) {
    const std::string readme = testing::read_file(testing::source_dir() + "/README.md");
    const std::string begin = "<!-- rules:begin -->\n", end = "<!-- rules:end -->";
    const auto from = readme.find(begin), to = readme.find(end);
    ASSERT_NE(from, std::string::npos);
    ASSERT_NE(to, std::string::npos);
    const std::string listed = readme.substr(from + begin.size(), to - from - begin.size());
    const auto run = testing::run_armlint({"rules", "--format", "markdown"});
    EXPECT_EQ(run.exit_code, 0);
    EXPECT_EQ(listed, run.out) << "regenerate with: ./build/armlint rules --format markdown";
}

TEST(Readme, StartsWithTheTwoCommands) {
    const std::string readme = testing::read_file(testing::source_dir() + "/README.md");
    const std::string ci = testing::read_file(testing::source_dir() + "/.ci/run");
    EXPECT_NE(readme.find("```sh\nbash scripts/build && ./build/armlint check"), std::string::npos);
    EXPECT_NE(readme.find("\nbash scripts/test\n```"), std::string::npos);
    EXPECT_NE(ci.find("\nbash scripts/test\n"), std::string::npos);
}

}  // namespace
}  // namespace armlint
