// Through the real binary: the lenient syntax Forge's Gson accepts is a warning with a safe fix,
// and checking goes on past it; where armlint cannot read on, every output format says so; the
// syntax rules' words follow the kind of file; and --fix lays out what it inserts.
#include <gtest/gtest.h>
#include <rapidjson/document.h>

#include "armlint/diagnostic.hpp"
#include "support/checking.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace armlint {
namespace {

using testing::read_file;
using testing::run_armlint;
using testing::TempDir;

bool has(const std::string& text, std::string_view part) {
    return text.find(part) != std::string::npos;
}

// A good armature around one clip whose body is `clip`.
std::string armature(const std::string& clip) {
    return "{\n  \"joints\": {\"lid\": {\"0\": [1.0]}},\n  \"clips\": {\n    \"open\": " + clip +
           "\n  }\n}\n";
}

const std::string kClip =
    R"({"loop": false, "joint_clips": {"lid": [{"variable": "angle", "type": "uniform", )"
    R"("interpolation": "linear", "samples": [0, 90]}]}, "events": {}})";

TEST(CliLenient, HashCommentIsACommentAndCheckingGoesOn) {
    const std::string text = "# the lid\n" + armature(R"({"Loop": false, )" + kClip.substr(1));
    const auto run =
        run_armlint({"check", "--no-config", "--stdin-filename", "lid.json", "-"}, text);
    EXPECT_TRUE(has(run.out, "lid.json:1:1: warning[S002]: line comment `#`")) << run.out;
    EXPECT_FALSE(has(run.out, "[S001]")) << run.out;
    // Past the comment: the unknown key of the clip is found.
    EXPECT_TRUE(has(run.out, "warning[K102]")) << run.out;
}

TEST(CliLenient, HashCommentAfterTheTopLevelValueIsAnError) {
    const auto run = run_armlint({"check", "--no-config", "--stdin-filename", "lid.json", "-"},
                                 armature(kClip) + "# end\n");
    EXPECT_TRUE(has(run.out, "error[S006]: comment after the top-level value")) << run.out;
    EXPECT_EQ(run.exit_code, 1);
}

TEST(CliLenient, SingleQuotesAreAWarningWithASafeFixThatKeepsEveryCharacter) {
    TempDir dir("lenient-quotes");
    const std::string clip =
        R"({'loop': false, 'joint_clips': {"lid": [{"variable": 'angle', "type": "uniform", )"
        R"("interpolation": "linear", "samples": [0, 90]}]}, "events": {"0.5": 'it\'s "on"'}})";
    const std::string path = dir.write("lid.json", armature(clip));
    const auto run = run_armlint({"check", "--no-config", "--format", "json", path});
    rapidjson::Document doc;
    doc.Parse(run.out.c_str());
    ASSERT_FALSE(doc.HasParseError()) << run.out;
    std::size_t lenient = 0;
    for (const auto& d : doc["files"][0]["diagnostics"].GetArray()) {
        EXPECT_STRNE(d["code"].GetString(), "S001") << run.out;
        if (std::string_view(d["code"].GetString()) == "S013") {
            ++lenient;
            EXPECT_STREQ(d["severity"].GetString(), "warning");
        }
    }
    EXPECT_EQ(lenient, 4u) << run.out;
    EXPECT_TRUE(doc["files"][0]["read_to_end"].GetBool());

    const auto fixed = run_armlint({"check", "--no-config", "--fix", path});
    const std::string after = read_file(path);
    EXPECT_TRUE(has(after, R"({"loop": false, "joint_clips": {"lid": [{"variable": "angle",)"))
        << after;
    EXPECT_TRUE(has(after, R"("0.5": "it's \"on\"")")) << after;
    const auto again = run_armlint({"check", "--no-config", path});
    EXPECT_EQ(again.exit_code, 0) << again.out;
}

TEST(CliLenient, SingleQuotedTextIsReadAsForgeReadsIt) {
    // The event text is checked as Gson reads it: `!transition:x` is a special event, `'it\'s'`
    // an ordinary one, and a misspelt single-quoted variable is the unknown variable it is.
    const std::string clip =
        R"({"loop": false, "joint_clips": {"lid": [{"variable": 'angel', "type": "uniform", )"
        R"("interpolation": "linear", "samples": [0, 90]}]}, "events": {}})";
    const auto run =
        run_armlint({"check", "--no-config", "--stdin-filename", "lid.json", "-"}, armature(clip));
    EXPECT_TRUE(has(run.out, "`angel`")) << run.out;
    EXPECT_TRUE(has(run.out, "help: did you mean `angle`?")) << run.out;
}

TEST(CliLenient, UnquotedNamesEqualsAndSemicolons) {
    TempDir dir("lenient-bare");
    const std::string clip =
        R"({loop = false; joint_clips => {"lid": [{variable: angle; "type": "uniform", )"
        R"("interpolation": "linear", "samples": [0; 90]}]}, "events": {}, Loop: TRUE})";
    const std::string path = dir.write("lid.json", armature(clip));
    const auto run = run_armlint({"check", "--no-config", path});
    EXPECT_FALSE(has(run.out, "[S001]")) << run.out;
    EXPECT_TRUE(has(run.out, "warning[S013]: the name `loop` is not in double quotes")) << run.out;
    EXPECT_TRUE(has(run.out, "warning[S013]: `=` between a name and its value")) << run.out;
    EXPECT_TRUE(has(run.out, "warning[S013]: `=>` between a name and its value")) << run.out;
    EXPECT_TRUE(has(run.out, "warning[S013]: `;` as a separator")) << run.out;
    EXPECT_TRUE(has(run.out, "warning[S013]: `TRUE` is not written in lower case")) << run.out;
    // The rest is checked: `Loop` is an unknown key.
    EXPECT_TRUE(has(run.out, "warning[K102]")) << run.out;
    run_armlint({"check", "--no-config", "--fix", path});
    const std::string after = read_file(path);
    EXPECT_TRUE(has(after, R"({"loop": false, "joint_clips": {"lid": [{"variable": "angle", )"))
        << after;
    EXPECT_TRUE(has(after, R"("samples": [0, 90])")) << after;
}

TEST(CliLenient, LenientSyntaxInAnAsmIsReadToo) {
    TempDir dir("lenient-asm");
    const std::string path =
        dir.write("assets/m/asms/block/door.json",
                  "{\n  # the door\n  'parameters': {},\n  clips: {'closed': '#identity'},\n"
                  "  'states': ['closed', 'open'],\n  \"transitions\": {},\n"
                  "  \"start_state\": \"closed\"\n}\n");
    const auto run = run_armlint({"check", "--no-config", path});
    EXPECT_FALSE(has(run.out, "[S001]")) << run.out;
    EXPECT_TRUE(has(run.out, "warning[S002]: line comment `#`")) << run.out;
    EXPECT_TRUE(has(run.out, "warning[S013]")) << run.out;
    // `open` has no clip: found, so the file was read past the lenient forms.
    EXPECT_TRUE(has(run.out, "`open`")) << run.out;
}

TEST(CliLenient, LooseLenientAsmIsKnownByItsNames) {
    // Outside any pack, the names say what the file is, written leniently or not: no S011.
    const auto run = run_armlint(
        {"check", "--no-config", "--severity", "info", "--stdin-filename", "door.json", "-"},
        "{parameters: {}, clips: {'closed': '#identity'}, states: ['closed'], transitions: {},"
        " start_state: 'closed'}\n");
    EXPECT_FALSE(has(run.out, "[S011]")) << run.out;
    EXPECT_FALSE(has(run.out, "error[")) << run.out;
    EXPECT_TRUE(has(run.out, "warning[S013]")) << run.out;
}

TEST(CliLenient, NumberBeyondDoubleRangeDoesNotStopTheCheck) {
    const std::string text =
        "{\n  \"joints\": {\"lid\": {\"0\": [1e400]}},\n  \"clips\": {\n"
        "    \"open\": {\"Loop\": false, " +
        kClip.substr(1) + "\n  }\n}\n";
    const auto run =
        run_armlint({"check", "--no-config", "--stdin-filename", "lid.json", "-"}, text);
    EXPECT_TRUE(has(run.out, "error[J206]: the weight `1e400` is beyond double range")) << run.out;
    EXPECT_TRUE(has(run.out, "warning[K102]")) << run.out;
    EXPECT_FALSE(has(run.out, "the rest of the file is not checked")) << run.out;
}

// A syntax error armlint cannot read past: every format says the rest is not checked.
TEST(CliLenient, EveryFormatSaysWhenCheckingStops) {
    const std::string text = armature(R"({"loop": false "events": {}})");
    auto check = [&](const std::string& format) {
        return run_armlint({"check", "--no-config", "--format", format, "--stdin-filename",
                            "lid.json", "-"},
                           text)
            .out;
    };
    const std::string note(kStopsReadingNote);
    EXPECT_TRUE(has(check("text"), "note: ")) << check("text");
    EXPECT_TRUE(has(check("text"), note)) << check("text");
    EXPECT_TRUE(has(check("junit"), note)) << check("junit");
    EXPECT_TRUE(has(check("github"), note)) << check("github");
    EXPECT_TRUE(has(check("sarif"), note)) << check("sarif");
    EXPECT_TRUE(has(check("sarif"), "could not read the file to its end")) << check("sarif");
    EXPECT_TRUE(has(check("concise"), "the rest of the file is not checked")) << check("concise");
    rapidjson::Document doc;
    const std::string json = check("json");
    doc.Parse(json.c_str());
    ASSERT_FALSE(doc.HasParseError()) << json;
    const auto& file = doc["files"][0];
    EXPECT_FALSE(file["read_to_end"].GetBool());
    const auto& d = file["diagnostics"][0];
    EXPECT_STREQ(d["code"].GetString(), "S001");
    EXPECT_TRUE(d["stops_reading"].GetBool());
    EXPECT_TRUE(has(d["note"].GetString(), note));
    // A file read to its end says so too, and no diagnostic claims to stop.
    const std::string good = run_armlint({"check", "--no-config", "--format", "json",
                                          "--stdin-filename", "lid.json", "-"},
                                         armature(kClip))
                                 .out;
    EXPECT_TRUE(has(good, R"("read_to_end": true)")) << good;
    EXPECT_FALSE(has(good, "stops_reading")) << good;
}

TEST(CliLenient, AsmSyntaxHelpSpeaksOfStateMachines) {
    TempDir dir("lenient-asm-words");
    const std::string empty = dir.write("assets/m/asms/block/empty.json", "\n");
    const std::string array = dir.write("assets/m/asms/block/array.json", "[1]\n");
    const std::string comma =
        dir.write("assets/m/asms/block/comma.json",
                  "{\"parameters\": {}, \"clips\": {\"a\": \"#identity\"}, \"states\": [\"a\",],\n"
                  " \"transitions\": {}, \"start_state\": \"a\"}\n");
    const auto run = run_armlint({"check", "--no-config", empty, array, comma});
    EXPECT_FALSE(has(run.out, "armature object")) << run.out;
    EXPECT_FALSE(has(run.out, "\"joints\"")) << run.out;
    EXPECT_FALSE(has(run.out, "model fails to load")) << run.out;
    EXPECT_TRUE(has(run.out, "help: Write the state machine object")) << run.out;
    EXPECT_TRUE(has(run.out, R"(help: Wrap the content in `{"parameters": {...})")) << run.out;
    EXPECT_TRUE(has(run.out,
                    "note: Lenient Gson reads an extra null element here. Guava's "
                    "immutable set rejects null"))
        << run.out;
    // An armature keeps its own words.
    const auto lid =
        run_armlint({"check", "--no-config", "--stdin-filename", "lid.json", "-"}, "[1]\n");
    EXPECT_TRUE(has(lid.out, R"(help: Wrap the content in `{"joints": {...})")) << lid.out;
}

TEST(CliLenient, InsertedKeyGetsItsOwnLineWhenTheMembersHaveTheirs) {
    TempDir dir("lenient-layout");
    const std::string path =
        dir.write("lid.json",
                  "{\n  \"joints\": {\"lid\": {\"0\": [1.0]}},\n  \"clips\": {\n    \"open\": {\n"
                  "      \"joint_clips\": {},\n      \"events\": {}\n    },\n"
                  "    \"shut\": {\"joint_clips\": {}, \"events\": {}}\n  }\n}\n");
    run_armlint({"check", "--no-config", "--fix", path});
    const std::string after = read_file(path);
    EXPECT_TRUE(has(after, "      \"events\": {},\n      \"loop\": false\n    },")) << after;
    EXPECT_TRUE(has(after, R"("shut": {"joint_clips": {}, "events": {}, "loop": false})")) << after;
}

TEST(CliLenient, FixedTrailingCommaLeavesNoStraySpace) {
    TempDir dir("lenient-comma");
    const std::string clip =
        R"({"loop": false, "joint_clips": {"lid": [{"variable": "angle", "type": "uniform", )"
        R"("interpolation": "linear", "samples": [0.5, ]}, {"variable": "axis_y", )"
        "\"type\": \"uniform\", \"interpolation\": \"linear\", \"samples\": [1 ,\n]}]}, "
        R"("events": {}})";
    const std::string path = dir.write("lid.json", armature(clip));
    run_armlint({"check", "--no-config", "--fix", path});
    const std::string after = read_file(path);
    EXPECT_TRUE(has(after, R"("samples": [0.5]})")) << after;
    EXPECT_TRUE(has(after, "\"samples\": [1\n]")) << after;
}

}  // namespace
}  // namespace armlint
