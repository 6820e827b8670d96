// State machines through the real binary: asms/ folders are walked, the configuration's
// `asm-parameters` turns undefined parameters into errors, and a `<model>@<clip>` that misses by
// a known mistake (a leading `/`, `.json`, a blockstate variant, a one-letter namespace, a B3D
// model) says what Forge looks up and what was meant.
#include <gtest/gtest.h>

#include "support/fixtures.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace armlint {
namespace {

using testing::run_armlint;

constexpr const char* kModel = testing::kOneElementModel;
constexpr const char* kArmature = testing::kLidArmature;
std::string asm_with_clips(const std::string& clips) {
    return testing::state_machine(clips);
}

TEST(AsmCli, AsmsFoldersAreWalkedAndCountedOnThePackLine) {
    testing::TempDir dir("asm-walk");
    dir.write("assets/mod/models/block/box.json", kModel);
    dir.write("assets/mod/armatures/block/box.json", kArmature);
    dir.write("assets/mod/asms/block/box.json", asm_with_clips(R"("open": "mod:block/box@open")"));
    const auto run = run_armlint({"check", dir.str()});
    EXPECT_EQ(run.exit_code, 0) << run.out << run.err;
    EXPECT_NE(run.out.find("pack: 1 armature, 1 state machine, 1 model read"), std::string::npos)
        << run.out;
}

TEST(AsmCli, DeclaredAsmParametersMakeTheOthersErrors) {
    testing::TempDir dir("asm-params");
    const std::string file = dir.write(
        "m.json", R"({"parameters": {}, "clips": {"idle": ["apply", "#identity", ["-/", )"
                  R"("#click_time", "#cycle_lenght"]]}, "states": ["idle"], "transitions": {}, )"
                  R"("start_state": "idle"})");
    const auto undeclared = run_armlint(
        {"check", "--format", "concise", "--severity", "info", file}, "", {}, dir.str());
    EXPECT_EQ(undeclared.exit_code, 0) << undeclared.out;
    EXPECT_NE(undeclared.out.find("info[A711]: `#click_time`, `#cycle_lenght` are not defined"),
              std::string::npos)
        << undeclared.out;
    dir.write("armlint.toml", "asm-parameters = [\"click_time\", \"cycle_length\"]\n");
    const auto declared = run_armlint({"check", "--format", "concise", file}, "", {}, dir.str());
    EXPECT_EQ(declared.exit_code, 1) << declared.out;
    EXPECT_NE(declared.out.find("error[A712]: `#cycle_lenght` is defined neither"),
              std::string::npos)
        << declared.out;
    EXPECT_EQ(declared.out.find("click_time`"), std::string::npos) << declared.out;
    const auto text = run_armlint({"check", file}, "", {}, dir.str());
    EXPECT_NE(text.out.find("did you mean `cycle_length`?"), std::string::npos) << text.out;
    const auto settings = run_armlint({"check", "--show-settings"}, "", {}, dir.str());
    EXPECT_NE(settings.out.find("asm-parameters = [\"click_time\", \"cycle_length\"]"),
              std::string::npos)
        << settings.out;
}

TEST(AsmCli, NearMissReferencesSayWhatWasMeant) {
    testing::TempDir dir("asm-misses");
    dir.write("assets/mod/models/block/box.json", kModel);
    dir.write("assets/mod/armatures/block/box.json", kArmature);
    dir.write("assets/mod/asms/block/box.json",
              asm_with_clips(R"("a": "mod:/block/box@open", "b": "mod:block/box.json@open", )"
                             R"("c": "mod:block/box#facing=north@open", "d": "x:block/box@open", )"
                             R"("e": "mod:block/box@opn", "f": "mod:block/box.b3d@main", )"
                             R"("g": "mod:block/box.b3d@open", "h": "mod:block/BOX@open")"));
    const auto run = run_armlint({"check", dir.str() + "/assets/mod/asms"});
    EXPECT_EQ(run.exit_code, 1) << run.out;
    for (const char* expected : {
             "did you mean `mod:block/box@open` without the leading `/`?",
             "did you mean `mod:block/box@open` without `.json`?",
             "a location with `#` names a blockstate variant",
             // One letter before ':' is no namespace: minecraft:block/box.
             "there is no armature `assets/minecraft/armatures/block/box.json`",
             "did you mean `mod:block/box@open` (`x:` is one letter, which Forge reads as the "
             "`minecraft` namespace)?",
             "the armature `assets/mod/armatures/block/box.json` has no clip `opn`",
             "did you mean `open`?",
             "a B3D model's only clip is `main`",
         }) {
        EXPECT_NE(run.out.find(expected), std::string::npos) << expected << "\n" << run.out;
    }
    // `f` (B3D `main`) and `h` (upper case is lower-cased, and the file is lower case) resolve.
    EXPECT_EQ(run.out.find("/clips/f"), std::string::npos) << run.out;
    EXPECT_EQ(run.out.find("/clips/h"), std::string::npos) << run.out;
}

TEST(AsmCli, AnAsmUnderArmaturesIsCheckedAsAnAsm) {
    testing::TempDir dir("asm-in-armatures");
    const std::string file = dir.write(
        "assets/mod/armatures/machine.json",
        R"({"parameters": {}, "clips": {"idle": "#rest"}, "states": ["idle"], "transitions": {},)"
        R"( "start_state": "idle"})");
    const auto run = run_armlint({"check", "--format", "concise", "--severity", "info", file});
    EXPECT_EQ(run.exit_code, 1) << run.out;
    EXPECT_NE(run.out.find("info[S011]: this is an animation state machine, not an armature; it "
                           "is checked as one"),
              std::string::npos)
        << run.out;
    EXPECT_NE(run.out.find("error[A710]: `#rest` names no clip of this file"), std::string::npos)
        << run.out;
    EXPECT_EQ(run.out.find("M601"), std::string::npos) << "an ASM has no model: " << run.out;
}

}  // namespace
}  // namespace armlint
