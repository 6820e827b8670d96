// End-to-end tests of `armlint sample` through the real binary.
#include <gtest/gtest.h>
#include <rapidjson/document.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "support/checking.hpp"
#include "support/process.hpp"

namespace armlint {
namespace {

namespace fs = std::filesystem;
using testing::run_armlint;
using testing::source_dir;

void expect_golden(const std::string& name, const std::string& actual) {
    const std::string mismatch = testing::golden_mismatch(name, actual);
    EXPECT_TRUE(mismatch.empty()) << mismatch;
}

fs::path write_temp(const std::string& name, const std::string& text) {
    fs::path path =
        fs::temp_directory_path() / ("armlint-" + std::to_string(::getpid()) + "-" + name);
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

const std::vector<std::string> kPiston = {
    "sample", "samples/good/piston.json", "--steps", "4", "--matrix", "--elements",
    "--poll", "0.9:0.99,0.99:0.5"};

std::vector<std::string> with_format(std::vector<std::string> args, const char* format) {
    args.push_back("--format");
    args.push_back(format);
    return args;
}

TEST(SampleCli, GoldenTable) {
    const auto run = run_armlint(with_format(kPiston, "table"));
    EXPECT_EQ(run.exit_code, 0) << run.err;
    expect_golden("sample-piston.txt", run.out);
}

TEST(SampleCli, GoldenCsv) {
    const auto run = run_armlint(with_format(kPiston, "csv"));
    EXPECT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(run.out.rfind("clip,t,joint,variable,value\n", 0), 0u);
    expect_golden("sample-piston.csv", run.out);
}

TEST(SampleCli, GoldenJson) {
    const auto run = run_armlint(with_format(kPiston, "json"));
    EXPECT_EQ(run.exit_code, 0) << run.err;
    expect_golden("sample-piston.json", run.out);
}

TEST(SampleCli, JsonHasTheDocumentedShape) {
    const auto run = run_armlint(with_format(kPiston, "json"));
    rapidjson::Document doc;
    ASSERT_FALSE(doc.Parse(run.out.c_str()).HasParseError()) << run.out;
    EXPECT_STREQ(doc["file"].GetString(), "samples/good/piston.json");
    const auto& clip = doc["clips"][0];
    EXPECT_STREQ(clip["name"].GetString(), "extend");
    EXPECT_FALSE(clip["loop"].GetBool());
    const auto& sample = clip["samples"][2];
    EXPECT_EQ(sample["t"].GetDouble(), 0.5);
    const auto& joint = sample["joints"][0];
    EXPECT_STREQ(joint["joint"].GetString(), "head");
    EXPECT_EQ(joint["variables"]["offset_y"].GetDouble(), 0.5);  // samples [0, 0.5, 1] at 0.5
    EXPECT_EQ(joint["matrix"].Size(), 16u);
    EXPECT_EQ(sample["elements"][0]["index"].GetInt(), 0);
    EXPECT_EQ(sample["elements"][0]["matrix"].Size(), 16u);
    EXPECT_TRUE(clip["samples"][0]["elements"][0]["matrix"].IsNull());  // identity at t=0
    const auto& poll = clip["events"][0];
    EXPECT_EQ(static_cast<float>(poll["from"].GetDouble()), 0.9f);  // shortest float32 text
    ASSERT_EQ(poll["fired"].Size(), 1u);
    EXPECT_STREQ(poll["fired"][0]["text"].GetString(), "extended");
    // Non-looping clips store +Infinity offsets; the first event carries the time since it fired.
    EXPECT_TRUE(poll["fired"][0]["offset"].IsNumber());
}

TEST(SampleCli, DefaultStepsAreEightAndTimesAreFloat32) {
    const auto run =
        run_armlint({"sample", "samples/good/piston.json", "--clip", "extend", "--format", "json"});
    rapidjson::Document doc;
    ASSERT_FALSE(doc.Parse(run.out.c_str()).HasParseError());
    ASSERT_EQ(doc["clips"].Size(), 1u);
    const auto& samples = doc["clips"][0]["samples"];
    ASSERT_EQ(samples.Size(), 8u);
    EXPECT_EQ(samples[7]["t"].GetDouble(), 0.875);
    const auto at =
        run_armlint({"sample", "samples/good/piston.json", "--at", "0.1", "--format", "json"});
    EXPECT_NE(at.out.find("\"t\":0.1,"), std::string::npos) << at.out;  // shortest float32 form
    // Times are read like Float.parseFloat reads them, Java's forms included.
    const auto java = run_armlint({"sample", "samples/good/piston.json", "--clip", "extend", "--at",
                                   "+0.5,0x1p-2,1e-50", "--format", "json"});
    EXPECT_EQ(java.exit_code, 0) << java.err;
    EXPECT_NE(java.out.find("{\"t\":0.5,"), std::string::npos) << java.out;
    EXPECT_NE(java.out.find("{\"t\":0.25,"), std::string::npos) << java.out;
    EXPECT_NE(java.out.find("{\"t\":0,"), std::string::npos) << java.out;
}

TEST(SampleCli, FileWithErrorsIsNotSampled) {
    const auto run = run_armlint({"sample", "samples/bad/single-sample-linear.json"});
    EXPECT_EQ(run.exit_code, 1);
    EXPECT_TRUE(run.out.empty());
    EXPECT_NE(run.err.find("error[V408]"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("it is not sampled"), std::string::npos);
}

TEST(SampleCli, UnknownNamesListTheExistingOnes) {
    const auto clip = run_armlint({"sample", "samples/good/piston.json", "--clip", "extnd"});
    EXPECT_EQ(clip.exit_code, 2);
    EXPECT_NE(clip.err.find("no clip `extnd`"), std::string::npos) << clip.err;
    EXPECT_NE(clip.err.find("extend, retract"), std::string::npos) << clip.err;
    const auto joint = run_armlint({"sample", "samples/good/piston.json", "--joint", "shaft"});
    EXPECT_EQ(joint.exit_code, 2);
    EXPECT_NE(joint.err.find("head, rod"), std::string::npos) << joint.err;
    EXPECT_EQ(run_armlint({"sample", "samples/good/piston.json", "--at", "half"}).exit_code, 2);
    EXPECT_EQ(run_armlint({"sample", "samples/good/missing.json"}).exit_code, 2);
}

TEST(SampleCli, APollThatWouldHangForgeIsAnErrorNotAHang) {
    // A looping clip with an event far outside [0, 1] is only a warning for the checker, but
    // Forge's stop-time loop counts a float up to 1e30 one by one: it never finishes.
    const auto path = write_temp("far-event.json", R"({"joints": {"lid": {"0": [1]}},
      "clips": {"spin": {"loop": true, "joint_clips": {"lid": [{"variable": "offset_x",
      "type": "uniform", "interpolation": "linear", "samples": [0, 1]}]},
      "events": {"0.5": "a", "1e30": "b"}}}})");
    const auto run =
        run_armlint({"sample", path.string(), "--poll", "0.4:0.6", "--format", "json"});
    fs::remove(path);
    EXPECT_EQ(run.exit_code, 1) << run.out;
    EXPECT_NE(run.err.find("clip 'spin'"), std::string::npos) << run.err;
    // Named like every other command's errors: "armlint: ", not "error: ".
    EXPECT_EQ(run.err.rfind("armlint: ", 0), 0u) << run.err;
    EXPECT_EQ(run.err.find("\nerror: "), std::string::npos) << run.err;
}

TEST(SampleCli, StandardInputWorksLikeCheck) {
    const std::string piston = testing::read_file(source_dir() + "/samples/good/piston.json");
    const auto run = run_armlint({"sample", "-", "--steps", "4", "--format", "csv"}, piston);
    EXPECT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(
        run.out,
        run_armlint({"sample", "samples/good/piston.json", "--steps", "4", "--format", "csv"}).out);
    const auto named = run_armlint({"sample", "-", "--stdin-filename", "piston.json"}, piston);
    EXPECT_EQ(named.out.rfind("file: piston.json\n", 0), 0u) << named.out;
    const auto bad = run_armlint({"sample", "-"},
                                 testing::read_file(source_dir() + "/samples/bad/wrong-kind.json"));
    EXPECT_EQ(bad.exit_code, 1);
    EXPECT_NE(bad.err.find("<stdin>:17:24: error[K105]"), std::string::npos) << bad.err;
}

TEST(SampleCli, ADirectoryIsAUsageError) {
    const auto run = run_armlint({"sample", "samples/good"});
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_TRUE(run.out.empty());
    EXPECT_NE(
        run.err.find("armlint: samples/good is a directory; sample evaluates one armature file"),
        std::string::npos)
        << run.err;
}

// An ASM is sampled through a state (cli_sample_asm_test.cpp). Until the ASM parser builds its
// StateMachine, sample says that it could not build one.
TEST(SampleCli, AnAnimationStateMachineIsNotReadAsAnArmature) {
    const auto run = run_armlint({"sample", "samples/bad/asm-file.json"});
    EXPECT_EQ(run.err.find("not supported"), std::string::npos) << run.err;
    EXPECT_EQ(run.err.find("joints"), std::string::npos) << run.err;
    if (run.exit_code != 0) {
        EXPECT_TRUE(run.out.empty()) << run.out;
        EXPECT_NE(run.err.find("samples/bad/asm-file.json"), std::string::npos) << run.err;
    }
}

std::size_t widest_line(const std::string& text) {
    std::size_t widest = 0, start = 0;
    for (std::size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1)
        widest = std::max(widest, end - start);
    return widest;
}

TEST(SampleCli, TheTableFitsTheTerminalWidth) {
    const std::vector<std::string> args = {"sample", "samples/good/every_variable.json", "--steps",
                                           "2"};
    const auto narrow = run_armlint(args, "", {"COLUMNS=40"});
    const auto wide = run_armlint(args, "", {"COLUMNS=300"});
    const auto fallback = run_armlint(args, "", {"COLUMNS"});  // a pipe: 100
    EXPECT_EQ(narrow.exit_code, 0);
    EXPECT_LE(widest_line(narrow.out), 40u) << narrow.out;
    EXPECT_LE(widest_line(fallback.out), 100u);
    EXPECT_GT(widest_line(wide.out), 100u) << wide.out;  // one table, no split
    EXPECT_GT(std::count(narrow.out.begin(), narrow.out.end(), '\n'),
              std::count(wide.out.begin(), wide.out.end(), '\n'));
    EXPECT_EQ(run_armlint(args, "", {"COLUMNS=abc"}).out, fallback.out);
}

TEST(SampleCli, NamesInEvaluationErrorsAreEscaped) {
    const auto path = write_temp("far-event-name.json", R"({"joints": {"lid": {"0": [1]}},
      "clips": {"sp\nin": {"loop": true, "joint_clips": {"lid": [{"variable": "offset_x",
      "type": "uniform", "interpolation": "linear", "samples": [0, 1]}]},
      "events": {"0.5": "a", "1e30": "b"}}}})");
    const auto run = run_armlint({"sample", path.string(), "--poll", "0.4:0.6"});
    fs::remove(path);
    EXPECT_EQ(run.exit_code, 1);
    EXPECT_NE(run.err.find("clip 'sp\\nin'"), std::string::npos) << run.err;
    EXPECT_NE(run.out.find("clip 'sp\\nin' (looping)"), std::string::npos) << run.out;
}

TEST(SampleCli, ControlCharactersInEventTextsAreEscaped) {
    const auto path = write_temp("newline-event.json", R"({"joints": {"lid": {"0": [1]}},
      "clips": {"o": {"loop": true, "joint_clips": {"lid": [{"variable": "offset_x",
      "type": "uniform", "interpolation": "linear", "samples": [0, 1]}]},
      "events": {"0.5": "open\nlid\u001b[31m"}}}})");
    const auto run = run_armlint({"sample", path.string(), "--poll", "0:1", "--steps", "1"});
    fs::remove(path);
    EXPECT_EQ(run.exit_code, 0) << run.err;
    EXPECT_NE(run.out.find("   0   1  open\\nlid\\x1B[31m     0.5\n"), std::string::npos)
        << run.out;
    EXPECT_EQ(run.out.find('\x1b'), std::string::npos);
}

}  // namespace
}  // namespace armlint
