// The hovers that evaluate or resolve (lsp/value_hover.hpp), in process.
#include <gtest/gtest.h>

#include <map>

#include "lsp/value_hover.hpp"

namespace armlint::lsp {
namespace {

constexpr std::string_view kArmature =
    R"({"joints": {"lid": {"0": [1.0]}}, "clips": {"open": {"loop": true, "joint_clips": {"lid": )"
    R"([{"variable": "angle", "type": "uniform", "interpolation": "linear", "samples": [0, 90]}]}, )"
    R"("events": {}}}})";

TEST(LspValueHover, AJointClipEntrySampledAsForgeSamplesIt) {
    const Cursor c = cursor_at(kArmature, kArmature.find("\"lid\": [") + 1);
    const std::optional<std::string> table = joint_clip_hover(kArmature, c);
    ASSERT_TRUE(table);
    EXPECT_NE(table->find("| t | angle |"), std::string::npos) << *table;
    EXPECT_NE(table->find("| 0.25 | 45 |"), std::string::npos) << *table;
    EXPECT_NE(table->find("| 0.5 | 90 |"), std::string::npos) << *table;
    EXPECT_NE(table->find("| 1 | 0 |"), std::string::npos) << *table;  // looping: back to 0
    // The joint's own entry under `joints` is no joint clip.
    EXPECT_FALSE(joint_clip_hover(kArmature, cursor_at(kArmature, kArmature.find("\"lid\"") + 1)));
}

TEST(LspValueHover, AnAsmReferenceSaysWhichClipItResolvesTo) {
    const std::string asm_path = "/p/assets/mod/asms/block/chest.json";
    const std::string text =
        R"({"clips": {"a": "mod:block/chest@open", "b": "mod:block/chest@shut", "c": "mod:block/none@x"}})";
    const TextOf files = [](const std::string& path) -> std::shared_ptr<const std::string> {
        if (path != "/p/assets/mod/armatures/block/chest.json") return nullptr;
        return std::make_shared<const std::string>(kArmature);
    };
    auto hover = [&](std::string_view marker) {
        return clip_reference_hover(asm_path, cursor_at(text, text.find(marker) + 1), files);
    };
    const auto open = hover("mod:block/chest@open");
    ASSERT_TRUE(open);
    EXPECT_EQ(*open,
              "The clip `open` of `assets/mod/armatures/block/chest.json` (loop: true), "
              "animating `lid`.");
    const auto shut = hover("mod:block/chest@shut");
    ASSERT_TRUE(shut);
    EXPECT_NE(shut->find("has no clip `shut`"), std::string::npos) << *shut;
    const auto none = hover("mod:block/none@x");
    ASSERT_TRUE(none);
    EXPECT_NE(none->find("No armature `assets/mod/armatures/block/none.json`"), std::string::npos);
}

}  // namespace
}  // namespace armlint::lsp
