// No error is ever lost: a file with more warnings than the per-file cap, followed by an error,
// fails in every format, with and without the warnings turned off, and every count is the real
// one (issue: "policy before the cap").
#include <gtest/gtest.h>
#include <rapidjson/document.h>

#include <string>

#include "support/process.hpp"

namespace armlint {
namespace {

using testing::run_armlint;

// 1,200 samples written as strings (K108 warnings), then an unknown variable (V401, an error).
std::string warnings_then_error() {
    std::string samples;
    for (int i = 0; i < 1200; ++i)
        samples += std::string(i ? ", " : "") + "\"1\"";
    return R"({"joints": {"lid": {"0": [1]}}, "clips": {"open": {"loop": true, "joint_clips":)"
           R"( {"lid": [{"variable": "offset_x", "type": "uniform", "interpolation": "linear",)"
           R"( "samples": [)" +
           samples +
           R"(]}, {"variable": "axis_Y", "type": "uniform", "interpolation": "linear",)"
           R"( "samples": [0, 1]}]}, "events": {}}}})";
}

struct FormatCase {
    const char* format;
    const char* error_marker;   // how the format shows the V401 error
    const char* hidden_marker;  // how it says that 200 warnings were not shown
};

void PrintTo(const FormatCase& c, std::ostream* os) {
    *os << c.format;
}

class ErrorAfterTheCap : public ::testing::TestWithParam<FormatCase> {};

TEST_P(ErrorAfterTheCap, FailsAndShowsTheError) {
    const FormatCase& c = GetParam();
    for (bool ignore_warnings : {false, true}) {
        std::vector<std::string> args{"check", "--format", c.format, "--stdin-filename",
                                      "many.json"};
        if (ignore_warnings) args.insert(args.end(), {"--ignore", "K108"});
        args.push_back("-");
        const auto run = run_armlint(args, warnings_then_error());
        EXPECT_EQ(run.exit_code, 1) << c.format << (ignore_warnings ? " --ignore K108" : "");
        EXPECT_NE(run.out.find(c.error_marker), std::string::npos) << c.format << "\n"
                                                                   << run.out.substr(0, 3000);
        const bool mentions_hidden = run.out.find(c.hidden_marker) != std::string::npos;
        EXPECT_EQ(mentions_hidden, !ignore_warnings) << c.format;
    }
}

constexpr FormatCase kFormats[] = {
    {"text", "error[V401]: unknown variable `axis_Y`", "200 more not shown"},
    {"concise", "many.json:1:6188: error[V401]", "200 more not shown"},
    {"json", "\"code\": \"V401\"", "\"dropped\": 200"},
    {"sarif", "\"ruleId\": \"V401\"", "many.json: 200 more not shown"},
    {"github", "::error file=many.json,", "::notice file=many.json,title=armlint::200"},
    {"junit", "<failure type=\"V401\"", "many.json: 200 more not shown"},
};

INSTANTIATE_TEST_SUITE_P(EveryFormat, ErrorAfterTheCap, ::testing::ValuesIn(kFormats),
                         [](const auto& info) { return std::string(info.param.format); });

TEST(ErrorAfterTheCapCounts, SummaryCountsEverything) {
    const auto text = run_armlint({"check", "-"}, warnings_then_error());
    EXPECT_NE(text.out.find("1 error, 1200 warnings in 1 of 1 file"), std::string::npos)
        << text.out.substr(text.out.size() - 500);
    const auto ignored = run_armlint({"check", "--ignore", "K108", "-"}, warnings_then_error());
    EXPECT_NE(ignored.out.find("1 error, 0 warnings in 1 of 1 file"), std::string::npos);
    EXPECT_EQ(ignored.out.find("not shown"), std::string::npos);

    const auto json = run_armlint({"check", "--format", "json", "-"}, warnings_then_error());
    rapidjson::Document doc;
    ASSERT_FALSE(doc.Parse(json.out.c_str()).HasParseError());
    EXPECT_EQ(doc["summary"]["errors"].GetUint(), 1u);
    EXPECT_EQ(doc["summary"]["warnings"].GetUint(), 1200u);
    EXPECT_EQ(doc["files"][0]["dropped"].GetUint(), 200u);
    EXPECT_EQ(doc["files"][0]["diagnostics"].Size(), 1001u);
}

TEST(ErrorAfterTheCapCounts, GatesAndStatisticsCountWhatWasNotShown) {
    std::string only_warnings = warnings_then_error();
    only_warnings.replace(only_warnings.find("axis_Y"), 6, "offset_y");
    const auto over = run_armlint({"check", "--max-warnings", "1199", "-"}, only_warnings);
    EXPECT_EQ(over.exit_code, 1);
    const auto at = run_armlint({"check", "--max-warnings", "1200", "-"}, only_warnings);
    EXPECT_EQ(at.exit_code, 0);
    const auto stats = run_armlint({"check", "--statistics", "-"}, only_warnings);
    EXPECT_NE(stats.out.find("  1200  K108  number-as-string"), std::string::npos) << stats.out;
}

TEST(ErrorAfterTheCapCounts, SampleRefusesTheFile) {
    const std::string path = ::testing::TempDir() + "/armlint-many.json";
    FILE* f = std::fopen(path.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    const std::string text = warnings_then_error();
    std::fwrite(text.data(), 1, text.size(), f);
    std::fclose(f);
    const auto run = run_armlint({"sample", path});
    EXPECT_EQ(run.exit_code, 1);
    EXPECT_NE(run.err.find("error[V401]"), std::string::npos);
    EXPECT_NE(run.err.find("it is not sampled"), std::string::npos);
    EXPECT_TRUE(run.out.empty());
}

}  // namespace
}  // namespace armlint
