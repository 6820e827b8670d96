// armlint over the real files in ../shared/corpus (skipped when that folder is absent): it never
// crashes, exits 0 or 1, and reports exactly the real bugs found there (see the README).
#include <gtest/gtest.h>
#include <rapidjson/document.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

#include "support/process.hpp"

namespace armlint {
namespace {

namespace fs = std::filesystem;
using testing::run_armlint;

std::string corpus_dir() {
    return std::string(ARMLINT_SHARED_DIR) + "/corpus";
}

struct Finding {
    std::string code;
    int line;
    int column;
    std::string pointer;
};

class Corpus : public ::testing::Test {
  protected:
    void SetUp() override {
        if (!fs::is_directory(corpus_dir())) {
            GTEST_SKIP() << "corpus test skipped: " << corpus_dir()
                         << " is not here (a clone without ../shared)";
        }
    }
    // path suffix -> findings, from one run over the whole corpus (or a jar of it)
    std::map<std::string, std::vector<Finding>> findings(int& exit_code,
                                                         const std::string& target = "") {
        const auto run = run_armlint({"check", "--format", "json", "--severity", "info",
                                      target.empty() ? corpus_dir() : target});
        exit_code = run.exit_code;
        rapidjson::Document doc;
        doc.Parse(run.out.c_str());
        std::map<std::string, std::vector<Finding>> out;
        if (doc.HasParseError()) return out;
        for (const auto& file : doc["files"].GetArray()) {
            std::string path = file["path"].GetString();
            const std::size_t jar = path.find(".jar!/");
            path = jar != std::string::npos ? path.substr(jar + 6)
                                            : path.substr(path.find("corpus/") + 7);
            for (const auto& d : file["diagnostics"].GetArray()) {
                out[path].push_back({d["code"].GetString(), d["line"].GetInt(),
                                     d["column"].GetInt(), d["pointer"].GetString()});
            }
        }
        return out;
    }
};

TEST_F(Corpus, EveryFileAloneExitsZeroOrOne) {
#if defined(__SANITIZE_ADDRESS__)
    // 200 sanitized processes take minutes; the whole-corpus runs below read every file too.
    GTEST_SKIP() << "one process per file only without the sanitizers";
#endif
    std::size_t files = 0;
    for (const auto& entry : fs::recursive_directory_iterator(corpus_dir())) {
        if (entry.path().extension() != ".json") continue;
        ++files;
        const auto run = run_armlint({"check", "-q", entry.path().string()});
        EXPECT_EQ(run.signal, 0) << entry.path();
        EXPECT_TRUE(run.exit_code == 0 || run.exit_code == 1) << entry.path() << run.err;
    }
    EXPECT_GT(files, 200u);
}

TEST_F(Corpus, ReportsTheRealBugsAndNoOtherProblems) {
    int exit_code = -1;
    const auto all = findings(exit_code);
    EXPECT_EQ(exit_code, 1);
    std::map<std::string, int> counts;
    std::vector<std::string> problems;  // everything but infos, "path code line:col"
    for (const auto& [path, list] : all) {
        for (const Finding& f : list) {
            ++counts[f.code];
            if (f.code[0] == 'C' && f.code == "C303") continue;
            if (f.code == "J210" || f.code == "J211" || f.code == "S011" || f.code == "M603" ||
                f.code == "A711")
                continue;
            problems.push_back(path.substr(path.rfind('/') + 1) + " " + f.code + " " +
                               std::to_string(f.line) + ":" + std::to_string(f.column) + " " +
                               f.pointer);
        }
    }
    // The one error: a single-sample linear axis in a clip that does not loop.
    EXPECT_EQ(counts["V408"], 1);
    // Warnings: a clip without `loop`, two zero weights, 17 `!action:` events that the state
    // machine swallows.
    EXPECT_EQ(counts["C301"], 1);
    EXPECT_EQ(counts["J208"], 2);
    EXPECT_EQ(counts["E507"], 17);
    // EmergingTechnology's harvesterarm has four `!action:` events at exactly 1 in clips that
    // do not loop: no poll fires them (A718; `sample --poll 3.9:4.1,0:4` fires nothing).
    EXPECT_EQ(counts["A718"], 4);
    // Across files: 6 armatures without a model (Forge never loads them), 6 element indices
    // past the end of the model's elements in 5 armatures (the joint moves nothing), and one
    // armature path with upper-case letters (never found in a jar). tests/pack_test.cpp has
    // the small versions; the README lists them.
    EXPECT_EQ(counts["M601"], 6);
    EXPECT_EQ(counts["M602"], 6);
    EXPECT_EQ(counts["M606"], 1);
    EXPECT_EQ(counts["M603"],
              3);  // infos: parents outside the pack (block/cube_all, builtin/entity)
    EXPECT_EQ(counts["M604"] + counts["M605"], 0);
    // The state machines (../shared/asm-behaviour.md, "Found in the corpus"): Botania's lexicon
    // has two states without clips that transitions lead to; Big-Capacitors' blockCrusher has
    // references with a leading `/` and upper case, an undefined `#default`, a state `default`
    // without a clip and a transition key `stopped` that is no state; ElementTimes' anidemo
    // writes `.json`; EmergingTechnology's harvester_old names 17 clips the armature lacks; Solar
    // repeats `transitions`. Also: the references of simple_chest and ForgeCraft's pump and
    // testpump reach armatures without a model (M601), so Forge finds no clip there either.
    EXPECT_EQ(counts["A715"], 25);
    EXPECT_EQ(counts["A702"], 3);
    EXPECT_EQ(counts["A704"], 3);
    EXPECT_EQ(counts["A703"], 1);
    EXPECT_EQ(counts["A710"], 1);
    EXPECT_EQ(counts["K101"], 2);
    // Every ASM of the corpus loads in Forge: no load-time rule fires.
    for (const char* load : {"A701", "A705", "A706", "A707", "A708", "A713", "A716"})
        EXPECT_EQ(counts[load], 0) << load;
    // One `!transition:` Forge cannot take: blockCrusher's `stopping` trigger_positive fires
    // `!transition:default`, and `default` has no clip (nor an edge from `stopping`).
    EXPECT_EQ(counts["A717"], 1);
    for (const char* expected : {"lexicon_firstperson.json A702 7:33 /states/2",
                                 "lexicon_firstperson.json A702 7:44 /states/3",
                                 "blockCrusher.json A710 9:39 /clips/starting/1",
                                 "blockCrusher.json A703 20:5 /transitions/stopped",
                                 "blockCrusher.json A717 11:64 /clips/stopping/3",
                                 "harvesterarm.json A718 107:17 /clips/n90/events/1.0",
                                 "anidemo.json A715 6:26 /clips/default/1",
                                 "phenomena_asm.json K101 21:9 /transitions/default"}) {
        EXPECT_NE(std::find(problems.begin(), problems.end(), expected), problems.end())
            << expected << " in " << ::testing::PrintToString(problems);
    }
    EXPECT_EQ(problems.size(), 74u) << ::testing::PrintToString(problems);
    for (const char* expected :
         {"myanim_arm.json M602 4:18 /joints/chamber/1",
          "myanim_arm.json M602 5:18 /joints/trunk/2",
          "harvesterarm.json M602 33:13 /joints/harvesterclaw/14",
          "harvesterarm.json M602 46:13 /joints/harvesterarm/14",
          "jimplayer.json M602 5:7 /joints/lid/1",
          "compressor.json M602 5:7 /joints/joint_default/6", "simple_chest.json M601 1:1 ",
          "harvesterarm_old.json M601 1:1 ", "lexicon_firstperson.json M601 1:1 ",
          "inversion_pillar.json M601 1:1 ", "anidemo.json M601 1:1 ", "pump_head.json M601 1:1 ",
          "blockCrusher.json M606 1:1 "}) {
        EXPECT_NE(std::find(problems.begin(), problems.end(), expected), problems.end())
            << expected;
    }
    EXPECT_NE(std::find(problems.begin(), problems.end(),
                        "simple_chest.json V408 19:18 /clips/moving/joint_clips/lit/0/samples"),
              problems.end());
    EXPECT_NE(std::find(problems.begin(), problems.end(), "bellows.json C301 7:16 /clips/blowing"),
              problems.end());
    EXPECT_NE(std::find(problems.begin(), problems.end(),
                        "piston_extension.json J208 3:42 /joints/piston_arm/1/0"),
              problems.end());
    // The two state machines kept under armatures/ are recognised, not misreported.
    EXPECT_EQ(counts["S011"], 2);
}

// The same files zipped into one jar give the same findings (paths aside): the archive is read
// in place, the models found through it.
TEST_F(Corpus, AJarOfTheCorpusGivesTheSameFindings) {
    const fs::path jar =
        fs::temp_directory_path() / ("armlint-corpus-" + std::to_string(::getpid()) + ".jar");
    const std::string zip =
        "cd '" + corpus_dir() +
        "' && python3 -c \"import sys, zipfile, os\n"
        "with zipfile.ZipFile(sys.argv[1], 'w', zipfile.ZIP_DEFLATED) as z:\n"
        "    for d, _, fs in os.walk('.'):\n"
        "        for f in fs: z.write(os.path.join(d, f), os.path.join(d, f)[2:])\" '" +
        jar.string() + "'";
    ASSERT_EQ(std::system(zip.c_str()), 0) << zip;
    int folder_exit = -1, jar_exit = -1;
    const auto from_folder = findings(folder_exit);
    const auto from_jar = findings(jar_exit, jar.string());
    fs::remove(jar);
    EXPECT_EQ(folder_exit, jar_exit);
    ASSERT_EQ(from_folder.size(), from_jar.size());
    for (const auto& [path, list] : from_folder) {
        auto it = from_jar.find(path);
        ASSERT_NE(it, from_jar.end()) << path;
        ASSERT_EQ(it->second.size(), list.size()) << path;
        for (std::size_t i = 0; i < list.size(); ++i) {
            EXPECT_EQ(it->second[i].code, list[i].code) << path;
            EXPECT_EQ(it->second[i].line, list[i].line) << path;
            EXPECT_EQ(it->second[i].column, list[i].column) << path;
        }
    }
}

}  // namespace
}  // namespace armlint

namespace armlint {
namespace {

namespace fs = std::filesystem;
using testing::run_armlint;

// The example on the Forge documentation page must pass without errors or warnings.
TEST(DocumentationExample, HasNoErrorsOrWarnings) {
    const std::string page_path = std::string(ARMLINT_SHARED_DIR) + "/spec/armature-files.txt";
    if (!fs::exists(page_path)) {
        GTEST_SKIP() << "corpus test skipped: " << page_path
                     << " is not here (a clone without ../shared)";
    }
    std::ifstream in(page_path);
    const std::string page((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto begin = page.find("{\n  \"joints\"");
    const auto end = page.find("\n}\n", begin);
    ASSERT_NE(begin, std::string::npos);
    ASSERT_NE(end, std::string::npos);
    const std::string example = page.substr(begin, end + 2 - begin);
    const auto run = run_armlint({"check", "--format", "json", "-"}, example);
    EXPECT_EQ(run.exit_code, 0) << run.out;
    EXPECT_NE(run.out.find("\"errors\": 0,\n    \"warnings\": 0"), std::string::npos) << run.out;
}

}  // namespace
}  // namespace armlint
