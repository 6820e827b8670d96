// End-to-end tests of the CI and pre-commit integration: output formats, gating flags,
// configuration files, parallel checking and the rule documentation commands.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "armlint/rules.hpp"
#include "support/checking.hpp"
#include "support/process.hpp"

namespace armlint {
namespace {

namespace fs = std::filesystem;
using testing::run_armlint;

// Errors: V401 (unknown variable). Warnings: K102 (unknown key), C301 (no loop).
const char* kMixed = R"({"joints": {"lid": {"0": [1]}}, "clips": {"open": {
  "joint_clips": {"lid": [{"variable": "offset_q", "type": "uniform",
  "interpolation": "linear", "samples": [0, 0.5]}]}, "events": {}, "speed": 2}}})";
// Warnings only: C301.
const char* kWarningOnly = R"({"joints": {"lid": {"0": [1]}}, "clips": {"open": {
  "joint_clips": {"lid": [{"variable": "offset_y", "type": "uniform",
  "interpolation": "linear", "samples": [0, 0.5]}]}, "events": {}}}})";

class TempDir {
  public:
    explicit TempDir(const std::string& name)
        : path_(fs::temp_directory_path() /
                ("armlint-ci-" + name + "-" + std::to_string(::getpid()))) {
        fs::remove_all(path_);
        fs::create_directories(path_);
    }
    ~TempDir() { fs::remove_all(path_); }
    const fs::path& path() const { return path_; }
    std::string write(const std::string& relative, const std::string& text) const {
        fs::create_directories((path_ / relative).parent_path());
        std::ofstream(path_ / relative, std::ios::binary) << text;
        return (path_ / relative).string();
    }

  private:
    fs::path path_;
};

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
        ++n;
    return n;
}

TEST(Formats, ConciseIsOneLinePerDiagnostic) {
    const auto run =
        run_armlint({"check", "--format", "concise", "--stdin-filename", "a.json", "-"}, kMixed);
    EXPECT_EQ(run.exit_code, 1);
    EXPECT_EQ(run.out,
              "a.json:1:51: warning[C301]: the clip `open` has no `loop`\n"
              "a.json:2:40: error[V401]: unknown variable `offset_q`\n"
              "a.json:3:68: warning[K102]: unknown key `speed` in the clip\n"
              "1 error, 2 warnings in 1 of 1 file\n"
              "fixable: 1 with --fix\n");
}

TEST(Formats, GithubEscapesPropertiesAndMessages) {
    TempDir dir("github");
    // A file name with a comma and a colon; a key with a percent sign, a colon, a comma and a
    // newline (written as \n in JSON), which the unknown-key message quotes as printable text.
    const std::string file =
        dir.write("a,b:c.json", R"({"joints": {}, "clips": {}, "x%y:z,w\nv": 1})");
    const auto run =
        run_armlint({"check", "--format", "github", "a,b:c.json"}, "", {}, dir.path().string());
    EXPECT_EQ(run.exit_code, 0);
    EXPECT_EQ(
        run.out,
        "::warning file=a%2Cb%3Ac.json,line=1,col=29,endLine=1,endColumn=41,title=K102::"
        "unknown key `x%25y:z,w\\nv` in the armature%0Ahelp: delete it, or start it with `_` to "
        "keep it as a comment; the armature keys are `joints`, `clips`, `$schema`\n");
}

TEST(Formats, GithubUsesNoticeForInfos) {
    const auto run = run_armlint(
        {"check", "--format", "github", "--severity", "info", "samples/bad/empty-clip.json"});
    EXPECT_EQ(run.out.rfind("::notice file=samples/bad/empty-clip.json,line=", 0), 0u) << run.out;
}

