// Which configuration a run reads and what it resolves to: --show-settings, the search from the
// checked paths' folder upwards (not from the current directory), one file per folder, and
// config errors at paths relative to the current directory.
#include <gtest/gtest.h>

#include "support/fixtures.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace armlint {
namespace {

using testing::run_armlint;

constexpr const char* kWarning = testing::kC301Armature;

TEST(ShowSettings, PrintsTheFileAndTheResolvedSettingsWithoutChecking) {
    testing::TempDir dir("show-settings");
    dir.write(
        "armlint.toml",
        "fail-on = \"warning\"\nmax-warnings = 3\n[rules]\nC301 = \"off\"\nJ210 = \"error\"\n");
    dir.write("assets/m/armatures/a.json", "not json");
    const auto run =
        run_armlint({"check", "--show-settings", "--severity", "info", "--format", "sarif=x.sarif"},
                    "", {}, dir.str());
    EXPECT_EQ(run.exit_code, 0) << run.err;  // the broken file was not checked
    EXPECT_EQ(run.out.rfind("# configuration file: armlint.toml\n", 0), 0u) << run.out;
    for (const char* line :
         {"paths = [\".\"]\n", "format = [\"sarif=x.sarif\"]\n", "severity = \"info\"\n",
          "fail-on = \"warning\"\n", "max-warnings = 3\n", "C301 = \"off\"", "J210 = \"error\"",
          "V401 = \"error\"", "K102 = \"warning\""}) {
        EXPECT_NE(run.out.find(line), std::string::npos) << line << "\n" << run.out;
    }
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "x.sarif"));
}

// The setting on `line` and the origin comment just above it.
std::string origin_of(const std::string& out, const std::string& line) {
    const auto at = out.find("\n" + line);
    if (at == std::string::npos) return "(no line " + line + ")";
    const auto start = out.rfind('\n', at - 1) + 1;
    return out.substr(start, at - start);
}

