// End-to-end tests of `armlint check --fix`, `--diff` and `--unsafe-fixes` through the real
// binary: every fixable rule's bad sample, what Forge does before and after (armlint sample),
// and the write itself (atomic, mode and line endings kept, archives and standard input).
#include <gtest/gtest.h>
#include <rapidjson/document.h>
#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "armlint/rules.hpp"
#include "support/checking.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace armlint {
namespace {

namespace fs = std::filesystem;
using testing::read_file;
using testing::run_armlint;
using testing::source_dir;
using testing::TempDir;

std::vector<const Rule*> fixable_rules() {
    std::vector<const Rule*> out;
    for (const Rule& r : all_rules()) {
        if (r.fix_kind != FixKind::none) out.push_back(&r);
    }
    return out;
}

std::string bad_sample(const Rule& rule) {
    return source_dir() + "/samples/bad/" + std::string(rule.name) + ".json";
}

std::vector<std::string> fix_args(const Rule& rule, std::vector<std::string> args) {
    if (rule.fix_kind == FixKind::unsafe) args.push_back("--unsafe-fixes");
    return args;
}

// How many diagnostics of `code` `armlint check` finds in `path` (every severity shown).
std::size_t findings_of(const std::string& path, std::string_view code) {
    const auto run = run_armlint({"check", "--no-config", "--severity", "info", "--select",
                                  std::string(code), "--format", "json", path});
    rapidjson::Document doc;
    doc.Parse(run.out.c_str());
    if (doc.HasParseError()) return SIZE_MAX;
    std::size_t n = 0;
    for (const auto& file : doc["files"].GetArray()) {
        for (const auto& d : file["diagnostics"].GetArray()) {
            if (d["code"].GetString() == code) ++n;
        }
    }
    return n;
}

// Runs a shell command in `dir`; its exit status.
int shell_in(const fs::path& dir, const std::string& command) {
    return std::system(("cd '" + dir.string() + "' && " + command).c_str());
}

class FixableRule : public ::testing::TestWithParam<const Rule*> {};

TEST_P(FixableRule, FixesItsBadSampleAsTheGoldenFileSays) {
    const Rule& rule = *GetParam();
    ASSERT_TRUE(fs::exists(bad_sample(rule))) << bad_sample(rule);
    const std::string original = read_file(bad_sample(rule));
    ASSERT_GT(findings_of(bad_sample(rule), rule.code), 0u);
    TempDir dir("fix-" + std::string(rule.name));
    const std::string file = dir.write("armatures/sample.json", original);
    const auto run = run_armlint(fix_args(rule, {"check", "--no-config", "--fix", file}));
    EXPECT_NE(run.exit_code, 2) << run.err;
    EXPECT_NE(run.out.find("fixed: "), std::string::npos) << run.out;
    const std::string fixed = read_file(file);
    EXPECT_NE(fixed, original);
    const std::string mismatch =
        testing::golden_mismatch("fix/" + std::string(rule.name) + ".json", fixed);
    EXPECT_TRUE(mismatch.empty()) << mismatch;
    EXPECT_EQ(findings_of(file, rule.code), 0u) << fixed;
}

TEST_P(FixableRule, FixingTwiceChangesNothingMore) {
    const Rule& rule = *GetParam();
    TempDir dir("fix-twice-" + std::string(rule.name));
    const std::string file = dir.write("armatures/sample.json", read_file(bad_sample(rule)));
    run_armlint(fix_args(rule, {"check", "--no-config", "--fix", file}));
    const std::string once = read_file(file);
    const auto again = run_armlint(fix_args(rule, {"check", "--no-config", "--fix", file}));
    EXPECT_EQ(read_file(file), once);
    EXPECT_NE(again.out.find("fixed: 0"), std::string::npos) << again.out;
}

TEST_P(FixableRule, TheDiffAppliedByPatchGivesWhatFixWrites) {
    const Rule& rule = *GetParam();
    const std::string original = read_file(bad_sample(rule));
    TempDir fixed_dir("fix-by-fix-" + std::string(rule.name));
    const std::string fixed_file = fixed_dir.write("armatures/sample.json", original);
    run_armlint(fix_args(rule, {"check", "--no-config", "--fix", fixed_file}));

    TempDir dir("fix-by-patch-" + std::string(rule.name));
    const std::string file = dir.write("armatures/sample.json", original);
    const auto diff =
        run_armlint(fix_args(rule, {"check", "--no-config", "--diff", "armatures/sample.json"}), "",
                    {}, dir.str());
    EXPECT_EQ(diff.exit_code, 1) << diff.err;
    EXPECT_EQ(read_file(file), original) << "--diff changed the file";
    ASSERT_TRUE(diff.out.starts_with("--- armatures/sample.json\n")) << diff.out;
    dir.write("fix.patch", diff.out);
    ASSERT_EQ(shell_in(dir.path(), "git apply -p0 --check fix.patch"), 0) << diff.out;
    ASSERT_EQ(shell_in(dir.path(), "patch -s -p0 < fix.patch"), 0) << diff.out;
    EXPECT_EQ(read_file(file), read_file(fixed_file));
}

INSTANTIATE_TEST_SUITE_P(Rules, FixableRule, ::testing::ValuesIn(fixable_rules()),
                         [](const auto& info) {
                             std::string name(info.param->name);
                             std::replace(name.begin(), name.end(), '-', '_');
                             return name;
                         });

// Polls across every part of a cycle, and one through its wrap.
const char* kPolls = "0:0.3,0.3:0.6,0.6:0.9,0.9:0.2";

// Every armature of samples/ that `armlint sample` evaluates: the safe fixes leave what Forge
// does (every clip's samples, matrices and events) byte for byte the same.
TEST(Fix, SafeFixesLeaveEverySampledClipAsItWas) {
    std::vector<std::string> files;
    for (const char* folder : {"samples/good", "samples/bad"}) {
        for (const std::string& f : testing::json_files_in(source_dir() + "/" + folder))
            files.push_back(f);
    }
    for (const auto& entry : fs::recursive_directory_iterator(source_dir() + "/samples/pack")) {
        const std::string p = entry.path().string();
        if (p.ends_with(".json") && p.find("/armatures/") != std::string::npos) files.push_back(p);
    }
    std::size_t compared = 0, changed = 0;
    for (const std::string& f : files) {
        TempDir dir("fix-sample");
        const std::string copy = dir.write("armatures/clip.json", read_file(f));
        // A file the fixes leave byte for byte as it was samples the same by definition: only
        // the others are sampled (under the sanitizers each run of armlint takes a while).
        if (run_armlint({"check", "--no-config", "--diff", copy}).out.empty()) continue;
        // The table as people see it, and every float and event poll in JSON.
        const std::vector<std::string> table = {"sample", copy, "--matrix", "--elements"};
        const std::vector<std::string> json = {"sample",   copy,         "--format", "json",
                                               "--matrix", "--elements", "--steps",  "16",
                                               "--poll",   kPolls};
        const auto before = run_armlint(table);
        if (before.exit_code != 0) continue;
        const auto before_json = run_armlint(json);
        ++compared;
        run_armlint({"check", "--no-config", "--fix", copy});
        if (read_file(copy) != read_file(f)) ++changed;
        const auto after = run_armlint(table);
        EXPECT_EQ(after.exit_code, 0) << f;
        EXPECT_EQ(after.out, before.out) << f << " now reads\n" << read_file(copy);
        EXPECT_EQ(run_armlint(json).out, before_json.out) << f;
    }
    EXPECT_GT(compared, 5u);
    EXPECT_EQ(changed, compared);  // every file compared is one the fixes really changed
}

const char* kFixable = "{\"joints\": {\"lid\": {\"0\": [\"1.0\"]}}, \"clips\": {}}\n";
const char* kFixed = "{\"joints\": {\"lid\": {\"0\": [1.0]}}, \"clips\": {}}\n";

// The text and concise summaries say how many of the diagnostics shown --fix would fix, and how
// many more need --unsafe-fixes; not in a run that fixes or shows the diff, nor under -q.
TEST(Fix, TheSummarySaysWhatIsFixable) {
    TempDir dir("fix-hint");
    // K108 (quoted number, safe), C301 (no loop, safe), K102 `Loop` (rename, unsafe).
    const std::string file = dir.write(
        "armatures/a.json",
        "{\"joints\": {\"lid\": {\"0\": [\"1.0\"]}}, \"clips\": {\"open\": {\"Loop\": true, "
        "\"joint_clips\": {}, \"events\": {}}}}\n");
    for (const char* format : {"text", "concise"}) {
        const auto run = run_armlint({"check", "--no-config", "--format", format, file});
        EXPECT_NE(run.out.find("in 1 of 1 file\nfixable: 2 with --fix, 1 more with --fix "
                               "--unsafe-fixes\n"),
                  std::string::npos)
            << run.out;
    }
    const auto unsafe_only =
        run_armlint({"check", "--no-config", "--format", "concise", "--select", "K102", file});
    EXPECT_NE(unsafe_only.out.find("\nfixable: 1 with --fix --unsafe-fixes\n"), std::string::npos)
        << unsafe_only.out;
    const auto diff = run_armlint({"check", "--no-config", "--diff", file});
    EXPECT_EQ(diff.out.find("fixable:"), std::string::npos) << diff.out;
    EXPECT_EQ(diff.err.find("fixable:"), std::string::npos) << diff.err;
    const auto quiet = run_armlint({"check", "--no-config", "-q", file});
    EXPECT_EQ(quiet.out.find("fixable:"), std::string::npos) << quiet.out;
    const auto clean = run_armlint({"check", "--no-config", "samples/good/door.json"});
    EXPECT_EQ(clean.out.find("fixable:"), std::string::npos) << clean.out;
}

TEST(Fix, AFailedRenameLeavesTheOriginalIntact) {
    TempDir dir("fix-rename");
    const std::string file = dir.write("armatures/a.json", kFixable);
    const auto run =
        run_armlint({"check", "--no-config", "--fix", file}, "", {"ARMLINT_TEST_FAIL_RENAME=1"});
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_NE(run.err.find("the file is unchanged"), std::string::npos) << run.err;
    EXPECT_EQ(read_file(file), kFixable);
    std::size_t entries = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path() / "armatures"))
        ++entries;
    EXPECT_EQ(entries, 1u) << "the temporary file was left behind";
}

