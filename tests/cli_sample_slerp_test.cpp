// `armlint sample ASM --state` on states that blend (slerp) through the real binary: every joint's
// TRSRTransformation slerped as Forge does, in the table, CSV and JSON, and the corpus's slerp
// states sample without "not evaluated".
#include <gtest/gtest.h>
#include <rapidjson/document.h>

#include <filesystem>

#include "support/process.hpp"

namespace armlint {
namespace {

using testing::run_armlint;

constexpr const char* kCrusher = "samples/pack/assets/asmpack/asms/block/crusher.json";

// `opening` slerps `closed` (the identity) to chest@open by t - click_time: at t = 0.75 with
// click_time 0.5 the progress is 0.25 of a 60-degree turn about x (the lid at clip time 0.75),
// 15 degrees: cos 15° = 0.9659258, sin 15° = 0.25881904; the translation is a quarter of the
// turn's about the pivot (0.5, 0.875, 0.5).
std::vector<std::string> opening_args(const std::string& format) {
    return {"sample",  kCrusher,         "--state", "opening",   "--param",  "cycle_length=1",
            "--param", "click_time=0.5", "--at",    "0.25,0.75", "--format", format};
}

TEST(SampleSlerpCli, TheTableShowsEachJointsBlendedTransformation) {
    const auto run = run_armlint(opening_args("table"));
    EXPECT_EQ(run.exit_code, 0) << run.out << run.err;
    EXPECT_NE(run.out.find("plays: a slerp blend"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("blend (slerp): each joint's transformation"), std::string::npos)
        << run.out;
    EXPECT_NE(run.out.find("0.9659258  -0.25881904   0.21762818"), std::string::npos) << run.out;
    EXPECT_EQ((run.out + run.err).find("not evaluated"), std::string::npos) << run.out << run.err;
}

TEST(SampleSlerpCli, JsonAndCsvCarryTheSameMatrices) {
    const auto json = run_armlint(opening_args("json"));
    ASSERT_EQ(json.exit_code, 0) << json.err;
    rapidjson::Document doc;
    doc.Parse(json.out.c_str());
    ASSERT_FALSE(doc.HasParseError()) << json.out;
    EXPECT_TRUE(doc["plays"].IsNull());
    EXPECT_TRUE(doc["armature"].IsNull());
    const auto& blend = doc["blend"];
    ASSERT_EQ(blend.Size(), 2u);
    // At 0.25 the progress is clamped to 0: the identity (decomposed and rebuilt exactly here).
    const auto& at_quarter = blend[0]["joints"][0]["matrix"];
    EXPECT_EQ(at_quarter[0].GetDouble(), 1.0);
    EXPECT_EQ(at_quarter[3].GetDouble(), 0.0);
    const auto& lid = blend[1]["joints"][0];
    EXPECT_STREQ(lid["joint"].GetString(), "lid");
    ASSERT_EQ(lid["matrix"].Size(), 16u);
    EXPECT_FLOAT_EQ(static_cast<float>(lid["matrix"][5].GetDouble()), 0.9659258f);
    EXPECT_FLOAT_EQ(static_cast<float>(lid["matrix"][9].GetDouble()), 0.25881904f);
    EXPECT_FLOAT_EQ(static_cast<float>(lid["matrix"][7].GetDouble()), 0.21762818f);
    const auto csv = run_armlint(opening_args("csv"));
    ASSERT_EQ(csv.exit_code, 0) << csv.err;
    EXPECT_NE(csv.out.find("\nstate:opening,0.75,lid,m11,0.9659258\n"), std::string::npos)
        << csv.out;
    EXPECT_NE(csv.out.find("\nstate:opening,0.75,lid,m13,0.21762818\n"), std::string::npos)
        << csv.out;
}

TEST(SampleSlerpCli, JointsAreThoseEitherSideAnimates) {
    std::vector<std::string> args = opening_args("csv");
    args.insert(args.end(), {"--joint", "lid"});
    const auto lid = run_armlint(args);
    EXPECT_EQ(lid.exit_code, 0) << lid.err;
    EXPECT_NE(lid.out.find("\nstate:opening,0.75,lid,m11,0.9659258\n"), std::string::npos);
    args.back() = "hinge";
    const auto hinge = run_armlint(args);
    EXPECT_EQ(hinge.exit_code, 2);
    EXPECT_NE(hinge.err.find("no joint `hinge` in the clips state `opening` blends; its joints "
                             "are: lid"),
              std::string::npos)
        << hinge.err;
}

TEST(SampleSlerpCli, TheCorpusSlerpStatesAreEvaluated) {
    const std::string corpus = std::string(ARMLINT_SHARED_DIR) + "/corpus/";
    if (!std::filesystem::is_directory(corpus)) GTEST_SKIP() << corpus << " is not here";
    const char* files[] = {
        "DarkRoleplay__Dark-Roleplay-Medieval/src/main/resources/assets/drpmedieval/asms/block/"
        "simple_chest.json",
        "MinecraftForge__MinecraftForge/src/test/resources/assets/forgedebugmodelanimation/asms/"
        "block/chest.json",
        "AeronicaMC__TestMod/src/main/resources/assets/testmod/asms/block/"
        "edgar_allen_block_lever.json",
        "AeronicaMC__TestMod/src/main/resources/assets/testmod/asms/block/myanim.json"};
    std::size_t states = 0;
    for (const char* file : files) {
        for (const char* state : {"opening", "closing"}) {
            const auto run = run_armlint({"sample", corpus + file, "--state", state, "--param",
                                          "click_time=0", "--at", "0,0.25,0.5,1"});
            EXPECT_EQ(run.exit_code, 0) << file << " " << state << run.err;
            EXPECT_NE(run.out.find("blend (slerp)"), std::string::npos) << file << " " << state;
            EXPECT_EQ((run.out + run.err).find("not evaluated"), std::string::npos)
                << file << " " << state << run.out;
            ++states;
        }
    }
    EXPECT_EQ(states, 8u);  // the corpus's eight slerp clips, one per state
}

}  // namespace
}  // namespace armlint