TEST(ShowSettings, PrintsEverySettingAndWhereItCameFrom) {
    testing::TempDir dir("show-origins");
    dir.write("armlint.toml",
              "select = [\"V\", \"C\"]\nforge = \"1.11.2\"\nexclude = [\"**/gen/**\"]\n"
              "[rules]\nC303 = \"off\"\nV402 = \"warning\"\n"
              "[per-file-ignores]\n\"legacy/**\" = [\"C301\"]\n");
    dir.write("vanilla/.keep", "");
    const auto run = run_armlint({"check", "--show-settings", "--ignore", "V401", "--assets",
                                  "vanilla", "--max-depth", "50", "--jobs", "2"},
                                 "", {}, dir.str());
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const std::string file = "# from: the configuration file armlint.toml";
    const std::string fallback = "# from: the default";
    const std::vector<std::pair<std::string, std::string>> expected = {
        {"paths = [\".\"]\n", fallback},
        {"format = [\"text\"]\n", fallback},
        {"severity = \"warning\"\n", fallback},
        {"fail-on = \"error\"\n", fallback},
        {"# max-warnings is not set\n", fallback},
        {"exclude = [\"**/gen/**\"]\n", file},
        {"jobs = 2\n", "# from: the command line (--jobs)"},
        {"select = [\"V\", \"C\"]\n", file},
        {"ignore = [\"V401\"]\n", "# from: the command line (--ignore)"},
        {"forge = \"1.11.2\"\n", file},
        {"assets = [\"vanilla\"]\n", "# from: the command line (--assets)"},
        {"max-depth = 50\n", "# from: the command line (--max-depth)"},
        {"max-file-size = 67108864", fallback},
        {"[per-file-ignores]\n\"legacy/**\" = [\"C301\"]\n", file},
    };
    for (const auto& [line, origin] : expected)
        EXPECT_EQ(origin_of(run.out, line), origin) << line << "\n" << run.out;
    // Each rule says what set it, and nothing when it has its default.
    for (const char* rule : {"V401 = \"off\"      # unknown-variable (--ignore)\n",
                             "C303 = \"off\"      # ", "V402 = \"warning\"  # "}) {
        EXPECT_NE(run.out.find(rule), std::string::npos) << rule << "\n" << run.out;
    }
    EXPECT_NE(run.out.find("([rules] in armlint.toml)\n"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("(not in `select` in armlint.toml)\n"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("C301 = \"warning\"  # missing-loop\n"), std::string::npos) << run.out;
    // The command line wins over the file, and says so.
    const auto given =
        run_armlint({"check", "--show-settings", "--select", "K", "--forge", "1.12.2", "sub"}, "",
                    {}, dir.str());
    EXPECT_EQ(origin_of(given.out, "select = [\"K\"]\n"), "# from: the command line (--select)")
        << given.out;
    EXPECT_EQ(origin_of(given.out, "forge = \"1.12.2\"\n"), "# from: the command line (--forge)");
    EXPECT_EQ(origin_of(given.out, "paths = [\"sub\"]\n"), "# from: the command line");
    EXPECT_NE(given.out.find("(not in --select)\n"), std::string::npos) << given.out;
}

TEST(ShowSettings, SaysWhenNoFileIsUsed) {
    testing::TempDir dir("show-none");
    const auto none = run_armlint({"check", "--show-settings"}, "", {}, dir.str());
    EXPECT_EQ(none.exit_code, 0);
    EXPECT_EQ(none.out.rfind("# configuration file: none (no armlint.toml or .armlint.toml in ", 0),
              0u)
        << none.out;
    dir.write("armlint.toml", "select = [\"V\"]\n");
    const auto off = run_armlint({"check", "--show-settings", "--no-config"}, "", {}, dir.str());
    EXPECT_EQ(off.out.rfind("# configuration file: none (--no-config)\n", 0), 0u) << off.out;
    EXPECT_NE(off.out.find("C301 = \"warning\""), std::string::npos);
}

TEST(ConfigSearch, StartsFromTheCheckedPathNotTheCurrentDirectory) {
    testing::TempDir dir("search-path");
    dir.write("mod/armlint.toml", "fail-on = \"warning\"\n");
    dir.write("mod/assets/m/armatures/a.json", kWarning);
    dir.write("elsewhere/.keep", "");
    const std::string cwd = (dir.path() / "elsewhere").string();
    const auto run = run_armlint({"check", "-q", (dir.path() / "mod").string()}, "", {}, cwd);
    EXPECT_EQ(run.exit_code, 1) << run.err;  // the mod's fail-on = "warning"
    const auto settings =
        run_armlint({"check", "--show-settings", (dir.path() / "mod").string()}, "", {}, cwd);
    EXPECT_NE(settings.out.find("# configuration file: ../mod/armlint.toml\n"), std::string::npos)
        << settings.out;
    // A file: its folder and upwards.
    const auto file = run_armlint(
        {"check", "-q", (dir.path() / "mod/assets/m/armatures/a.json").string()}, "", {}, cwd);
    EXPECT_EQ(file.exit_code, 1);
}

TEST(ConfigSearch, SeveralPathsUseTheConfigurationOfTheirCommonFolder) {
    testing::TempDir dir("search-common");
    dir.write("mod/armlint.toml", "fail-on = \"warning\"\n");
    dir.write("mod/a/armlint.toml", "fail-on = \"error\"\n");
    dir.write("mod/a/x.json", kWarning);
    dir.write("mod/b/y.json", kWarning);
    const auto alone = run_armlint({"check", "-q", "mod/a/x.json"}, "", {}, dir.str());
    EXPECT_EQ(alone.exit_code, 0);  // mod/a/armlint.toml
    const auto both =
        run_armlint({"check", "-q", "mod/a/x.json", "mod/b/y.json"}, "", {}, dir.str());
    EXPECT_EQ(both.exit_code, 1);  // mod/armlint.toml, the common folder's
    const auto shown = run_armlint({"check", "--show-settings", "mod/a/x.json", "mod/b/y.json"}, "",
                                   {}, dir.str());
    EXPECT_NE(shown.out.find("# configuration file: mod/armlint.toml\n"), std::string::npos)
        << shown.out;
    // Standard input: the folder of --stdin-filename.
    const auto stdin_run = run_armlint({"check", "-q", "--stdin-filename", "mod/a/z.json", "-"},
                                       kWarning, {}, dir.str());
    EXPECT_EQ(stdin_run.exit_code, 0) << stdin_run.err;
}

TEST(ConfigSearch, TwoFilesInOneFolderAreAnErrorNamingBoth) {
    testing::TempDir dir("search-both");
    dir.write("armlint.toml", "");
    dir.write(".armlint.toml", "");
    const auto run = run_armlint({"check", "-"}, kWarning, {}, dir.str());
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_EQ(run.err,
              "armlint: both armlint.toml and .armlint.toml exist; armlint reads one "
              "configuration per folder, so keep one\n");
    EXPECT_TRUE(run.out.empty());
}

TEST(ConfigErrors, PathsAreRelativeToTheCurrentDirectoryWithoutDotSegments) {
    testing::TempDir dir("config-paths");
    dir.write("armlint.toml", "selct = []\n");
    dir.write("sub/assets/m/armatures/a.json", kWarning);
    const auto below = run_armlint({"check", "."}, "", {}, (dir.path() / "sub").string());
    EXPECT_EQ(below.exit_code, 2);
    EXPECT_EQ(below.err.rfind("../armlint.toml:1:1: error: unknown key `selct`", 0), 0u)
        << below.err;
    const auto here = run_armlint({"check", "./sub"}, "", {}, dir.str());
    EXPECT_EQ(here.err.rfind("armlint.toml:1:1: error:", 0), 0u) << here.err;
    const auto given =
        run_armlint({"check", "--config", "./sub/../armlint.toml", "-"}, kWarning, {}, dir.str());
    EXPECT_EQ(given.err.rfind("armlint.toml:1:1: error:", 0), 0u) << given.err;
    EXPECT_EQ(given.err.find("/./"), std::string::npos);
}

TEST(ConfigErrors, AreReportedInFileOrder) {
    testing::TempDir dir("config-order");
    // toml++ keeps keys sorted by name: fail-on, max-warnings, rules, severity, zzz.
    dir.write("armlint.toml",
              "zzz = 1\nseverity = \"loud\"\nmax-warnings = -1\nfail-on = \"never\"\n"
              "[rules]\nV401 = \"loud\"\nC301 = \"loud\"\n");
    const auto run = run_armlint({"check", "-"}, kWarning, {}, dir.str());
    EXPECT_EQ(run.exit_code, 2);
    std::vector<int> lines;
    for (std::size_t at = run.err.find("armlint.toml:"); at != std::string::npos;
         at = run.err.find("armlint.toml:", at + 1)) {
        lines.push_back(std::stoi(run.err.substr(at + 13)));
    }
    EXPECT_EQ(lines, (std::vector<int>{1, 2, 3, 4, 6, 7})) << run.err;
}

}  // namespace
}  // namespace armlint
