// The help and note lines through the real binary: each advice armlint gives must be true of
// the pack it is given (a suggestion is checked before it is offered), must say what Forge does
// with the construct at hand, and must read as English (plurals, quotes).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "support/checking.hpp"
#include "support/fixtures.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace armlint {
namespace {

using testing::run_armlint;

using testing::kOneElementModel;
constexpr const char* kArmature = testing::kLidArmature;
using testing::state_machine;

bool has(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

TEST(Advice, ADuplicateTransitionsKeyIsMergedSoTheHelpSaysWriteOneEntry) {
    testing::TempDir dir("advice-k101");
    const std::string file =
        dir.write("m.json", R"({"parameters": {}, "clips": {"a": "#identity", "b": "#identity"}, )"
                            R"("states": ["a", "b"], "transitions": {"a": "b", "a": "a"}, )"
                            R"("start_state": "a"})");
    const auto run = run_armlint({"check", file});
    EXPECT_TRUE(has(run.out, "warning[K101]: duplicate key `a`")) << run.out;
    EXPECT_TRUE(has(run.out, "help: write one entry with the targets of both copies")) << run.out;
    EXPECT_TRUE(has(run.out, "deleting one loses its edges")) << run.out;
    EXPECT_FALSE(has(run.out, "Delete one of the two")) << run.out;
}

TEST(Advice, NoHelpPointsAtASuggestionThatIsNotThere) {
    testing::TempDir dir("advice-a710");
    // No clip is close to `zzzz`: the help lists the clips there are.
    const std::string file = dir.write("m.json", state_machine(R"("run": ["apply", "#zzzz", 0])"));
    const auto run = run_armlint({"check", file});
    EXPECT_TRUE(has(run.out, "error[A710]: `#zzzz` names no clip of this file")) << run.out;
    EXPECT_TRUE(has(run.out, "help: the clips are `idle`, `run`; or add the clip")) << run.out;
    for (const auto& args : std::vector<std::vector<std::string>>{
             {"check", file}, {"rules"}, {"explain", "A710"}, {"explain", "K102"}}) {
        const auto out = run_armlint(args);
        EXPECT_FALSE(has(out.out, "see the suggestion")) << args[0] << "\n" << out.out;
    }
}

TEST(Advice, AOneLetterNamespaceIsNeverSuggestedBack) {
    // The state machine and the armature live in assets/m/: `m:` reads as `minecraft:`, so no
    // text names them, and the suggestion must not repeat what is written.
    testing::TempDir dir("advice-one-letter");
    dir.write("assets/m/models/block/door.json", kOneElementModel);
    dir.write("assets/m/armatures/block/door.json", kArmature);
    dir.write("assets/m/asms/block/door.json", state_machine(R"("open": "m:block/door@open")"));
    const auto run = run_armlint({"check", dir.str()});
    EXPECT_TRUE(has(run.out, "error[A715]")) << run.out;
    EXPECT_FALSE(has(run.out, "did you mean `m:block/door@open`")) << run.out;
    EXPECT_TRUE(has(run.out, "no location can name it")) << run.out;
    EXPECT_TRUE(has(run.out, "rename the namespace folder")) << run.out;
}

TEST(Advice, ASuggestedLocationWhoseArmatureHasNoModelSaysSo) {
    // ElementTimes: `anidemo.json@move`; without `.json` the armature is found, but it has no
    // model, so the plain suggestion would fail again.
    testing::TempDir dir("advice-no-model");
    dir.write("assets/mod/armatures/block/anidemo.json", kArmature);
    dir.write("assets/mod/asms/block/anidemo.json",
              state_machine(R"("open": "mod:block/anidemo.json@open")"));
    const auto run = run_armlint({"check", dir.str() + "/assets/mod/asms"});
    EXPECT_FALSE(has(run.out, "did you mean `mod:block/anidemo@open`")) << run.out;
    EXPECT_TRUE(has(run.out, "`mod:block/anidemo@open` without `.json` names the armature"))
        << run.out;
    EXPECT_TRUE(has(run.out, "there is no model `assets/mod/models/block/anidemo.json` either"))
        << run.out;
    // With the model the same mistake gets the plain suggestion.
    dir.write("assets/mod/models/block/anidemo.json", kOneElementModel);
    const auto fixed = run_armlint({"check", dir.str() + "/assets/mod/asms"});
    EXPECT_TRUE(has(fixed.out, "did you mean `mod:block/anidemo@open` without `.json`?"))
        << fixed.out;
}

TEST(Advice, ASuggestedLocationWhoseArmatureLacksTheClipSaysSo) {
    testing::TempDir dir("advice-no-clip");
    dir.write("assets/mod/models/block/box.json", kOneElementModel);
    dir.write("assets/mod/armatures/block/box.json", kArmature);
    dir.write("assets/mod/asms/block/box.json", state_machine(R"("shut": "mod:/block/box@shut")"));
    const auto run = run_armlint({"check", dir.str() + "/assets/mod/asms"});
    EXPECT_FALSE(has(run.out, "did you mean `mod:block/box@shut`")) << run.out;
    EXPECT_TRUE(has(run.out, "is the armature meant, but it has no clip `shut`")) << run.out;
}

TEST(Advice, AClipTheArmatureLacksListsItsClipsWithSpaces) {
    testing::TempDir dir("advice-clip-list");
    dir.write("assets/mod/models/block/box.json", kOneElementModel);
    dir.write("assets/mod/armatures/block/box.json", kArmature);
    dir.write("assets/mod/asms/block/box.json", state_machine(R"("x": "mod:block/box@zzzz")"));
    const auto run = run_armlint({"check", dir.str() + "/assets/mod/asms"});
    EXPECT_TRUE(has(run.out, "has no clip `zzzz`")) << run.out;
    EXPECT_TRUE(has(run.out, "help: its clips are `open`\n")) << run.out;
}

TEST(Advice, M601NeverSuggestsMovingOntoAnArmatureThatExists) {
    // Botania: armatures/block/x.json has no model; models/item/x.json has its own armature.
    testing::TempDir dir("advice-m601");
    dir.write("assets/mod/models/item/lexicon.json", kOneElementModel);
    dir.write("assets/mod/armatures/item/lexicon.json", kArmature);
    dir.write("assets/mod/armatures/block/lexicon.json", kArmature);
    const auto run = run_armlint({"check", dir.str()});
    EXPECT_TRUE(has(run.out, "warning[M601]")) << run.out;
    EXPECT_FALSE(has(run.out, "Move the armature")) << run.out;
    EXPECT_TRUE(has(run.out, "already has its armature, `armatures/item/lexicon.json`")) << run.out;
    // Without the other armature, moving is the advice.
    std::filesystem::remove(dir.path() / "assets/mod/armatures/item/lexicon.json");
    const auto alone = run_armlint({"check", dir.str()});
    EXPECT_TRUE(has(alone.out, "Move the armature to `armatures/item/lexicon.json`")) << alone.out;
}

TEST(Advice, ABuiltinParentIsNotSomethingAssetsCanSupply) {
    testing::TempDir dir("advice-builtin");
    dir.write("assets/mod/models/item/sword.json", R"({"parent": "builtin/entity"})");
    dir.write("assets/mod/armatures/item/sword.json", kArmature);
    const auto run = run_armlint({"check", "--severity", "info", dir.str()});
    EXPECT_TRUE(has(run.out, "info[M603]")) << run.out;
    EXPECT_TRUE(has(run.out, "which the game makes in code")) << run.out;
    EXPECT_FALSE(has(run.out, "--assets DIR")) << run.out;
    // A vanilla parent still gets the --assets advice.
    dir.write("assets/mod/models/item/sword.json", R"({"parent": "block/cube_all"})");
    const auto vanilla = run_armlint({"check", "--severity", "info", dir.str()});
    EXPECT_TRUE(has(vanilla.out, "--assets DIR")) << vanilla.out;
}

TEST(Advice, AMissingTypeIsAWarningBecauseForgeNeverReadsIt) {
    testing::TempDir dir("advice-type");
    const std::string file = dir.write(
        "a.json",
        R"({"joints": {"lid": {"0": [1.0]}}, "clips": {"open": {"loop": true, "joint_clips": )"
        R"({"lid": [{"variable": "offset_y", "interpolation": "linear", "samples": [0, 1]}, )"
        R"({"variable": "offset_x", "type": "uniform", "samples": [0, 1]}]}, "events": {}}}})");
    const auto run = run_armlint({"check", file});
    EXPECT_TRUE(has(run.out, "warning[V411]: the variable clip has no `type`")) << run.out;
    EXPECT_TRUE(has(run.out, "Forge never reads `type`")) << run.out;
    // The other missing key keeps K103, with the note of its own field only.
    EXPECT_TRUE(has(run.out, "error[K103]: the variable clip has no `interpolation`")) << run.out;
    EXPECT_TRUE(has(run.out,
                    "note: Gson leaves `interpolation` null: every evaluation of this "
                    "joint clip throws NullPointerException."))
        << run.out;
    EXPECT_FALSE(has(run.out, "no `joints` fails at bake")) << run.out;
    // --fix adds the type, what Forge reads anyway.
    const auto fix = run_armlint({"check", "--fix", "--diff", file});
    EXPECT_TRUE(has(fix.out, "\"type\": \"uniform\"")) << fix.out;
}

TEST(Advice, AMissingStateMachineKeySaysWhatForgeLogs) {
    testing::TempDir dir("advice-asm-key");
    const std::string file =
        dir.write("m.json", R"({"parameters": {}, "clips": {"idle": "#identity"}, )"
                            R"("states": ["idle"], "start_state": "idle"})");
    const auto run = run_armlint({"check", file});
    EXPECT_TRUE(has(run.out, "error[K103]")) << run.out;
    EXPECT_TRUE(has(run.out, "Animation State Machine should contain \\\"transitions\\\" key.") ||
                has(run.out, "Animation State Machine should contain \"transitions\" key."))
        << run.out;
}

TEST(Advice, CountsReadAsEnglish) {
    testing::TempDir dir("advice-plural");
    dir.write("assets/mod/models/block/box.json", kOneElementModel);
    dir.write("assets/mod/armatures/block/box.json",
              R"({"joints": {"lid": {"3": [1.0]}}, "clips": {"open": {"loop": true, )"
              R"("joint_clips": {}, "events": {}}}})");
    const auto run = run_armlint({"check", dir.str()});
    EXPECT_TRUE(has(run.out, "names element 3, but the model has 1 element")) << run.out;
    EXPECT_TRUE(has(run.out, "the model has 1 element here")) << run.out;
    EXPECT_FALSE(has(run.out, "1 elements")) << run.out;
}

TEST(Advice, ATransitionThatThrowsIsSaidInOrder) {
    // The crusher sample's `stopping` fires `!transition:closed` with no edge to it.
    const auto run = run_armlint({"sample", "samples/pack/assets/asmpack/asms/block/crusher.json",
                                  "--state", "stopping", "--param", "cycle_length=1", "--param",
                                  "click_time=1", "--poll", "0.5:1.5"});
    EXPECT_EQ(run.exit_code, 1) << run.out << run.err;
    EXPECT_TRUE(has(run.out, "transition to closed throws")) << run.out;
    EXPECT_FALSE(has(run.out, "transition throws to")) << run.out;
    EXPECT_TRUE(has(run.err,
                    "Forge throws IllegalArgumentException: no transition from current "
                    "clip \"stopping\" to the clip \"closed\" found.\n"))
        << run.err;
    EXPECT_FALSE(has(run.err, "found.:")) << run.err;
}

TEST(Advice, SampleElementsShowsOnlyTheModelsElementsAndSaysWhichIndexNamesNone) {
    testing::TempDir dir("advice-elements");
    dir.write("assets/mod/models/block/box.json",
              R"({"elements": [{"from": [0, 0, 0], "to": [8, 8, 8]}, )"
              R"({"from": [8, 8, 8], "to": [16, 16, 16]}]})");
    const std::string armature = dir.write(
        "assets/mod/armatures/block/box.json",
        R"({"joints": {"lid": {"1": [1.0], "14": [1.0]}}, "clips": {"open": {"loop": true, )"
        R"("joint_clips": {"lid": [{"variable": "offset_y", "type": "uniform", )"
        R"("interpolation": "linear", "samples": [0, 1]}]}, "events": {}}}})");
    const auto json =
        run_armlint({"sample", armature, "--elements", "--at", "0.5", "--format", "json"});
    EXPECT_EQ(json.exit_code, 0) << json.err;
    EXPECT_TRUE(has(json.out, "\"index\":1,")) << json.out;
    EXPECT_FALSE(has(json.out, "\"index\":14")) << json.out;
    EXPECT_TRUE(has(json.err, "element 14 is not in the model")) << json.err;
    EXPECT_TRUE(has(json.err, "which has 2 elements (0-1)")) << json.err;
    // Without a model (standard input, no name), the note says the indices are unchecked.
    const auto piped =
        run_armlint({"sample", "-", "--elements", "--at", "0.5"}, testing::read_file(armature));
    EXPECT_EQ(piped.exit_code, 0) << piped.err;
    EXPECT_TRUE(has(piped.err, "not checked against a model")) << piped.err;
}

TEST(Advice, M602CarriesTheJointsElementPointer) {
    testing::TempDir dir("advice-m602");
    dir.write("assets/mod/models/block/box.json", kOneElementModel);
    dir.write("assets/mod/armatures/block/box.json",
              R"({"joints": {"chamber": {"0": [1.0], "1": [1.0]}}, "clips": {"open": )"
              R"({"loop": true, "joint_clips": {}, "events": {}}}})");
    for (const char* format : {"json", "sarif"}) {
        const auto run = run_armlint({"check", "--format", format, dir.str()});
        EXPECT_TRUE(has(run.out, "/joints/chamber/1")) << format << "\n" << run.out;
    }
}

}  // namespace
}  // namespace armlint
