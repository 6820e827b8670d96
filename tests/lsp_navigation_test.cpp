// Go to definition and the outline (lsp/navigation.hpp), in process, over texts in memory.
#include <gtest/gtest.h>

#include <fstream>
#include <map>

#include "lsp/navigation.hpp"
#include "lsp/references.hpp"
#include "support/temp_dir.hpp"

namespace armlint::lsp {
namespace {

constexpr std::string_view kAsm =
    R"({"parameters": {"cycle": ["/", "#length"]},
 "clips": {"closed": "mod:block/chest@shut", "moving": ["apply", "#closed", "#cycle"]},
 "states": ["closed", "moving"],
 "transitions": {"closed": "moving"},
 "start_state": "closed"})";
constexpr std::string_view kArmature =
    R"({"joints": {"lid": {"1": [1.0]}}, "clips": {"shut": {"loop": false,
 "joint_clips": {"lid": []}, "events": {}}}})";
constexpr std::string_view kModel = R"({"elements": [{"from": [0, 0, 0]}, {"from": [1, 1, 1]}]})";

const std::string kAsmPath = "/p/assets/mod/asms/block/chest.json";
const std::string kArmaturePath = "/p/assets/mod/armatures/block/chest.json";
const std::string kModelPath = "/p/assets/mod/models/block/chest.json";

TextOf files() {
    return [](const std::string& path) -> std::shared_ptr<const std::string> {
        static const std::map<std::string, std::string> texts = {
            {kArmaturePath, std::string(kArmature)}, {kModelPath, std::string(kModel)}};
        const auto it = texts.find(path);
        return it == texts.end() ? nullptr : std::make_shared<const std::string>(it->second);
    };
}

std::optional<Place> definition_of(std::string_view text, const std::string& path, FileKind kind,
                                   std::string_view marker, std::size_t into = 2) {
    return definition_at(path, text, kind, text.find(marker) + into, files());
}

TEST(LspNavigation, AnAsmsNamesLeadToTheirDefinitions) {
    const auto clip = definition_of(kAsm, kAsmPath, FileKind::state_machine, "mod:block");
    ASSERT_TRUE(clip);
    EXPECT_EQ(clip->path, kArmaturePath);
    EXPECT_EQ(clip->begin, kArmature.find("\"shut\""));
    const auto own_clip = definition_of(kAsm, kAsmPath, FileKind::state_machine, "#closed");
    ASSERT_TRUE(own_clip);
    EXPECT_EQ(own_clip->path, kAsmPath);
    EXPECT_EQ(own_clip->begin, kAsm.find("\"closed\": \"mod"));
    const auto parameter = definition_of(kAsm, kAsmPath, FileKind::state_machine, "#cycle");
    ASSERT_TRUE(parameter);
    EXPECT_EQ(parameter->begin, kAsm.find("\"cycle\""));
    const auto state = definition_of(kAsm, kAsmPath, FileKind::state_machine, "\"moving\"}");
    ASSERT_TRUE(state);
    EXPECT_EQ(state->begin, kAsm.find("\"moving\"]"));
    EXPECT_FALSE(definition_of(kAsm, kAsmPath, FileKind::state_machine, "#length"));
}

TEST(LspNavigation, AnArmaturesIndicesAndJointNamesLeadToTheirDefinitions) {
    const auto element = definition_of(kArmature, kArmaturePath, FileKind::armature, "\"1\"", 1);
    ASSERT_TRUE(element);
    EXPECT_EQ(element->path, kModelPath);
    EXPECT_EQ(element->begin, kModel.find("{\"from\": [1"));
    const auto joint = definition_of(kArmature, kArmaturePath, FileKind::armature, "\"lid\": []");
    ASSERT_TRUE(joint);
    EXPECT_EQ(joint->path, kArmaturePath);
    EXPECT_EQ(joint->begin, kArmature.find("\"lid\""));
}

