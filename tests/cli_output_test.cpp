// Where reports go and how they look: several --format targets in one run (written atomically),
// colour from the environment, SARIF and GitHub paths from the repository root, and the
// "no files found" warning.
#include <gtest/gtest.h>
#include <rapidjson/document.h>
#include <sys/stat.h>

#include "support/checking.hpp"
#include "support/fixtures.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace armlint {
namespace {

namespace fs = std::filesystem;
using testing::run_armlint;

constexpr const char* kBad = testing::kV401LoopingArmature;

TEST(SeveralFormats, TextOnStandardOutputAndSarifToAFile) {
    testing::TempDir dir("formats");
    dir.write("packs/m/armatures/a.json", kBad);
    const auto run = run_armlint({"check", "--format", "text", "--format", "sarif=armlint.sarif",
                                  "--format", "json=out/report.json"},
                                 "", {}, dir.str());
    EXPECT_EQ(run.exit_code, 2);  // out/ does not exist: that report cannot be written
    EXPECT_NE(run.err.find("armlint: cannot write out/report.json: No such file or directory"),
              std::string::npos)
        << run.err;
    fs::create_directories(dir.path() / "out");
    const auto ok = run_armlint({"check", "--format", "text", "--format", "sarif=armlint.sarif",
                                 "--format", "json=out/report.json"},
                                "", {}, dir.str());
    EXPECT_EQ(ok.exit_code, 1);
    EXPECT_NE(ok.out.find("error[V401]"), std::string::npos);
    EXPECT_EQ(ok.out.find("\"version\""), std::string::npos);  // only the text on stdout
    const std::string sarif = testing::read_file((dir.path() / "armlint.sarif").string());
    EXPECT_NE(sarif.find("\"ruleId\": \"V401\""), std::string::npos);
    const std::string json = testing::read_file((dir.path() / "out/report.json").string());
    rapidjson::Document doc;
    ASSERT_FALSE(doc.Parse(json.c_str()).HasParseError());
    EXPECT_EQ(doc["summary"]["errors"].GetUint(), 1u);
}

TEST(SeveralFormats, OnlyFilesMeansNothingOnStandardOutput) {
    testing::TempDir dir("formats-files");
    dir.write("a.json", kBad);
    const auto run = run_armlint({"check", "--format", "junit=a.xml", "a.json"}, "", {}, dir.str());
    EXPECT_EQ(run.exit_code, 1);
    EXPECT_EQ(run.out, "");
    EXPECT_EQ(run.err, "armlint: exit 1: 1 error\n");
    EXPECT_NE(testing::read_file((dir.path() / "a.xml").string()).find("<failure type=\"V401\""),
              std::string::npos);
}

TEST(SeveralFormats, MistakesAreUsageErrors) {
    const auto two = run_armlint({"check", "--format", "text", "--format", "json", "-"}, kBad);
    EXPECT_EQ(two.exit_code, 2);
    EXPECT_NE(two.err.find("--format text and --format json both go to standard output"),
              std::string::npos)
        << two.err;
    const auto same =
        run_armlint({"check", "--format", "json=a.out", "--format", "sarif=./a.out", "-"}, kBad);
    EXPECT_EQ(same.exit_code, 2);
    const auto unknown = run_armlint({"check", "--format", "sarf=x", "-"}, kBad);
    EXPECT_EQ(unknown.exit_code, 2);
    EXPECT_NE(unknown.err.find("unknown format `sarf`; did you mean `sarif`?"), std::string::npos)
        << unknown.err;
    EXPECT_EQ(run_armlint({"check", "--format", "json=", "-"}, kBad).exit_code, 2);
}

TEST(SeveralFormats, AFileIsReplacedWholeWithTheUsualModeAndNoTemporaryLeft) {
    testing::TempDir dir("formats-atomic");
    dir.write("a.json", kBad);
    dir.write("report.json", "old report");
    const auto run = run_armlint({"check", "--format", "json=report.json", "a.json"}, "",
                                 {"PATH=/usr/bin:/bin"}, dir.str());
    EXPECT_EQ(run.exit_code, 1);
    const std::string report = testing::read_file((dir.path() / "report.json").string());
    EXPECT_EQ(report.rfind("{\n  \"version\": 1,", 0), 0u) << report;
    std::size_t entries = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path()))
        ++entries;
    EXPECT_EQ(entries, 2u);  // a.json and report.json: the temporary file was renamed
    struct stat info {};
    ASSERT_EQ(::stat((dir.path() / "report.json").c_str(), &info), 0);
    const mode_t mask = ::umask(0);
    ::umask(mask);
    EXPECT_EQ(info.st_mode & 0777, 0666 & ~mask);  // as a plain `>` redirect would make it
}

