// --severity (and the configuration's `severity`): the lowest severity reported. What is below
// it is not shown but still counted: the summary says how many were hidden, JSON keeps the real
// counts, --statistics counts them at their configured severity, and hidden ones never take a
// shown one's place under the per-file cap.
#include <gtest/gtest.h>
#include <rapidjson/document.h>

#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace armlint {
namespace {

using testing::run_armlint;

// One warning (C301, no loop) and one info (J210, `spare` is never animated).
const char* kWarningAndInfo = R"({"joints": {"lid": {"0": [1]}, "spare": {"1": [1]}},
  "clips": {"open": {"joint_clips": {"lid": [{"variable": "offset_y", "type": "uniform",
  "interpolation": "linear", "samples": [0, 0.5]}]}, "events": {}}}})";

TEST(Severity, DefaultIsWarningAndTheSummaryCountsWhatWasHidden) {
    for (const char* format : {"text", "concise"}) {
        const auto run = run_armlint({"check", "--format", format, "-"}, kWarningAndInfo);
        EXPECT_EQ(run.exit_code, 0) << format;
        EXPECT_EQ(run.out.find("J210"), std::string::npos) << format << run.out;
        EXPECT_NE(run.out.find("C301"), std::string::npos) << format;
        EXPECT_NE(
            run.out.find("0 errors, 1 warning (1 info hidden: --severity info) in 1 of 1 file"),
            std::string::npos)
            << format << run.out;
    }
}

TEST(Severity, InfoShowsEverything) {
    const auto run =
        run_armlint({"check", "--format", "concise", "--severity", "info", "-"}, kWarningAndInfo);
    EXPECT_NE(run.out.find("info[J210]"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("0 errors, 1 warning, 1 info in 1 of 1 file"), std::string::npos);
}

TEST(Severity, ErrorHidesWarningsAndInfosAndNamesTheLowestHidden) {
    const auto run =
        run_armlint({"check", "--format", "concise", "--severity", "error", "-"}, kWarningAndInfo);
    EXPECT_EQ(run.out, "0 errors (1 warning, 1 info hidden: --severity info) in 0 of 1 file\n");
}

TEST(Severity, EveryMachineFormatLeavesHiddenOnesOutButJsonCountsThem) {
    // How each format names a diagnostic's rule (SARIF lists every rule in its driver).
    const std::pair<const char*, const char*> formats[] = {{"json", "\"code\": \""},
                                                           {"sarif", "\"ruleId\": \""},
                                                           {"github", "title="},
                                                           {"junit", "["}};
    for (const auto& [format, marker] : formats) {
        const auto run = run_armlint({"check", "--format", format, "-"}, kWarningAndInfo);
        EXPECT_EQ(run.out.find(std::string(marker) + "J210"), std::string::npos) << format;
        EXPECT_NE(run.out.find(std::string(marker) + "C301"), std::string::npos) << format;
    }
    const auto json = run_armlint({"check", "--format", "json", "-"}, kWarningAndInfo);
    rapidjson::Document doc;
    ASSERT_FALSE(doc.Parse(json.out.c_str()).HasParseError());
    EXPECT_EQ(doc["summary"]["infos"].GetUint(), 1u);  // the real count
    EXPECT_EQ(doc["summary"]["warnings"].GetUint(), 1u);
    EXPECT_EQ(doc["summary"]["hidden"].GetUint(), 1u);
    EXPECT_EQ(doc["files"][0]["hidden"].GetUint(), 1u);
    EXPECT_EQ(doc["files"][0]["dropped"].GetUint(), 0u);
    EXPECT_EQ(doc["files"][0]["diagnostics"].Size(), 1u);
}

TEST(Severity, ConfigurationKeyAndTheCommandLineWins) {
    testing::TempDir dir("severity-config");
    dir.write("armlint.toml", "severity = \"info\"\n");
    dir.write("assets/m/armatures/a.json", kWarningAndInfo);
    const auto configured = run_armlint({"check", "--format", "concise", "-q"}, "", {}, dir.str());
    EXPECT_NE(configured.out.find("info[J210]"), std::string::npos) << configured.out;
    const auto overridden = run_armlint(
        {"check", "--format", "concise", "-q", "--severity", "warning"}, "", {}, dir.str());
    EXPECT_EQ(overridden.out.find("J210"), std::string::npos) << overridden.out;
    dir.write("armlint.toml", "severity = \"loud\"\n");
    const auto bad = run_armlint({"check"}, "", {}, dir.str());
    EXPECT_EQ(bad.exit_code, 2);
    EXPECT_NE(bad.err.find("armlint.toml:1:12: error: `severity` must be"), std::string::npos)
        << bad.err;
}

TEST(Severity, WhatFailsTheRunIsShownEvenBelowTheSeverity) {
    // --fail-on warning makes the warning fail the run: it is shown although --severity error.
    const auto run = run_armlint(
        {"check", "--format", "concise", "--severity", "error", "--fail-on", "warning", "-"},
        kWarningAndInfo);
    EXPECT_EQ(run.exit_code, 1);
    EXPECT_NE(run.out.find("warning[C301]"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("(1 info hidden: --severity info)"), std::string::npos) << run.out;
}

TEST(Severity, StatisticsCountHiddenOnesAtTheirConfiguredSeverity) {
    testing::TempDir dir("severity-stats");
    dir.write("armlint.toml", "[rules]\nunused-joint = \"warning\"\nmissing-loop = \"info\"\n");
    dir.write("a.json", kWarningAndInfo);
    const auto run =
        run_armlint({"check", "--statistics", "--format", "concise", "a.json"}, "", {}, dir.str());
    // J210 is a warning here (shown), C301 an info (hidden but counted).
    EXPECT_NE(run.out.find("     1  J210  unused-joint               warning"), std::string::npos)
        << run.out;
    EXPECT_NE(run.out.find("     1  C301  missing-loop               info"), std::string::npos);
    EXPECT_NE(run.out.find("warning[J210]"), std::string::npos);
    EXPECT_EQ(run.out.find("info[C301]"), std::string::npos);
}

TEST(Severity, HiddenInfosTakeNoPlaceUnderTheCap) {
    // 1,100 unused joints (infos) before two warnings: with infos hidden, the warnings are shown
    // and nothing is "not shown" for the cap.
    std::string joints = R"("lid": {"0": [1]})";
    for (int i = 0; i < 1100; ++i)
        joints += ", \"j" + std::to_string(i) + "\": {\"" + std::to_string(i + 1) + "\": [1]}";
    const std::string text = "{\"joints\": {" + joints + R"(}, "clips": {"open": {"joint_clips":
      {"lid": [{"variable": "offset_y", "type": "uniform", "interpolation": "linear",
      "samples": [0, 0.5]}]}, "events": {}, "x": 1}}})";
    const auto run = run_armlint({"check", "--format", "concise", "-"}, text);
    EXPECT_NE(run.out.find("warning[C301]"), std::string::npos);
    EXPECT_NE(run.out.find("warning[K102]"), std::string::npos);
    EXPECT_EQ(run.out.find("not shown"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("0 errors, 2 warnings (1100 infos hidden: --severity info)"),
              std::string::npos);
}

}  // namespace
}  // namespace armlint
