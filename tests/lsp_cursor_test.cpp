// The language server's reading of half-typed JSON (json_cursor) and what the grammar says at a
// place (grammar_path, grammar_hover), in process.
#include <gtest/gtest.h>

#include "armlint/armature_grammar.hpp"
#include "lsp/grammar_hover.hpp"
#include "lsp/grammar_path.hpp"
#include "lsp/json_cursor.hpp"

namespace armlint::lsp {
namespace {

std::string path_text(const std::vector<PathStep>& path) {
    std::string out;
    for (const PathStep& s : path)
        out += "/" + (s.is_index ? std::to_string(s.index) : s.key);
    return out;
}

constexpr std::string_view kText =
    R"({"joints": {"lid": {"0": [1.0]}}, "clips": {"open": {"loop": true, )"
    R"("joint_clips": {"lid": [{"variable": "angle", "interpolation": "linear", "samples": [0, 9]}]}}}})";

Cursor at(std::string_view text, std::string_view marker, std::size_t into = 1) {
    return cursor_at(text, text.find(marker) + into);
}

TEST(LspCursor, KeysValuesAndTheirPaths) {
    Cursor c = at(kText, "\"loop\"");
    EXPECT_EQ(c.on, Cursor::On::key);
    EXPECT_EQ(c.text, "loop");
    EXPECT_EQ(path_text(c.path), "/clips/open/loop");
    c = at(kText, "\"linear\"");
    EXPECT_EQ(c.on, Cursor::On::value);
    EXPECT_TRUE(c.is_string);
    EXPECT_EQ(c.text, "linear");
    EXPECT_EQ(path_text(c.path), "/clips/open/joint_clips/lid/0/interpolation");
    c = at(kText, "9]", 0);
    EXPECT_EQ(c.on, Cursor::On::value);
    EXPECT_EQ(c.text, "9");
    EXPECT_EQ(path_text(c.path), "/clips/open/joint_clips/lid/0/samples/1");
    EXPECT_EQ(c.begin, kText.find("9]"));
}

TEST(LspCursor, SlotsInHalfTypedText) {
    const std::string text = R"({"clips": {"open": {"loop": true, )";
    Cursor c = cursor_at(text, text.size() - 1);  // the space after the comma
    EXPECT_EQ(c.on, Cursor::On::key_slot);
    EXPECT_EQ(path_text(c.path), "/clips/open");
    EXPECT_EQ(c.sibling_keys, std::vector<std::string>{"loop"});
    const std::string value = R"({"clips": {"open": {"loop": )";
    c = cursor_at(value, value.size() - 1);
    EXPECT_EQ(c.on, Cursor::On::value_slot);
    EXPECT_EQ(path_text(c.path), "/clips/open/loop");
    // An unclosed string being typed is a key up to the line's end.
    const std::string typing = "{\"clips\": {\"open\": {\"lo\n}}}";
    c = cursor_at(typing, typing.find("lo") + 2);
    EXPECT_EQ(c.on, Cursor::On::key);
    EXPECT_EQ(c.text, "lo");
}

TEST(LspCursor, EscapesAreDecodedAndCommentsSkipped) {
    const std::string text = "{/* \"no\": 1 */ \"a\\u00e9\\ud83d\\ude00\\n\": 1}";
    Cursor c = cursor_at(text, text.find("\"a") + 1);
    EXPECT_EQ(c.on, Cursor::On::key);
    EXPECT_EQ(c.text, "a\xC3\xA9\xF0\x9F\x98\x80\n");
    EXPECT_EQ(string_tokens(text).size(), 1u);
}

TEST(LspGrammar, HoverOnKeysAndValuesReadsTheGrammar) {
    const Grammar& g = armature::grammar();
    const std::optional<std::string> loop = grammar_hover(g, at(kText, "\"loop\""));
    ASSERT_TRUE(loop);
    EXPECT_NE(loop->find("**`loop`**"), std::string::npos) << *loop;
    EXPECT_NE(loop->find(armature::spec(armature::Node::loop).markdown), std::string::npos);
    const std::optional<std::string> linear = grammar_hover(g, at(kText, "\"linear\""));
    ASSERT_TRUE(linear);
    EXPECT_NE(linear->find("`linear`: "), std::string::npos) << *linear;
    const std::optional<std::string> joint = grammar_hover(g, at(kText, "\"lid\": ["));
    ASSERT_TRUE(joint);
    EXPECT_NE(joint->find(armature::spec(armature::Node::joint_clip_map).key_description),
              std::string::npos);
    const std::string unknown = R"({"clips": {"open": {"lop": true}}})";
    const std::optional<std::string> typo = grammar_hover(g, at(unknown, "\"lop\""));
    ASSERT_TRUE(typo);
    EXPECT_NE(typo->find("not a key Forge reads"), std::string::npos) << *typo;
    EXPECT_EQ(node_at(g, at(kText, "\"loop\"").path), armature::id(armature::Node::loop));
}

TEST(LspGrammar, TheKindOfADocument) {
    EXPECT_EQ(kind_of_document("/p/assets/m/armatures/a.json", R"({"states": []})"),
              FileKind::state_machine);  // its content says
    EXPECT_EQ(kind_of_document("/p/assets/m/models/a.json", "{"), FileKind::block_model);
    EXPECT_EQ(kind_of_document("/p/a.json", R"({"joints": {}})"), FileKind::armature);
}

}  // namespace
}  // namespace armlint::lsp
