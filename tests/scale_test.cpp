// Big and deep inputs through the real binary: memory stays flat on a 100 MB file and a million
// levels of nesting give a diagnostic, not a crash.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "support/process.hpp"

namespace armlint {
namespace {

namespace fs = std::filesystem;
using testing::run_armlint;

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
// Under the sanitizers every byte costs ten times more: the same tests on a tenth of the input
// (the memory bounds are only measured without them).
constexpr std::size_t kScale = kSanitized ? 10 : 1;

fs::path temp_file(const std::string& name) {
    return fs::temp_directory_path() / ("armlint-" + std::to_string(::getpid()) + "-" + name);
}

// A valid armature of about `megabytes` MB: 100 joints, one looping clip, long sample arrays.
void write_large_armature(const fs::path& path, std::size_t megabytes) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    const int joints = 100;
    std::fputs("{\n  \"joints\": {\n", f);
    for (int j = 0; j < joints; ++j)
        std::fprintf(f, "    \"j%d\": {\"%d\": [1.0]}%s\n", j, j, j + 1 < joints ? "," : "");
    std::fputs(
        "  },\n  \"clips\": {\n    \"spin\": {\n      \"loop\": true,\n      \"joint_clips\": {\n",
        f);
    const std::size_t per_joint = megabytes * 1024 * 1024 / joints;
    std::string row;
    for (int i = 0; i < 64; ++i)
        row += "0.0625, 0.125, 0.1875, 0.25, ";
    for (int j = 0; j < joints; ++j) {
        std::fprintf(f,
                     "        \"j%d\": [{\"variable\": \"offset_y\", \"type\": \"uniform\", "
                     "\"interpolation\": \"linear\", \"samples\": [\n",
                     j);
        for (std::size_t written = 0; written < per_joint; written += row.size() + 1) {
            std::fputs(row.c_str(), f);
            std::fputc('\n', f);
        }
        std::fprintf(f, "0]}]%s\n", j + 1 < joints ? "," : "");
    }
    std::fputs("      },\n      \"events\": {}\n    }\n  }\n}\n", f);
    std::fclose(f);
}

TEST(Scale, HundredMegabyteFileInFlatMemory) {
    const fs::path path = temp_file("large.json");
    write_large_armature(path, 100 / kScale);
    ASSERT_GE(fs::file_size(path), 100u * 1000 * 1000 / kScale);
    const auto run = run_armlint({"check", "--color", "never", path.string()});
    fs::remove(path);
    EXPECT_EQ(run.exit_code, 0) << run.out.substr(0, 2000);
    EXPECT_NE(run.out.find("0 errors, 0 warnings in 0 of 1 file"), std::string::npos) << run.out;
    if (!kSanitized) {
        EXPECT_LT(run.max_rss_kib, 32 * 1024) << "peak RSS in KiB";
    }
}

// Ten million diagnostics (every sample written as a string) are counted, not kept: memory stays
// flat, and the summary and the exit status still see all of them.
TEST(Scale, TenMillionDiagnosticsInFlatMemory) {
    const fs::path path = temp_file("quoted.json");
    {
        std::FILE* f = std::fopen(path.c_str(), "wb");
        ASSERT_NE(f, nullptr);
        std::fputs(R"({"joints": {"j": {"0": [1]}}, "clips": {"c": {"loop": true, )"
                   R"("joint_clips": {"j": [{"variable": "offset_y", "type": "uniform", )"
                   R"("interpolation": "linear", "samples": [)",
                   f);
        std::string row;
        for (int i = 0; i < 1000; ++i)
            row += "\"1\",";
        for (std::size_t i = 0; i < 10000 / kScale; ++i) {
            std::fputs(row.c_str(), f);
            std::fputc('\n', f);
        }
        std::fputs(R"("2"]}]}, "events": {}}}})", f);
        std::fclose(f);
    }
    const std::size_t warnings = 10000000 / kScale + 1;
    ASSERT_GE(fs::file_size(path), 40u * 1000 * 1000 / kScale);
    const auto run =
        run_armlint({"check", "--max-warnings", std::to_string(warnings - 1), path.string()});
    fs::remove(path);
    EXPECT_EQ(run.exit_code, 1) << run.out.substr(0, 500);  // one more than --max-warnings
    EXPECT_NE(run.out.find(fmt::format("0 errors, {} warnings in 1 of 1 file", warnings)),
              std::string::npos)
        << run.out.substr(run.out.size() > 500 ? run.out.size() - 500 : 0);
    EXPECT_NE(run.out.find(fmt::format("{0} more not shown: {0} warnings", warnings - 1000)),
              std::string::npos);
    if (!kSanitized) {
        EXPECT_LT(run.max_rss_kib, 32 * 1024) << "peak RSS in KiB";
    }
}

TEST(Scale, MillionLevelsUnderAClipGetADiagnostic) {
    const std::size_t depth = 1000000;
    std::string json = R"({"joints": {}, "clips": {"c": {"loop": true, "joint_clips": {},)"
                       R"( "events": {}, "deep": )";
    json += std::string(depth, '[') + std::string(depth, ']') + "}}}";
    const auto run = run_armlint({"check", "--format", "json", "-"}, json);
    EXPECT_EQ(run.signal, 0);
    EXPECT_EQ(run.exit_code, 1);
    EXPECT_NE(run.out.find("\"S008\""), std::string::npos);
    EXPECT_NE(run.out.find("\"pointer\": \"/clips/c/deep\""), std::string::npos) << run.out;
}

TEST(Scale, MillionLevelsUnderATopLevelUnknownKeyAreFineForForge) {
    const std::size_t depth = 1000000;
    std::string json = R"({"joints": {}, "clips": {}, "deep": )";
    json += std::string(depth, '[') + std::string(depth, ']') + "}";
    const auto run = run_armlint({"check", "--format", "json", "-"}, json);
    EXPECT_EQ(run.exit_code, 0);
    EXPECT_EQ(run.out.find("\"S008\""), std::string::npos);
    EXPECT_NE(run.out.find("\"K102\""), std::string::npos);
}

TEST(Scale, MillionOpenBracketsAreNotJson) {
    const auto run = run_armlint({"check", "--format", "json", "-"}, std::string(1000000, '['));
    EXPECT_EQ(run.signal, 0);
    EXPECT_EQ(run.exit_code, 1);
    EXPECT_NE(run.out.find("\"S001\""), std::string::npos);
}

}  // namespace
}  // namespace armlint
