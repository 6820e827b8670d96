// Completion (lsp/completion.hpp), in process: grammar keys, enumeration values, the file's
// joint and state names, an ASM's #names and the pack's <model>@<clip> references.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "lsp/completion.hpp"
#include "support/temp_dir.hpp"

namespace armlint::lsp {
namespace {

std::vector<std::string> labels(const std::vector<CompletionItem>& items) {
    std::vector<std::string> out;
    for (const CompletionItem& i : items)
        out.push_back(i.label);
    return out;
}

bool has(const std::vector<std::string>& v, const std::string& s) {
    return std::find(v.begin(), v.end(), s) != v.end();
}

// Completions where `|` is in `marked` (the bar itself is taken out).
std::vector<CompletionItem> at_bar(std::string marked, FileKind kind,
                                   const std::vector<PackClip>& clips = {}) {
    const std::size_t at = marked.find('|');
    marked.erase(at, 1);
    return completions(marked, kind, at, clips);
}

TEST(LspCompletion, TheKeysAClipStillLacks) {
    const auto items = at_bar(R"({"clips": {"open": {"loop": true, |}}})", FileKind::armature);
    const auto names = labels(items);
    EXPECT_TRUE(has(names, "joint_clips"));
    EXPECT_TRUE(has(names, "events"));
    EXPECT_FALSE(has(names, "loop"));  // written already
    EXPECT_EQ(items.at(0).new_text, "\"" + items[0].label + "\": ");
    // Typing a key inside its quotes: the whole token is replaced.
    const auto typing = at_bar(R"({"clips": {"open": {"lo|"}}})", FileKind::armature);
    ASSERT_TRUE(has(labels(typing), "loop"));
    EXPECT_EQ(typing[0].begin, std::string(R"({"clips": {"open": {)").size());
}

TEST(LspCompletion, VariablesInterpolationsAndBooleans) {
    const std::string track = R"({"clips": {"c": {"joint_clips": {"j": [{"variable": "|"}]}}}})";
    const auto variables = labels(at_bar(track, FileKind::armature));
    EXPECT_TRUE(has(variables, "offset_x"));
    EXPECT_TRUE(has(variables, "angle"));
    const auto interpolations = labels(at_bar(
        R"({"clips": {"c": {"joint_clips": {"j": [{"interpolation": |}]}}}})", FileKind::armature));
    EXPECT_EQ(interpolations, (std::vector<std::string>{"nearest", "linear"}));  // grammar order
    const auto loop = labels(at_bar(R"({"clips": {"c": {"loop": |}}})", FileKind::armature));
    EXPECT_EQ(loop, (std::vector<std::string>{"true", "false"}));
}

TEST(LspCompletion, TheJointsOfTheFileInJointClips) {
    const auto names = labels(at_bar(
        R"({"joints": {"lid": {}, "base": {}}, "clips": {"c": {"joint_clips": {"lid": [], |}}}})",
        FileKind::armature));
    EXPECT_TRUE(has(names, "base"));
    EXPECT_FALSE(has(names, "lid"));
}

TEST(LspCompletion, StatesClipNamesParametersAndPackClipsInAnAsm) {
    const std::string head = R"({"parameters": {"t": 0}, "clips": {"a": "#identity", "b": )";
    const std::string tail = R"(}, "states": ["a", "b"], "transitions": {}, "start_state": |})";
    const std::vector<PackClip> pack = {
        {"mod:block/chest@open", "assets/mod/armatures/block/chest.json"}};
    const auto states = labels(at_bar(head + "\"#a\"" + tail, FileKind::state_machine, pack));
    EXPECT_EQ(states, (std::vector<std::string>{"a", "b"}));
    const auto clip =
        labels(at_bar(head + "[\"apply\", \"|\"]" + tail.substr(0, tail.size() - 2) + "\"a\"}",
                      FileKind::state_machine, pack));
    EXPECT_TRUE(has(clip, "#a"));
    EXPECT_TRUE(has(clip, "#t"));
    EXPECT_TRUE(has(clip, "mod:block/chest@open"));
    const auto transition = labels(
        at_bar(R"({"states": ["x", "y"], "transitions": {"x": [|]}})", FileKind::state_machine));
    EXPECT_EQ(transition, (std::vector<std::string>{"x", "y"}));
}

TEST(LspCompletion, ThePacksClipsAreReadFromItsArmatures) {
    testing::TempDir dir("lsp-pack-clips");
    dir.write("assets/mod/armatures/block/chest.json", R"({"clips": {"open": {}, "shut": {}}})");
    dir.write("assets/mod/armatures/notes.txt", "not an armature");
    const auto clips = pack_clips(dir.str() + "/", [](const std::string& path) {
        std::ifstream in(path);
        return std::string(std::istreambuf_iterator<char>(in), {});
    });
    std::vector<std::string> references;
    for (const PackClip& c : clips)
        references.push_back(c.reference);
    std::sort(references.begin(), references.end());
    EXPECT_EQ(references,
              (std::vector<std::string>{"mod:block/chest@open", "mod:block/chest@shut"}));
}

}  // namespace
}  // namespace armlint::lsp