// --fix fixes each file as it checks it, in one run: the report is of the fixed text, and a
// file that could not be written is reported as it is (its fixable finding still shown).
TEST(Fix, OneRunReportsTheFixedTextAndAnUnwrittenFileAsItIs) {
    TempDir dir("fix-one-run");
    const std::string file = dir.write("armatures/a.json", kFixable);
    const auto fixed = run_armlint({"check", "--no-config", "--fix", "--format", "concise", file});
    EXPECT_EQ(read_file(file), kFixed);
    EXPECT_EQ(fixed.out.find("K108"), std::string::npos) << fixed.out;
    EXPECT_NE(fixed.out.find("fixed: 1 (1 number-as-string)"), std::string::npos) << fixed.out;
    dir.write("armatures/a.json", kFixable);
    const auto failed = run_armlint({"check", "--no-config", "--fix", "--format", "concise", file},
                                    "", {"ARMLINT_TEST_FAIL_RENAME=1"});
    EXPECT_EQ(failed.exit_code, 2);
    EXPECT_NE(failed.out.find("warning[K108]"), std::string::npos) << failed.out;
    EXPECT_NE(failed.out.find("fixed: 0"), std::string::npos) << failed.out;
}

// A model the pack rules read, broken by a trailing comma and clean once fixed: it is fixed,
// counted, and not reported (it has nothing left to say).
TEST(Fix, AFixedModelIsCountedThoughNothingIsLeftToReport) {
    TempDir dir("fix-model");
    dir.write("assets/mod/armatures/block/box.json",
              R"({"joints": {"lid": {"0": [1.0]}}, "clips": {"open": {"loop": true, )"
              R"("joint_clips": {}, "events": {}}}})");
    const std::string model = dir.write("assets/mod/models/block/box.json",
                                        R"({"elements": [{"from": [0, 0, 0], "to": [1, 1, 1]},]})");
    const auto run = run_armlint({"check", "--no-config", "--fix", dir.str()});
    EXPECT_EQ(read_file(model), R"({"elements": [{"from": [0, 0, 0], "to": [1, 1, 1]}]})");
    EXPECT_NE(run.out.find("fixed: 1 (1 trailing-comma)"), std::string::npos) << run.out;
    EXPECT_EQ(run.out.find("box.json:1"), std::string::npos) << run.out;
}