TEST(Colour, EnvironmentVariablesForAutoAndFlagsWin) {
    const std::string escape = "\x1b[";
    auto coloured = [&](const std::vector<std::string>& env,
                        const std::vector<std::string>& flags = {}) {
        std::vector<std::string> args = {"check", "--format", "concise"};
        args.insert(args.end(), flags.begin(), flags.end());
        args.push_back("-");
        return run_armlint(args, kBad, env).out.find(escape) != std::string::npos;
    };
    const std::vector<std::string> clean = {"NO_COLOR", "FORCE_COLOR", "CLICOLOR_FORCE",
                                            "TERM=xterm"};
    auto env = [&](std::vector<std::string> extra) {
        extra.insert(extra.begin(), clean.begin(), clean.end());
        return extra;
    };
    EXPECT_FALSE(coloured(env({})));  // a pipe
    EXPECT_TRUE(coloured(env({"FORCE_COLOR=1"})));
    EXPECT_TRUE(coloured(env({"CLICOLOR_FORCE=1"})));
    EXPECT_FALSE(coloured(env({"FORCE_COLOR=0"})));
    EXPECT_TRUE(coloured(env({"FORCE_COLOR=1", "NO_COLOR=1"})));  // forcing beats NO_COLOR
    EXPECT_FALSE(coloured(env({"FORCE_COLOR=1"}), {"--color", "never"}));
    EXPECT_TRUE(coloured(env({"NO_COLOR=1"}), {"--color", "always"}));
    // The text format too, with the concise one's colours.
    const auto text = run_armlint({"check", "-"}, kBad, env({"FORCE_COLOR=1"}));
    EXPECT_NE(text.out.find("\x1b[1;31merror[V401]"), std::string::npos) << text.out;
    const auto concise =
        run_armlint({"check", "--format", "concise", "-"}, kBad, env({"FORCE_COLOR=1"}));
    EXPECT_NE(concise.out.find("\x1b[1m<stdin>:2:40:\x1b[0m \x1b[1;31merror[V401]\x1b[0m"),
              std::string::npos)
        << concise.out;
    // Reports written to files are never coloured.
    testing::TempDir dir("colour-file");
    run_armlint({"check", "--format", "concise=out.txt", "-"}, kBad, env({"FORCE_COLOR=1"}),
                dir.str());
    EXPECT_EQ(testing::read_file((dir.path() / "out.txt").string()).find(escape),
              std::string::npos);
}

TEST(Colour, NeverForADumbTerminal) {
    // TERM=dumb only matters for a terminal; through `script` the output is one.
    if (std::system("command -v script >/dev/null 2>&1") != 0) GTEST_SKIP() << "no script(1)";
    testing::TempDir dir("colour-tty");
    dir.write("a.json", kBad);
    auto through_terminal = [&](const std::string& term) {
        const std::string command = "cd '" + dir.str() + "' && env -u NO_COLOR -u FORCE_COLOR " +
                                    "-u CLICOLOR_FORCE TERM=" + term + " script -qec '" +
                                    ARMLINT_BINARY +
                                    " check --format concise a.json' /dev/null > out";
        EXPECT_EQ(std::system(command.c_str()) >> 8, 1);
        return testing::read_file((dir.path() / "out").string());
    };
    EXPECT_NE(through_terminal("xterm").find("\x1b["), std::string::npos);
    EXPECT_EQ(through_terminal("dumb").find("\x1b["), std::string::npos);
}

