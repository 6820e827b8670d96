// A715 through the real binary, without the noise: a missing model is the related location of
// each reference to it (its path, no line), a missing clip points at the armature's clips (not
// its first byte), and the text summary counts repeats of one cause once.
#include <gtest/gtest.h>
#include <rapidjson/document.h>

#include "support/fixtures.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace armlint {
namespace {

using testing::run_armlint;

constexpr const char* kArmature =
    R"({"joints": {"lid": {"0": [1.0]}},
  "clips": {"open": {"loop": true, "joint_clips": {}, "events": {}}}})";

std::string machine(const std::string& clips) {
    return testing::state_machine(clips);
}

TEST(AsmNoise, EachReferenceToAMissingModelNamesTheModel) {
    testing::TempDir dir("asm-noise-model");
    dir.write("assets/mod/armatures/block/lonely.json", kArmature);
    dir.write("assets/mod/asms/block/m.json",
              machine(R"("a": "mod:block/lonely@open", "b": ["apply", "mod:block/lonely@open", 0],)"
                      R"( "c": "mod:block/lonely@shut")"));
    // From the pack's folder the missing model is named as the user would type it.
    const auto json = run_armlint({"check", "--format", "json", "."}, "", {}, dir.str());
    rapidjson::Document doc;
    doc.Parse(json.out.c_str());
    ASSERT_FALSE(doc.HasParseError()) << json.out;
    std::size_t references = 0;
    for (const auto& file : doc["files"].GetArray()) {
        for (const auto& d : file["diagnostics"].GetArray()) {
            if (std::string(d["code"].GetString()) != "A715") continue;
            ++references;
            ASSERT_EQ(d["related"].Size(), 1u);
            const auto& related = d["related"][0];
            EXPECT_STREQ(related["path"].GetString(), "assets/mod/models/block/lonely.json");
            EXPECT_EQ(related["line"].GetUint(), 0u);  // no file, so no line
            EXPECT_STREQ(related["message"].GetString(), "the model Forge looks for");
        }
    }
    EXPECT_EQ(references, 3u);
    const auto text = run_armlint({"check", "."}, "", {}, dir.str());
    EXPECT_NE(text.out.find(" ::: assets/mod/models/block/lonely.json\n"), std::string::npos)
        << text.out;
    // From elsewhere it is the model's real place, not a path that only holds in the pack.
    const auto elsewhere = run_armlint({"check", dir.str()});
    EXPECT_NE(elsewhere.out.find(" ::: " + dir.str() + "/assets/mod/models/block/lonely.json\n"),
              std::string::npos)
        << elsewhere.out;
    EXPECT_EQ(text.out.find("lonely.json:1:1\n"), std::string::npos) << text.out;
    EXPECT_NE(text.out.find("\nA715: 3 references to mod:block/lonely, which has no model\n"),
              std::string::npos)
        << text.out;
    // The armature keeps its own finding (M601): it is what Forge does once the model exists.
    EXPECT_NE(text.out.find("warning[M601]"), std::string::npos);
}

TEST(AsmNoise, AMissingClipPointsAtTheArmaturesClips) {
    testing::TempDir dir("asm-noise-clip");
    dir.write("assets/mod/models/block/box.json",
              R"({"elements": [{"from": [0, 0, 0], "to": [16, 16, 16]}]})");
    dir.write("assets/mod/armatures/block/box.json", kArmature);
    dir.write("assets/mod/asms/block/m.json",
              machine(R"("a": "mod:block/box@shut", "b": "mod:block/box@opne")"));
    const auto text = run_armlint({"check", dir.str()});
    EXPECT_EQ(text.exit_code, 1) << text.out;
    EXPECT_NE(text.out.find("armatures/block/box.json:2:13\n"), std::string::npos) << text.out;
    EXPECT_NE(text.out.find("the armature's clips start here"), std::string::npos);
    EXPECT_NE(text.out.find("= help: did you mean `open`?"), std::string::npos);
    EXPECT_NE(text.out.find("\nA715: 2 references to mod:block/box, whose armature lacks the "
                            "clip\n"),
              std::string::npos)
        << text.out;
    // One reference is no repeat: no summary line for it.
    testing::TempDir single("asm-noise-single");
    single.write("assets/mod/models/block/box.json",
                 R"({"elements": [{"from": [0, 0, 0], "to": [16, 16, 16]}]})");
    single.write("assets/mod/armatures/block/box.json", kArmature);
    single.write("assets/mod/asms/block/m.json", machine(R"("a": "mod:block/box@shut")"));
    const auto one = run_armlint({"check", single.str()});
    EXPECT_EQ(one.out.find("references to"), std::string::npos) << one.out;
}

}  // namespace
}  // namespace armlint
