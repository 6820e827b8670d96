// `armlint sample ASM` through the real binary, on the asmdemo sample pack.
#include <gtest/gtest.h>

#include "support/process.hpp"

namespace armlint {
namespace {

using testing::run_armlint;

const std::string kAsm = "samples/pack/assets/asmdemo/asms/block/fan.json";
const std::string kArmature = "samples/pack/assets/asmdemo/armatures/block/fan.json";

// A state machine that check_file cannot build makes sample refuse the file with "could not be
// built": that is the regression these tests exist to catch, so no test skips on it.
void expect_built(const testing::ProcessResult& run) {
    EXPECT_EQ(run.err.find("could not be built"), std::string::npos) << run.err;
}

// Issue #12, "done when": the state `idle` is ["apply", "asmdemo:block/fan@idle",
// ["/", "#cycle_length"]] with cycle_length 1, so it prints exactly the armature clip's sample.
TEST(SampleAsmCli, AStateThatPlaysAClipUnchangedPrintsTheClipsSample) {
    const std::vector<std::string> common = {"--at", "0,0.25,0.5,0.875", "--poll", "0.5:0.8",
                                             "--matrix"};
    std::vector<std::string> state = {"sample", kAsm, "--state", "idle"};
    state.insert(state.end(), common.begin(), common.end());
    std::vector<std::string> direct = {"sample", kArmature, "--clip", "idle"};
    direct.insert(direct.end(), common.begin(), common.end());
    const auto through_state = run_armlint(state);
    expect_built(through_state);
    const auto clip = run_armlint(direct);
    ASSERT_EQ(clip.exit_code, 0) << clip.err;
    EXPECT_EQ(through_state.exit_code, 0) << through_state.err;
    EXPECT_NE(through_state.out.find(clip.out), std::string::npos) << "clip:\n"
                                                                   << clip.out << "\nstate:\n"
                                                                   << through_state.out;
    EXPECT_NE(through_state.out.find("!transition:spinning"), std::string::npos);
}

TEST(SampleAsmCli, UnknownStatesAndMissingParametersAreReported) {
    const auto unknown = run_armlint({"sample", kAsm, "--state", "nope"});
    expect_built(unknown);
    EXPECT_EQ(unknown.exit_code, 2);
    EXPECT_NE(unknown.err.find("its states are: idle, spinning, stopped"), std::string::npos)
        << unknown.err;
    // A parameter the state's tree reads from the mod's code: said once, before sampling.
    const auto missing = run_armlint({"sample", kAsm, "--state", "spinning", "--poll", "0:1"});
    EXPECT_EQ(missing.exit_code, 2);
    EXPECT_TRUE(missing.out.empty()) << missing.out;
    EXPECT_EQ(missing.err,
              "armlint: state `spinning` needs the parameter click_time, which the mod's code "
              "supplies: give --param click_time=VALUE (Forge throws \"Couldn't resolve "
              "parameter value\" without it)\n");
    // `idle` reads only the file's own cycle_length: nothing is needed.
    EXPECT_EQ(run_armlint({"sample", kAsm, "--state", "idle"}).exit_code, 0);
    const auto supplied = run_armlint(
        {"sample", kAsm, "--state", "spinning", "--param", "click_time=2.5", "--poll", "2:3"});
    EXPECT_EQ(supplied.exit_code, 0) << supplied.err;
    EXPECT_NE(supplied.out.find("spun_up"), std::string::npos) << supplied.out;
}

TEST(SampleAsmCli, AParamTheAsmNeverReadsIsAUsageError) {
    const auto unknown = run_armlint({"sample", kAsm, "--state", "idle", "--param", "click_tme=1"});
    EXPECT_EQ(unknown.exit_code, 2);
    EXPECT_TRUE(unknown.out.empty()) << unknown.out;
    EXPECT_NE(unknown.err.find("--param click_tme: " + kAsm +
                               " reads no parameter `click_tme` from the mod's code; the ones "
                               "it reads from the mod's code are: click_time"),
              std::string::npos)
        << unknown.err;
    // A name of the file's own `parameters`: Forge reads the file's value, never the mod's.
    const auto shadowed =
        run_armlint({"sample", kAsm, "--state", "idle", "--param", "cycle_length=2"});
    EXPECT_EQ(shadowed.exit_code, 2);
    EXPECT_NE(shadowed.err.find("defines `cycle_length` in its `parameters`"), std::string::npos)
        << shadowed.err;
}

TEST(SampleAsmCli, JointsAreThoseOfThePlayedArmature) {
    const auto unknown = run_armlint({"sample", kAsm, "--state", "idle", "--joint", "nope"});
    expect_built(unknown);
    EXPECT_EQ(unknown.exit_code, 2);
    EXPECT_TRUE(unknown.out.empty()) << unknown.out;
    EXPECT_NE(unknown.err.find("its joints are: post, blades"), std::string::npos) << unknown.err;
    const auto post = run_armlint({"sample", kAsm, "--state", "idle", "--joint", "post"});
    EXPECT_EQ(post.exit_code, 0) << post.err;
    EXPECT_NE(post.out.find("post.offset_y"), std::string::npos) << post.out;
}

TEST(SampleAsmCli, AsmAndArmatureOptionsDoNotMix) {
    const auto clip = run_armlint({"sample", kAsm, "--clip", "idle"});
    EXPECT_EQ(clip.exit_code, 2);
    EXPECT_NE(clip.err.find("--state NAME, not --clip"), std::string::npos) << clip.err;
    const auto state = run_armlint({"sample", kArmature, "--state", "idle"});
    EXPECT_EQ(state.exit_code, 2);
    EXPECT_NE(state.err.find("--state and --param are for animation state machines"),
              std::string::npos)
        << state.err;
}

}  // namespace
}  // namespace armlint