TEST(Formats, JunitHasOneTestcasePerFileAndFailuresForErrors) {
    TempDir dir("junit");
    dir.write("packs/m/armatures/a.json", kMixed);
    dir.write("packs/m/armatures/b.json", kWarningOnly);
    const auto run = run_armlint({"check", "--format", "junit", "."}, "", {}, dir.path().string());
    EXPECT_EQ(run.exit_code, 1);
    EXPECT_EQ(run.out.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites", 0), 0u);
    EXPECT_EQ(count(run.out, "<testcase "), 2u);
    EXPECT_EQ(count(run.out, "<failure type=\"V401\""), 1u) << run.out;
    EXPECT_NE(run.out.find("tests=\"2\" failures=\"1\" errors=\"0\""), std::string::npos);
    EXPECT_NE(run.out.find("<system-out>"), std::string::npos);  // the warnings
    EXPECT_NE(run.out.find("`offset_q`"), std::string::npos);
    const auto strict = run_armlint({"check", "--format", "junit", "--fail-on", "warning", "."}, "",
                                    {}, dir.path().string());
    EXPECT_NE(strict.out.find("failures=\"4\""), std::string::npos) << strict.out;
}

TEST(Gating, FailOnAndMaxWarnings) {
    EXPECT_EQ(run_armlint({"check", "-q", "-"}, kWarningOnly).exit_code, 0);
    EXPECT_EQ(run_armlint({"check", "-q", "--fail-on", "warning", "-"}, kWarningOnly).exit_code, 1);
    EXPECT_EQ(run_armlint({"check", "-q", "--max-warnings", "0", "-"}, kWarningOnly).exit_code, 1);
    EXPECT_EQ(run_armlint({"check", "-q", "--max-warnings", "1", "-"}, kWarningOnly).exit_code, 0);
    EXPECT_EQ(run_armlint({"check", "--fail-on", "info", "-"}, kWarningOnly).exit_code, 2);
}

TEST(Gating, SelectAndIgnoreByCodeNameOrPrefix) {
    const auto only =
        run_armlint({"check", "--format", "concise", "-q", "--select", "V401", "-"}, kMixed);
    EXPECT_EQ(count(only.out, "\n"), 1u) << only.out;
    EXPECT_NE(only.out.find("[V401]"), std::string::npos);
    const auto prefix =
        run_armlint({"check", "--format", "concise", "-q", "--select", "C,K", "-"}, kMixed);
    EXPECT_EQ(prefix.exit_code, 0) << prefix.out;  // the only error is V401, not selected
    EXPECT_EQ(count(prefix.out, "\n"), 2u) << prefix.out;
    const auto ignored = run_armlint(
        {"check", "--format", "concise", "-q", "--ignore", "unknown-variable,C301", "-"}, kMixed);
    EXPECT_EQ(ignored.exit_code, 0);
    EXPECT_EQ(ignored.out, "<stdin>:3:68: warning[K102]: unknown key `speed` in the clip\n");
    const auto unknown = run_armlint({"check", "--select", "Q999", "-"}, kMixed);
    EXPECT_EQ(unknown.exit_code, 2);
    EXPECT_NE(unknown.err.find("unknown rule `Q999`"), std::string::npos);
}

TEST(Gating, StatisticsCountPerRule) {
    std::vector<std::string> args{"check", "--statistics", "-q", "--format", "concise"};
    for (const auto& entry : fs::directory_iterator(testing::source_dir() + "/samples/bad")) {
        args.push_back(entry.path().string());
    }
    const auto run = run_armlint(args);
    EXPECT_NE(run.out.find("     2  K106  pair-array-map"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("     1  V401  unknown-variable"), std::string::npos);
}

TEST(Config, RulesSeveritiesSelectionAndPerFileIgnores) {
    TempDir dir("config");
    dir.write(".git/HEAD", "ref: refs/heads/main\n");
    dir.write("packs/m/armatures/a.json", kMixed);
    dir.write("packs/legacy/armatures/b.json", kMixed);
    dir.write("armlint.toml", R"(# armlint configuration
fail-on = "warning"

[rules]
V401 = "warning"      # a code
unknown-key = "off"   # a name

[per-file-ignores]
"packs/legacy/**" = ["C301", "V4"]
)");
    dir.write("sub/x.txt", "");
    // Found from a sub-folder by walking up; V401 is now a warning, K102 off.
    const auto run = run_armlint({"check", "--format", "concise", "-q", ".."}, "", {},
                                 (dir.path() / "sub").string());
    EXPECT_EQ(run.out,
              "../packs/m/armatures/a.json:1:51: warning[C301]: the clip `open` has no `loop`\n"
              "../packs/m/armatures/a.json:2:40: warning[V401]: unknown variable `offset_q`\n")
        << run.out << run.err;
    EXPECT_EQ(run.exit_code, 1);  // fail-on = "warning"
    const auto ignoring = run_armlint({"check", "--format", "concise", "-q", "--no-config", "."},
                                      "", {}, dir.path().string());
    EXPECT_EQ(count(ignoring.out, "[V401]"), 2u) << ignoring.out;
    EXPECT_EQ(count(ignoring.out, "error[V401]"), 2u);
}

TEST(Config, IncludeAndExcludeGlobsForTheWalk) {
    TempDir dir("globs");
    dir.write("packs/m/armatures/a.json", kMixed);
    dir.write("packs/m/armatures/old/b.json", kMixed);
    dir.write("extra/c.json", kMixed);
    dir.write(".armlint.toml", "include = [\"extra/*.json\"]\nexclude = [\"**/old/**\"]\n");
    const auto run = run_armlint({"check", "--format", "concise", "-q", "--select", "V401"}, "", {},
                                 dir.path().string());
    EXPECT_EQ(run.out,
              "extra/c.json:2:40: error[V401]: unknown variable `offset_q`\n"
              "packs/m/armatures/a.json:2:40: error[V401]: unknown variable `offset_q`\n")
        << run.out << run.err;
}

TEST(Config, MistakesAreErrorsWithTheirPositionAndExitTwo) {
    TempDir dir("badconfig");
    dir.write("armlint.toml", "selct = [\"V401\"]\n\n[rules]\nQ123 = \"off\"\nV401 = \"loud\"\n");
    const auto run = run_armlint({"check", "-"}, kMixed, {}, dir.path().string());
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_NE(run.err.find("armlint.toml:1:1: error: unknown key `selct` in the configuration "
                           "(did you mean `select`?)"),
              std::string::npos)
        << run.err;
    EXPECT_NE(run.err.find("armlint.toml:4:1: error: unknown rule `Q123`"), std::string::npos);
    EXPECT_NE(run.err.find("armlint.toml:5:8: error: a rule's level is"), std::string::npos);
    EXPECT_TRUE(run.out.empty());
    const auto syntax = dir.write("broken.toml", "select = [\n");
    const auto broken = run_armlint({"check", "--config", syntax, "-"}, kMixed);
    EXPECT_EQ(broken.exit_code, 2);
    EXPECT_NE(broken.err.find("broken.toml:"), std::string::npos) << broken.err;
    EXPECT_EQ(run_armlint({"check", "--config", "/no/such.toml", "-"}, kMixed).exit_code, 2);
}

TEST(Parallel, SameOutputWithAnyNumberOfJobs) {
    TempDir dir("jobs");
    for (int i = 0; i < 40; ++i) {
        dir.write("packs/m/armatures/f" + std::to_string(i) + ".json",
                  i % 3 ? kMixed : kWarningOnly);
    }
    const auto one = run_armlint({"check", "-j", "1", "."}, "", {}, dir.path().string());
    for (const char* jobs : {"2", "4", "16"}) {
        EXPECT_EQ(run_armlint({"check", "-j", jobs, "."}, "", {}, dir.path().string()).out, one.out)
            << jobs;
    }
    EXPECT_NE(one.out.find("26 errors, 66 warnings in 40 of 40 files"), std::string::npos)
        << one.out.substr(one.out.size() - 80);
}

TEST(RuleDocs, EveryRuleIsListedAndExplained) {
    const auto list = run_armlint({"rules"});
    EXPECT_EQ(list.exit_code, 0);
    for (const Rule& r : all_rules()) {
        EXPECT_NE(list.out.find(std::string(r.code) + "  " + std::string(r.name)),
                  std::string::npos)
            << r.code;
        const auto explained = run_armlint({"explain", std::string(r.code)});
        EXPECT_EQ(explained.exit_code, 0) << r.code;
        EXPECT_NE(explained.out.find(std::string(r.forge)), std::string::npos) << r.code;
        EXPECT_NE(explained.out.find("Bad:"), std::string::npos);
    }
    // By name, the same text (a few rules: each run is a process).
    for (RuleId id : {RuleId::not_json, RuleId::unknown_variable, RuleId::missing_model}) {
        const Rule& r = rule_info(id);
        EXPECT_EQ(run_armlint({"explain", std::string(r.name)}).out,
                  run_armlint({"explain", std::string(r.code)}).out);
    }
    EXPECT_EQ(run_armlint({"explain", "Z999"}).exit_code, 2);
}

}  // namespace
}  // namespace armlint
