// The version is written in one place, CMakeLists.txt's project(); `armlint --version` and the
// SARIF driver print that one.
#include <gtest/gtest.h>
#include <rapidjson/document.h>

#include <regex>

#include "support/checking.hpp"
#include "support/process.hpp"

namespace armlint {
namespace {

std::string project_version() {
    const std::string cmake = testing::read_file(testing::source_dir() + "/CMakeLists.txt");
    std::smatch match;
    if (!std::regex_search(cmake, match, std::regex(R"(project\(armlint VERSION ([0-9.]+))"))) {
        return "";
    }
    return match[1];
}

TEST(Version, VersionFlagPrintsTheProjectVersion) {
    const std::string version = project_version();
    ASSERT_FALSE(version.empty());
    const auto run = testing::run_armlint({"--version"});
    EXPECT_EQ(run.exit_code, 0);
    EXPECT_EQ(run.out, "armlint " + version + "\n");
}

TEST(Version, SarifDriverHasTheSameVersion) {
    const auto run = testing::run_armlint({"check", "--format", "sarif", "-"}, "{}");
    rapidjson::Document doc;
    ASSERT_FALSE(doc.Parse(run.out.c_str()).HasParseError()) << run.out;
    EXPECT_EQ(std::string(doc["runs"][0]["tool"]["driver"]["version"].GetString()),
              project_version());
}

}  // namespace
}  // namespace armlint
