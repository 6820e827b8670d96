// Every source of a `!transition:` event through the real binary (A717): armature events reached
// through `apply` and both sides of a `slerp`, and the event of a `trigger_positive`, each checked
// against the edges of every state that can fire it; and `sample` agrees that Forge throws there.
#include <gtest/gtest.h>
#include <rapidjson/document.h>

#include <filesystem>

#include "support/process.hpp"

namespace armlint {
namespace {

using testing::run_armlint;

constexpr const char* kCrusher = "samples/pack/assets/asmpack/asms/block/crusher.json";

struct Finding {
    int line = 0;
    int column = 0;
    std::string message, note;
};

std::vector<Finding> a717_of(const std::string& target) {
    const auto run = run_armlint({"check", "--format", "json", target});
    rapidjson::Document doc;
    doc.Parse(run.out.c_str());
    std::vector<Finding> out;
    if (doc.HasParseError()) return out;
    for (const auto& file : doc["files"].GetArray()) {
        for (const auto& d : file["diagnostics"].GetArray()) {
            if (std::string(d["code"].GetString()) != "A717") continue;
            out.push_back({d["line"].GetInt(), d["column"].GetInt(), d["message"].GetString(),
                           d.HasMember("note") ? d["note"].GetString() : ""});
        }
    }
    return out;
}

TEST(AsmEvents, TriggerAndSlerpEventsNeedTheirEdges) {
    const std::vector<Finding> found = a717_of(kCrusher);
    ASSERT_EQ(found.size(), 2u) << run_armlint({"check", kCrusher}).out;
    // stopping's trigger_positive fires `!transition:closed` without a stopping -> closed edge.
    EXPECT_EQ(found[0].line, 10);
    EXPECT_EQ(found[0].column, 82);
    EXPECT_NE(found[0].message.find("state `stopping` fires the trigger_positive event "
                                    "`!transition:closed`, which needs a transition from "
                                    "`stopping` to `closed`"),
              std::string::npos)
        << found[0].message;
    // Whether it fires depends on the parameter the mod's code supplies.
    EXPECT_NE(found[0].note.find("depends on `#click_time`, which the mod's code supplies"),
              std::string::npos)
        << found[0].note;
    // opening's slerp plays chest@open as its `to` side, whose event needs opening -> closed.
    // `held` (a slerp held at 0.5), `never` (a trigger_positive whose time is the constant 1,
    // never negative) and `starting` (its edge is listed) fire nothing wrong.
    EXPECT_EQ(found[1].line, 11);
    EXPECT_NE(found[1].message.find("state `opening` plays `asmpack:block/chest@open`"),
              std::string::npos)
        << found[1].message;
    // Its events follow the slerp's input only (the progress blends the pose, not the events).
    EXPECT_NE(found[1].note.find("depends on `#cycle_length`, which"), std::string::npos)
        << found[1].note;
}

TEST(AsmEvents, SampleThrowsWhereCheckReportsTheTriggerEvent) {
    const auto run =
        run_armlint({"sample", kCrusher, "--state", "stopping", "--param", "cycle_length=1",
                     "--param", "click_time=1", "--poll", "0.5:1.5"});
    EXPECT_EQ(run.exit_code, 1) << run.out << run.err;
    EXPECT_NE(run.err.find("no transition from current clip \"stopping\" to the clip \"closed\""),
              std::string::npos)
        << run.err;
    // Named like every other command's errors.
    EXPECT_NE(run.err.find("armlint: Forge throws IllegalArgumentException: no transition"),
              std::string::npos)
        << run.err;
    EXPECT_EQ(run.err.find("\nerror: "), std::string::npos) << run.err;
}

TEST(AsmEvents, BlockCrushersStoppingEventIsAnError) {
    const std::string corpus = std::string(ARMLINT_SHARED_DIR) + "/corpus";
    const std::string file =
        corpus +
        "/thilokru__Big-Capacitors-Mod/resources/assets/big_capacitors/asms/block/"
        "blockCrusher.json";
    if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " is not here";
    const std::vector<Finding> found = a717_of(file);
    ASSERT_EQ(found.size(), 1u);
    EXPECT_EQ(found[0].line, 11);
    EXPECT_NE(found[0].message.find("state `stopping` fires the trigger_positive event "
                                    "`!transition:default`"),
              std::string::npos)
        << found[0].message;
}

}  // namespace
}  // namespace armlint
