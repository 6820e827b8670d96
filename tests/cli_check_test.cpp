// End-to-end tests of `armlint check` through the real binary: paths, stdin, formats, colour,
// exit statuses and golden outputs on samples/.
#include <gtest/gtest.h>
#include <rapidjson/document.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "support/checking.hpp"
#include "support/fixtures.hpp"
#include "support/process.hpp"

namespace armlint {
namespace {

namespace fs = std::filesystem;
using testing::read_file;
using testing::run_armlint;
using testing::source_dir;

std::vector<std::string> sample_files() {
    std::vector<std::string> files;
    for (const char* dir : {"samples/good", "samples/bad"}) {
        for (const std::string& f : testing::json_files_in(source_dir() + "/" + dir)) {
            files.push_back(fs::relative(f, source_dir()).string());
        }
    }
    return files;
}

void expect_golden(const std::string& name, const std::string& actual) {
    const std::string mismatch = testing::golden_mismatch(name, actual);
    EXPECT_TRUE(mismatch.empty()) << mismatch;
}

fs::path make_temp_dir(const std::string& name) {
    fs::path dir =
        fs::temp_directory_path() / ("armlint-test-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

void write(const fs::path& path, const std::string& text) {
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
}

const char* kGood = R"({"joints": {"lid": {"0": [1]}}, "clips": {"open": {"loop": false,
  "joint_clips": {"lid": [{"variable": "offset_y", "type": "uniform",
  "interpolation": "linear", "samples": [0, 0.5]}]}, "events": {}}}})";
constexpr const char* kBad = testing::kV401Armature;

TEST(CheckCli, GoldenTextOnSamples) {
    std::vector<std::string> args{"check", "--color", "never", "--severity", "info"};
    for (const std::string& f : sample_files())
        args.push_back(f);
    const auto run = run_armlint(args);
    EXPECT_EQ(run.exit_code, 1);
    expect_golden("check-samples.txt", run.out);
}

TEST(CheckCli, GoldenJsonOnSamples) {
    std::vector<std::string> args{"check", "--format", "json", "--severity", "info"};
    for (const std::string& f : sample_files())
        args.push_back(f);
    const auto run = run_armlint(args);
    EXPECT_EQ(run.exit_code, 1);
    expect_golden("check-samples.json", run.out);
}

TEST(CheckCli, JsonHasTheDocumentedShape) {
    const auto run = run_armlint({"check", "--format", "json", "-"}, kBad, {}, "");
    rapidjson::Document doc;
    ASSERT_FALSE(doc.Parse(run.out.c_str()).HasParseError()) << run.out;
    EXPECT_EQ(doc["version"].GetInt(), 1);
    const auto& file = doc["files"][0];
    EXPECT_STREQ(file["path"].GetString(), "<stdin>");
    const auto& d = file["diagnostics"][0];
    for (const char* key : {"code", "severity", "line", "column", "end_line", "end_column",
                            "pointer", "message", "help", "note"}) {
        EXPECT_TRUE(d.HasMember(key)) << key;
    }
    EXPECT_STREQ(d["code"].GetString(), "V401");
    EXPECT_STREQ(d["severity"].GetString(), "error");
    EXPECT_EQ(d["line"].GetInt(), 2);
    EXPECT_EQ(d["column"].GetInt(), 40);
    EXPECT_EQ(d["end_column"].GetInt(), 50);
    EXPECT_STREQ(d["pointer"].GetString(), "/clips/open/joint_clips/lid/0/variable");
    EXPECT_NE(std::string(d["help"].GetString()).find("offset_"), std::string::npos);
    const auto& summary = doc["summary"];
    EXPECT_EQ(summary["files"].GetInt(), 1);
    EXPECT_EQ(summary["errors"].GetInt(), 1);
    EXPECT_EQ(summary["warnings"].GetInt(), 0);
    EXPECT_EQ(summary["infos"].GetInt(), 0);
}

TEST(CheckCli, ExitStatuses) {
    EXPECT_EQ(run_armlint({"check", "-"}, kGood).exit_code, 0);
    EXPECT_EQ(run_armlint({"check", "-"}, kBad).exit_code, 1);
    EXPECT_EQ(run_armlint({"check", "--no-such-flag"}).exit_code, 2);
    EXPECT_EQ(run_armlint({"check", "--format", "yaml", "-"}, kGood).exit_code, 2);
    EXPECT_EQ(run_armlint({}).exit_code, 2);
    EXPECT_EQ(run_armlint({"--help"}).exit_code, 0);
}

TEST(CheckCli, UnreadablePathIsExitTwoButOthersAreStillChecked) {
    const fs::path dir = make_temp_dir("unreadable");
    write(dir / "bad.json", kBad);
    const auto run =
        run_armlint({"check", (dir / "missing.json").string(), (dir / "bad.json").string()});
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_NE(run.out.find("missing.json: error: cannot read the file"), std::string::npos);
    EXPECT_NE(run.out.find("error[V401]"), std::string::npos) << run.out;
    fs::remove_all(dir);
}

TEST(CheckCli, UnreadablePathsAreReportedInSortedOrderWithTheRest) {
    const fs::path dir = make_temp_dir("unreadable-order");
    write(dir / "a.json", kBad);
    write(dir / "c.json", kBad);
    const auto run = run_armlint(
        {"check", "--format", "concise", "-q", "c.json", "b.json", "a.json", "0-missing.json"}, "",
        {}, dir.string());
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_EQ(run.out,
              "0-missing.json: error: cannot read the file: No such file or directory\n"
              "a.json:2:40: error[V401]: unknown variable `offset_q`\n"
              "b.json: error: cannot read the file: No such file or directory\n"
              "c.json:2:40: error[V401]: unknown variable `offset_q`\n");
    fs::remove_all(dir);
}