TEST(LspNavigation, TheOutlineHasClipsJointsParametersAndStates) {
    const std::vector<Symbol> asm_symbols = document_symbols(kAsm, FileKind::state_machine);
    ASSERT_EQ(asm_symbols.size(), 3u);
    EXPECT_EQ(asm_symbols[1].name, "clips");
    ASSERT_EQ(asm_symbols[1].children.size(), 2u);
    EXPECT_EQ(asm_symbols[1].children[1].name, "moving");
    EXPECT_EQ(asm_symbols[2].name, "states");
    ASSERT_EQ(asm_symbols[2].children.size(), 2u);
    EXPECT_EQ(asm_symbols[2].children[0].name, "closed");
    const std::vector<Symbol> armature = document_symbols(kArmature, FileKind::armature);
    ASSERT_EQ(armature.size(), 2u);
    EXPECT_EQ(armature[0].children.at(0).name, "lid");
    EXPECT_EQ(armature[1].children.at(0).name, "shut");
    EXPECT_LE(armature[1].begin, armature[1].children[0].begin);
    EXPECT_GE(armature[1].end, armature[1].children[0].end);
}

std::vector<std::size_t> begins(const std::vector<Place>& places) {
    std::vector<std::size_t> out;
    for (const Place& p : places)
        out.push_back(p.begin);
    return out;
}

TEST(LspReferences, AnAsmsClipsParametersAndStates) {
    auto refs = [&](std::string_view marker, bool declaration, std::size_t into = 2) {
        return begins(references_at(kAsmPath, kAsm, FileKind::state_machine,
                                    kAsm.find(marker) + into, declaration, files()));
    };
    const std::size_t key = kAsm.find("\"closed\": \"mod");
    const std::size_t use = kAsm.find("\"#closed\"");
    EXPECT_EQ(refs("\"closed\": \"mod", true), (std::vector<std::size_t>{key, use}));
    EXPECT_EQ(refs("#closed", false), (std::vector<std::size_t>{use}));
    EXPECT_EQ(refs("\"cycle\"", false), (std::vector<std::size_t>{kAsm.find("\"#cycle\"")}));
    // A state: its entry in states, its transitions and the start state.
    const auto state = refs("\"closed\", \"moving\"]", true);
    EXPECT_EQ(state, (std::vector<std::size_t>{kAsm.find("\"closed\", \"moving\"]"),
                                               kAsm.find("\"closed\": \"moving\""),
                                               kAsm.rfind("\"closed\"")}));
}

TEST(LspReferences, AnArmaturesJointsAndItsClipsInThePacksAsms) {
    testing::TempDir dir("lsp-references");
    const std::string armature =
        dir.write("assets/mod/armatures/block/chest.json", std::string(kArmature));
    const std::string machine =
        R"({"clips": {"a": "mod:block/chest@shut", "b": "mod:block/chest@other"}})";
    const std::string asm_path = dir.write("assets/mod/asms/block/chest.json", machine);
    const TextOf disk = [](const std::string& path) -> std::shared_ptr<const std::string> {
        std::ifstream in(path);
        return std::make_shared<const std::string>(std::istreambuf_iterator<char>(in),
                                                   std::istreambuf_iterator<char>());
    };
    const auto clip = references_at(armature, kArmature, FileKind::armature,
                                    kArmature.find("\"shut\"") + 1, false, disk);
    ASSERT_EQ(clip.size(), 1u);
    EXPECT_EQ(clip[0].path, asm_path);
    EXPECT_EQ(clip[0].begin, machine.find("\"mod:block/chest@shut\""));
    const auto joint = references_at(armature, kArmature, FileKind::armature,
                                     kArmature.find("\"lid\"") + 1, true, disk);
    EXPECT_EQ(begins(joint),
              (std::vector<std::size_t>{kArmature.find("\"lid\""), kArmature.find("\"lid\": []")}));
}

}  // namespace
}  // namespace armlint::lsp
