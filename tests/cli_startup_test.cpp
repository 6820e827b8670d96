// A command line whose first word is a command defines that command's options alone, and
// `armlint --version` alone defines none (start-up is most of a one-file run). These hold that
// such a command line behaves exactly as one where every command is defined: `armlint help CMD`
// defines them all, and so do the man page and the completion scripts.
#include <gtest/gtest.h>

#include <string>

#include "support/process.hpp"

namespace armlint {
namespace {

using testing::run_armlint;

TEST(Startup, EveryCommandsHelpIsTheSameAloneAsAmongAllCommands) {
    for (const char* command : {"check", "sample", "rules", "explain", "schema", "plot", "preview",
                                "help", "man", "completion"}) {
        const auto alone = run_armlint({command, "--help"});
        const auto among_all = run_armlint({"help", command});
        EXPECT_EQ(alone.exit_code, 0) << command;
        EXPECT_EQ(among_all.exit_code, 0) << command;
        EXPECT_EQ(alone.out, among_all.out) << command;
        EXPECT_NE(alone.out.find(std::string("Usage: armlint ") + command), std::string::npos)
            << alone.out;
    }
}

TEST(Startup, UsageErrorsOfOneCommandNameItAndKeepTheirHints) {
    const auto missing = run_armlint({"sample"});
    EXPECT_EQ(missing.exit_code, 2);
    EXPECT_EQ(missing.err,
              "armlint: FILE is required\nRun 'armlint help sample' for more information.\n");
    const auto unknown = run_armlint({"plot", "--bogus", "x.json"});
    EXPECT_EQ(unknown.exit_code, 2);
    EXPECT_EQ(unknown.err,
              "armlint: The following argument was not expected: --bogus\n'--bogus' is not an "
              "option of 'armlint plot'; 'armlint help plot' lists them\nRun 'armlint help plot' "
              "for more information.\n");
    const auto typo = run_armlint({"check", "--statistic", "-"}, "{}");
    EXPECT_EQ(typo.exit_code, 2);
    EXPECT_NE(typo.err.find("'--statistic': did you mean '--statistics'?"), std::string::npos)
        << typo.err;
}

// Each check keeps the type of its option: a range over size_t prints its bound in full, not as
// a double.
TEST(Startup, ValueChecksKeepTheirTypesAndMessages) {
    const auto depth = run_armlint({"check", "--max-depth", "0", "samples"});
    EXPECT_EQ(depth.exit_code, 2);
    EXPECT_EQ(depth.err,
              "armlint: --max-depth: Value 0 not in range 1 to 9223372036854775807\nRun 'armlint "
              "help check' for more information.\n");
    const auto jobs = run_armlint({"sample", "-j", "2000", "x.json"});
    EXPECT_EQ(jobs.exit_code, 2);
    EXPECT_NE(jobs.err.find("--jobs: Value 2000 not in range 0 to 1024"), std::string::npos)
        << jobs.err;
    const auto warnings = run_armlint({"check", "--max-warnings", "x", "samples"});
    EXPECT_EQ(warnings.exit_code, 2);
    EXPECT_NE(warnings.err.find("--max-warnings: must be a non-negative integer, not x"),
              std::string::npos)
        << warnings.err;
    const auto view = run_armlint({"preview", "--view", "bottom", "x.json"});
    EXPECT_EQ(view.exit_code, 2);
    EXPECT_NE(view.err.find("--view: bottom not in {iso,front,side,top}"), std::string::npos)
        << view.err;
}

TEST(Startup, VersionAloneOrWithOtherWordsPrintsTheVersion) {
    const auto alone = run_armlint({"--version"});
    EXPECT_EQ(alone.exit_code, 0);
    EXPECT_TRUE(alone.out.starts_with("armlint ")) << alone.out;
    for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
             {"--version", "--version"}, {"--version", "check"}, {"--help", "--version"}}) {
        const auto run = run_armlint(args);
        EXPECT_EQ(run.exit_code, 0) << args.back();
        EXPECT_EQ(run.out, alone.out) << args.back();
        EXPECT_EQ(run.err, "") << args.back();
    }
}

}  // namespace
}  // namespace armlint

namespace armlint {
namespace {

// ARMLINT_TIMINGS=1 says on standard error how long each phase of a check took (what the
// bench's notes quote), and changes nothing else.
TEST(Startup, TimingsGoToStandardErrorAndChangeNothingElse) {
    const auto plain = testing::run_armlint({"check", "samples"});
    const auto timed = testing::run_armlint({"check", "samples"}, "", {"ARMLINT_TIMINGS=1"});
    EXPECT_EQ(timed.exit_code, plain.exit_code);
    EXPECT_EQ(timed.out, plain.out);
    EXPECT_EQ(plain.err.find("timings"), std::string::npos) << plain.err;
    for (const char* phase : {"armlint: timings: discovery ", "; phase 1: the files ",
                              "; phase 2: the pack rules ", "; output "}) {
        EXPECT_NE(timed.err.find(phase), std::string::npos) << phase << "\n" << timed.err;
    }
}

}  // namespace
}  // namespace armlint
