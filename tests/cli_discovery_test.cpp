// Which files a directory walk checks: what git ignores, hidden folders and build output are
// left out (each finding is reported once, not once per copy of the resources), and
// --no-ignore, --force-exclude and the configuration's globs change that as documented.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "support/fixtures.hpp"
#include "support/process.hpp"

namespace armlint {
namespace {

namespace fs = std::filesystem;
using testing::run_armlint;

constexpr const char* kBad = testing::kV401Armature;

void write(const fs::path& path, const std::string& text) {
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
}

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
        ++n;
    return n;
}

class Discovery : public ::testing::Test {
  protected:
    void SetUp() override {
        root_ = fs::temp_directory_path() /
                ("armlint-discovery-" + std::to_string(::getpid()) + "-" +
                 ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(root_);
        const std::string resources = "assets/mod/armatures/block/lid.json";
        // The mod's source, and the copies Gradle, Eclipse, IntelliJ and the dev game make.
        for (const char* copy : {"src/main/resources/", "build/resources/main/",
                                 "out/production/resources/", "bin/main/", ".gradle/caches/x/"}) {
            write(root_ / copy / resources, kBad);
        }
    }
    void TearDown() override { fs::remove_all(root_); }

    bool git_init() {
        const std::string command = "git init -q '" + root_.string() + "' >/dev/null 2>&1";
        return std::system(command.c_str()) == 0;
    }
    testing::ProcessResult check(std::vector<std::string> args,
                                 const std::vector<std::string>& env = {}) {
        args.insert(args.begin(), {"check", "--format", "concise", "--no-config"});
        return run_armlint(args, "", env, root_.string());
    }

    fs::path root_;
};

TEST_F(Discovery, BuildOutputIsSkippedWithoutAnyIgnoreFile) {
    const auto run = check({});
    EXPECT_EQ(run.exit_code, 1);
    EXPECT_EQ(count(run.out, "error[V401]"), 1u) << run.out;
    EXPECT_NE(run.out.find("src/main/resources/assets/mod/armatures/block/lid.json:2:"),
              std::string::npos)
        << run.out;
    const auto all = check({"--no-ignore"});
    EXPECT_EQ(count(all.out, "error[V401]"), 5u) << all.out;  // once per copy
}

TEST_F(Discovery, FoldersNamedLikeBuildOutputInsideAPackAreChecked) {
    write(root_ / "src/main/resources/assets/mod/armatures/out/door.json", kBad);
    write(root_ / "src/main/resources/assets/mod/armatures/.hidden/door.json", kBad);
    const auto run = check({});
    EXPECT_NE(run.out.find("armatures/out/door.json:2:"), std::string::npos) << run.out;
    EXPECT_EQ(run.out.find(".hidden"), std::string::npos) << run.out;
}

TEST_F(Discovery, GitIgnoreFilesAreHonouredAsGitDoes) {
    if (!git_init()) GTEST_SKIP() << "git is not installed";
    write(root_ / "generated/assets/mod/armatures/a.json", kBad);
    write(root_ / "excluded/assets/mod/armatures/a.json", kBad);
    write(root_ / "global/assets/mod/armatures/a.json", kBad);
    write(root_ / "src/main/resources/assets/mod/armatures/block/scratch.json", kBad);
    write(root_ / ".gitignore", "generated/\n");
    write(root_ / "src/main/resources/.gitignore", "scratch.json\n");
    write(root_ / ".git/info/exclude", "excluded\n");
    const fs::path home = root_ / "home";
    write(home / ".gitconfig", "[core]\n\texcludesFile = " + (home / "ignore").string() + "\n");
    write(home / "ignore", "global/\n");
    const auto run = check({}, {"HOME=" + home.string(), "XDG_CONFIG_HOME"});
    EXPECT_EQ(count(run.out, "error[V401]"), 1u) << run.out;
    const auto all = check({"--no-ignore"}, {"HOME=" + home.string()});
    EXPECT_EQ(count(all.out, "error[V401]"), 9u) << all.out;
}

TEST_F(Discovery, ExplicitFilesAreCheckedUnlessForceExclude) {
    const std::string copy = "build/resources/main/assets/mod/armatures/block/lid.json";
    const auto run = check({copy});
    EXPECT_EQ(run.exit_code, 1);
    EXPECT_EQ(count(run.out, "error[V401]"), 1u);
    const auto forced = check({"--force-exclude", copy});
    EXPECT_EQ(forced.exit_code, 0);
    EXPECT_EQ(count(forced.out, "error[V401]"), 0u) << forced.out;
}

TEST_F(Discovery, ConfigExcludeNamesAFolderAtAnyDepth) {
    write(root_ / "armlint.toml", "exclude = [\"build\", \"out/\"]\n");
    const auto run =
        run_armlint({"check", "--format", "concise", "--no-ignore"}, "", {}, root_.string());
    EXPECT_EQ(count(run.out, "error[V401]"), 3u) << run.out;  // src, bin and .gradle remain
    EXPECT_EQ(run.out.find("build/"), std::string::npos) << run.out;
    EXPECT_EQ(run.out.find("out/"), std::string::npos) << run.out;
    const std::string copy = "build/resources/main/assets/mod/armatures/block/lid.json";
    const auto forced =
        run_armlint({"check", "--format", "concise", "--force-exclude", "--no-ignore", copy}, "",
                    {}, root_.string());
    EXPECT_EQ(count(forced.out, "error[V401]"), 0u) << forced.out;
}

TEST_F(Discovery, DanglingSymlinksAreReportedNotSkipped) {
    const fs::path link = root_ / "src/main/resources/assets/mod/armatures/block/gone.json";
    fs::create_symlink(root_ / "nowhere.json", link);
    const auto walked = check({"src"});
    EXPECT_EQ(walked.exit_code, 2);
    EXPECT_NE(walked.out.find("gone.json: error: cannot read the file: dangling symbolic link"),
              std::string::npos)
        << walked.out;
    const auto named = check({link.string()});
    EXPECT_EQ(named.exit_code, 2);
    EXPECT_NE(named.out.find("dangling symbolic link"), std::string::npos) << named.out;
}

}  // namespace
}  // namespace armlint
