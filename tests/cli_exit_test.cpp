// Why a run exits 1 is said on standard error in every format, JUnit's failures agree with the
// exit status, --exit-zero, and --max-warnings accepts only what the configuration accepts.
#include <gtest/gtest.h>

#include "support/fixtures.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace armlint {
namespace {

using testing::run_armlint;

// One warning: C301 (no loop).
constexpr const char* kWarning = testing::kC301Armature;
// One error: V401 (unknown variable).
constexpr const char* kError = testing::kV401LoopingArmature;

const char* kFormats[] = {"text", "concise", "json", "sarif", "github", "junit"};

TEST(ExitReason, MaxWarningsInEveryFormat) {
    for (const char* format : kFormats) {
        const auto run =
            run_armlint({"check", "--format", format, "--max-warnings", "0", "-"}, kWarning);
        EXPECT_EQ(run.exit_code, 1) << format;
        EXPECT_EQ(run.err, "armlint: exit 1: 1 warning, more than --max-warnings 0\n") << format;
    }
}

TEST(ExitReason, FailOnWarningInEveryFormat) {
    for (const char* format : kFormats) {
        const auto run =
            run_armlint({"check", "--format", format, "--fail-on", "warning", "-"}, kWarning);
        EXPECT_EQ(run.exit_code, 1) << format;
        EXPECT_EQ(run.err, "armlint: exit 1: 1 warning and --fail-on warning\n") << format;
    }
}

TEST(ExitReason, ErrorsAndNothingOnACleanRun) {
    const auto failed = run_armlint({"check", "--format", "json", "-"}, kError);
    EXPECT_EQ(failed.exit_code, 1);
    EXPECT_EQ(failed.err, "armlint: exit 1: 1 error\n");
    const auto clean = run_armlint({"check", "--max-warnings", "1", "-"}, kWarning);
    EXPECT_EQ(clean.exit_code, 0);
    EXPECT_EQ(clean.err, "");
}

TEST(ExitReason, NamesTheConfigurationFileWhenTheGateIsSetThere) {
    testing::TempDir dir("exit-config");
    dir.write("armlint.toml", "max-warnings = 0\n");
    dir.write("packs/m/armatures/a.json", kWarning);
    const auto run = run_armlint({"check", "-q"}, "", {}, dir.str());
    EXPECT_EQ(run.exit_code, 1);
    EXPECT_EQ(run.err, "armlint: exit 1: 1 warning, more than max-warnings = 0 in armlint.toml\n");
}

TEST(ExitReason, UnreadablePathsExitTwoWithTheirCount) {
    const auto run = run_armlint({"check", "--format", "json", "no/such/file.json"});
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_NE(run.err.find("armlint: exit 2: 1 path could not be read"), std::string::npos)
        << run.err;
}

TEST(JunitAgreesWithTheExitStatus, MaxWarningsMakesTheWarningsFailures) {
    const auto passing = run_armlint({"check", "--format", "junit", "-"}, kWarning);
    EXPECT_EQ(passing.exit_code, 0);
    EXPECT_NE(passing.out.find("failures=\"0\""), std::string::npos) << passing.out;
    const auto gated =
        run_armlint({"check", "--format", "junit", "--max-warnings", "0", "-"}, kWarning);
    EXPECT_EQ(gated.exit_code, 1);
    EXPECT_NE(gated.out.find("failures=\"1\""), std::string::npos) << gated.out;
    EXPECT_NE(gated.out.find("<failure type=\"C301\""), std::string::npos);
    const auto within =
        run_armlint({"check", "--format", "junit", "--max-warnings", "1", "-"}, kWarning);
    EXPECT_EQ(within.exit_code, 0);
    EXPECT_NE(within.out.find("failures=\"0\""), std::string::npos) << within.out;
}

TEST(ExitZero, ExitsZeroOnErrorsAndGatesButNotOnUsageErrors) {
    const auto errors = run_armlint({"check", "--exit-zero", "-"}, kError);
    EXPECT_EQ(errors.exit_code, 0);
    EXPECT_NE(errors.out.find("error[V401]"), std::string::npos);  // still reported
    EXPECT_EQ(errors.err, "");
    EXPECT_EQ(
        run_armlint({"check", "--exit-zero", "--fail-on", "warning", "-"}, kWarning).exit_code, 0);
    EXPECT_EQ(run_armlint({"check", "--exit-zero", "--no-such-flag", "-"}, kError).exit_code, 2);
    EXPECT_EQ(run_armlint({"check", "--exit-zero", "no/such/file.json"}).exit_code, 2);
}

TEST(MaxWarnings, NegativeOrNonNumericIsAUsageErrorAsInTheConfiguration) {
    for (const char* value : {"-1", "x", "1.5"}) {
        const auto run = run_armlint({"check", "--max-warnings", value, "-"}, kWarning);
        EXPECT_EQ(run.exit_code, 2) << value;
        EXPECT_NE(run.err.find("--max-warnings: must be a non-negative integer"), std::string::npos)
            << run.err;
        EXPECT_TRUE(run.out.empty());
    }
    testing::TempDir dir("max-warnings");
    dir.write("armlint.toml", "max-warnings = -1\n");
    const auto config = run_armlint({"check", "-"}, kWarning, {}, dir.str());
    EXPECT_EQ(config.exit_code, 2);
    EXPECT_NE(config.err.find("`max-warnings` must be a non-negative integer"), std::string::npos);
}

}  // namespace
}  // namespace armlint