TEST(RepositoryPaths, SarifAndGithubAreRelativeToTheRepositoryRoot) {
    testing::TempDir dir("repo-paths");
    fs::create_directories(dir.path() / ".git");
    dir.write("packs/m/armatures/a.json", kBad);
    dir.write("tools/.keep", "");
    const std::string cwd = (dir.path() / "tools").string();
    const std::string file = "../packs/m/armatures/a.json";
    const auto sarif = run_armlint({"check", "--format", "sarif", file}, "", {}, cwd);
    rapidjson::Document doc;
    ASSERT_FALSE(doc.Parse(sarif.out.c_str()).HasParseError());
    const auto& run = doc["runs"][0];
    EXPECT_EQ(std::string(run["originalUriBaseIds"]["%SRCROOT%"]["uri"].GetString()),
              "file://" + fs::canonical(dir.path()).string() + "/");
    const auto& artifact =
        run["results"][0]["locations"][0]["physicalLocation"]["artifactLocation"];
    EXPECT_STREQ(artifact["uri"].GetString(), "packs/m/armatures/a.json");
    EXPECT_STREQ(artifact["uriBaseId"].GetString(), "%SRCROOT%");
    const auto github = run_armlint({"check", "--format", "github", file}, "", {}, cwd);
    EXPECT_EQ(github.out.rfind("::error file=packs/m/armatures/a.json,line=2,col=40,", 0), 0u)
        << github.out;
    // The text format keeps the path as the user wrote it.
    EXPECT_NE(run_armlint({"check", file}, "", {}, cwd).out.find(file + ":2:40:"),
              std::string::npos);
}

TEST(RepositoryPaths, OutsideARepositoryPathsStayRelativeToTheCurrentDirectory) {
    testing::TempDir dir("no-repo");
    dir.write("a.json", kBad);
    const auto sarif = run_armlint({"check", "--format", "sarif", "a.json"}, "", {}, dir.str());
    rapidjson::Document doc;
    ASSERT_FALSE(doc.Parse(sarif.out.c_str()).HasParseError());
    const auto& run = doc["runs"][0];
    EXPECT_FALSE(run.HasMember("originalUriBaseIds"));
    const auto& artifact =
        run["results"][0]["locations"][0]["physicalLocation"]["artifactLocation"];
    EXPECT_STREQ(artifact["uri"].GetString(), "a.json");
    EXPECT_FALSE(artifact.HasMember("uriBaseId"));
    const auto github = run_armlint({"check", "--format", "github", "a.json"}, "", {}, dir.str());
    EXPECT_EQ(github.out.rfind("::error file=a.json,", 0), 0u) << github.out;
}

TEST(NoFilesFound, SaysSoOnStandardErrorAndExitsZero) {
    testing::TempDir dir("no-files");
    dir.write("assets/m/models/block/a.json", kBad);
    const auto run = run_armlint({"check", "assets/m/models"}, "", {}, dir.str());
    EXPECT_EQ(run.exit_code, 0);
    EXPECT_EQ(
        run.err.rfind("armlint: warning: no armature or ASM files found under assets/m/models", 0),
        0u)
        << run.err;
    // It says where a walk looks: armatures/ and asms/, and how models are checked.
    for (const char* folder : {"`armatures`", "`asms`", "`models`"})
        EXPECT_NE(run.err.find(folder), std::string::npos) << folder << "\n" << run.err;
    EXPECT_NE(run.out.find("0 errors, 0 warnings in 0 of 0 files"), std::string::npos);
    const auto found = run_armlint({"check", "assets/m/models/block/a.json"}, "", {}, dir.str());
    EXPECT_EQ(found.err.find("no armature or ASM files"), std::string::npos);
    EXPECT_EQ(run_armlint({"check", "-"}, "{}").err.find("no armature or ASM files"),
              std::string::npos);
}

}  // namespace
}  // namespace armlint