TEST(Fix, KeepsTheFileMode) {
    TempDir dir("fix-mode");
    const std::string file = dir.write("armatures/a.json", kFixable);
    fs::permissions(file, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    run_armlint({"check", "--no-config", "--fix", file});
    EXPECT_EQ(read_file(file), kFixed);
    EXPECT_EQ(fs::status(file).permissions(),
              fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
}

TEST(Fix, KeepsWindowsLineEndings) {
    TempDir dir("fix-crlf");
    const std::string file =
        dir.write("armatures/a.json",
                  "{\r\n  // the lid\r\n  \"joints\": {\"lid\": {\"0\": [\"1.0\"]}}, // end\r\n"
                  "  \"clips\": {},\r\n}\r\n");
    run_armlint({"check", "--no-config", "--fix", file});
    EXPECT_EQ(read_file(file),
              "{\r\n  \"joints\": {\"lid\": {\"0\": [1.0]}},\r\n  \"clips\": {}\r\n}\r\n");
}

TEST(Fix, NeverModifiesAnArchiveMember) {
    TempDir dir("fix-archive");
    dir.write("content/assets/demo/armatures/a.json", kFixable);
    const fs::path jar = dir.path() / "demo.jar";
    ASSERT_EQ(shell_in(dir.path() / "content",
                       "python3 -c \"import zipfile; z = zipfile.ZipFile('../demo.jar', 'w'); "
                       "z.write('assets/demo/armatures/a.json'); z.close()\""),
              0);
    const std::string before = read_file(jar.string());
    const auto run = run_armlint({"check", "--no-config", "--fix", jar.string()});
    EXPECT_NE(run.err.find("is in an archive: not modified"), std::string::npos) << run.err;
    EXPECT_EQ(read_file(jar.string()), before);
}

TEST(Fix, StandardInputIsFixedToStandardOutput) {
    const auto run = run_armlint({"check", "--no-config", "--fix", "-"}, kFixable);
    EXPECT_EQ(run.out, kFixed);
    EXPECT_NE(run.err.find("fixed: 1 (1 number-as-string)"), std::string::npos) << run.err;
    const auto clean = run_armlint({"check", "--no-config", "--fix", "-"}, kFixed);
    EXPECT_EQ(clean.out, kFixed);
}

// patch reads the carriage returns of a CRLF file back from the diff.
TEST(Fix, TheDiffOfACrlfFileAppliesToIt) {
    const std::string text =
        "{\r\n  \"joints\": {\"lid\": {\"0\": [\"1.0\"]}},\r\n  \"clips\": {}\r\n}";
    TempDir dir("fix-crlf-diff");
    const std::string file = dir.write("armatures/a.json", text);
    const auto diff =
        run_armlint({"check", "--no-config", "--diff", "armatures/a.json"}, "", {}, dir.str());
    dir.write("fix.patch", diff.out);
    ASSERT_EQ(shell_in(dir.path(), "patch -s -p0 < fix.patch"), 0) << diff.out;
    EXPECT_EQ(read_file(file),
              "{\r\n  \"joints\": {\"lid\": {\"0\": [1.0]}},\r\n  \"clips\": {}\r\n}");
}

TEST(Fix, DiffOfACleanFileIsEmptyAndExitsZero) {
    TempDir dir("fix-clean");
    const std::string file = dir.write("armatures/a.json", kFixed);
    const auto run = run_armlint({"check", "--no-config", "--diff", file});
    EXPECT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(run.out, "");
}

TEST(Fix, UnsafeFixesWaitForTheirFlag) {
    TempDir dir("fix-unsafe");
    const std::string text = read_file(source_dir() + "/samples/bad/unknown-variable.json");
    const std::string file = dir.write("armatures/a.json", text);
    run_armlint({"check", "--no-config", "--fix", file});
    EXPECT_EQ(read_file(file), text);
    run_armlint({"check", "--no-config", "--fix", "--unsafe-fixes", file});
    EXPECT_NE(read_file(file), text);
}

TEST(Fix, JsonAndSarifCarryTheFix) {
    const auto json = run_armlint({"check", "--no-config", "--format", "json", "-"}, kFixable);
    rapidjson::Document doc;
    doc.Parse(json.out.c_str());
    ASSERT_FALSE(doc.HasParseError()) << json.out;
    const auto& d = doc["files"][0]["diagnostics"][0];
    ASSERT_TRUE(d.HasMember("fix")) << json.out;
    EXPECT_STREQ(d["fix"]["applicability"].GetString(), "safe");
    const auto& edit = d["fix"]["edits"][0];
    EXPECT_EQ(edit["start_line"].GetUint(), 1u);
    EXPECT_EQ(edit["start_column"].GetUint(), 27u);
    EXPECT_EQ(edit["end_column"].GetUint(), 32u);
    EXPECT_STREQ(edit["content"].GetString(), "1.0");
    const auto sarif = run_armlint({"check", "--no-config", "--format", "sarif", "-"}, kFixable);
    EXPECT_NE(sarif.out.find("\"artifactChanges\""), std::string::npos) << sarif.out;
    EXPECT_NE(sarif.out.find("\"insertedContent\""), std::string::npos) << sarif.out;
}

TEST(Fix, ExplainAndRulesSayWhichRulesHaveFixes) {
    const auto explain = run_armlint({"explain", "K108"});
    EXPECT_NE(explain.out.find("Automatic fix:\n  Safe"), std::string::npos) << explain.out;
    const auto none = run_armlint({"explain", "S001"});
    EXPECT_NE(none.out.find("Automatic fix:\n  None"), std::string::npos) << none.out;
    const auto rules = run_armlint({"rules", "--format", "markdown"});
    EXPECT_NE(rules.out.find("| K108 | `number-as-string` | warning | safe |"), std::string::npos)
        << rules.out;
}

}  // namespace
}  // namespace armlint