TEST(CheckCli, StdinUsesTheGivenName) {
    const auto run = run_armlint({"check", "--stdin-filename", "lid.json", "-"}, kBad);
    EXPECT_EQ(run.out.rfind("lid.json:2:40: error[V401]: unknown variable `offset_q`", 0), 0u)
        << run.out;
}

TEST(CheckCli, TextHasCaretHelpNoteAndSummary) {
    const auto run = run_armlint({"check", "--color", "never", "-"}, kBad);
    EXPECT_NE(run.out.find("  | " + std::string(39, ' ') + "^^^^^^^^^^ unknown-variable"),
              std::string::npos)
        << run.out;
    EXPECT_NE(run.out.find("= help: did you mean `offset_"), std::string::npos);
    EXPECT_NE(run.out.find("= note: "), std::string::npos);
    EXPECT_NE(run.out.find("1 error, 0 warnings in 1 of 1 file\n"), std::string::npos);
    const auto quiet = run_armlint({"check", "--quiet", "--color", "never", "-"}, kBad);
    EXPECT_EQ(quiet.out.find("1 error, 0 warnings"), std::string::npos);
    EXPECT_NE(quiet.out.find("error[V401]"), std::string::npos);
}

TEST(CheckCli, ColourOnlyWhenAskedOrOnATerminal) {
    const std::string escape = "\x1b[";
    EXPECT_NE(run_armlint({"check", "--color", "always", "-"}, kBad).out.find(escape),
              std::string::npos);
    EXPECT_EQ(run_armlint({"check", "--color", "never", "-"}, kBad).out.find(escape),
              std::string::npos);
    // Standard output is a pipe here, so auto means no colour, with or without NO_COLOR.
    EXPECT_EQ(run_armlint({"check", "-"}, kBad, {"NO_COLOR"}).out.find(escape), std::string::npos);
    EXPECT_EQ(run_armlint({"check", "-"}, kBad, {"NO_COLOR=1"}).out.find(escape),
              std::string::npos);
}

TEST(CheckCli, DirectoryWalkChecksArmaturesFoldersInSortedOrder) {
    const fs::path dir = make_temp_dir("walk");
    write(dir / "assets/mod/armatures/block/b.json", kBad);
    write(dir / "assets/mod/armatures/a.json", kBad);
    write(dir / "assets/mod/models/block/b.json", kBad);  // a model: not an armature
    write(dir / "assets/mod/armatures/notes.txt", "not json");
    const auto run = run_armlint({"check", "--color", "never", "-q", "."}, "", {}, dir.string());
    EXPECT_EQ(run.exit_code, 1);
    const auto first = run.out.find("assets/mod/armatures/a.json:2:40");
    const auto second = run.out.find("assets/mod/armatures/block/b.json:2:40");
    EXPECT_NE(first, std::string::npos) << run.out;
    EXPECT_NE(second, std::string::npos) << run.out;
    EXPECT_LT(first, second);
    EXPECT_EQ(run.out.find("\nassets/mod/models/"), std::string::npos) << run.out;
    // No PATH means the current directory; an explicit file is checked wherever it is, as what
    // its path says it is: a model is read as a model, not linted as an armature, and it brings
    // the armature of its name, whose verdict depends on it (its elements).
    EXPECT_EQ(run_armlint({"check", "-q"}, "", {}, dir.string()).out, run.out);
    const auto model = run_armlint(
        {"check", "--format", "concise", "assets/mod/models/block/b.json"}, "", {}, dir.string());
    EXPECT_EQ(model.exit_code, 1) << model.out;
    EXPECT_EQ(model.out.find("models/block/b.json:"), std::string::npos) << model.out;
    EXPECT_NE(model.out.find("assets/mod/armatures/block/b.json:1:21: error[M602]"),
              std::string::npos)
        << model.out;
    EXPECT_EQ(model.out.find("armatures/a.json"), std::string::npos) << model.out;
    fs::remove_all(dir);
}

}  // namespace
}  // namespace armlint

namespace armlint {
namespace {

TEST(CheckCli, DirectoryArgumentsInAnyFormFindTheSameFiles) {
    const fs::path dir = make_temp_dir("forms");
    write(dir / "assets/mod/armatures/a.json", kBad);
    write(dir / "assets/mod/armatures/block/b.json", kBad);
    write(dir / "assets/mod/models/c.json", kBad);
    const auto count_errors = [&](const std::string& arg) {
        const auto run =
            run_armlint({"check", "-q", "--format", "concise", arg}, "", {}, dir.string());
        std::size_t n = 0;
        for (auto at = run.out.find("error[V401]"); at != std::string::npos;
             at = run.out.find("error[V401]", at + 1)) {
            ++n;
        }
        return n;
    };
    for (const char* arg : {".", "./", "assets", "assets/", "./assets/mod", "assets/mod/armatures",
                            "assets/mod/armatures/", "assets/mod/armatures/block"}) {
        const std::size_t expected = std::string(arg).ends_with("block") ? 1 : 2;
        EXPECT_EQ(count_errors(arg), expected) << arg;
    }
    EXPECT_EQ(count_errors(dir.string()), 2u);
    EXPECT_EQ(count_errors((dir / "assets/mod/models").string()), 0u);
    fs::remove_all(dir);
}

}  // namespace
}  // namespace armlint
