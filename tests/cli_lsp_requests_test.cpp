// `armlint lsp`'s requests through the real binary: code actions (the edits of --fix), hover,
// definition, references, the outline and completion.
#include <gtest/gtest.h>
#include <rapidjson/document.h>
#include <rapidjson/stringbuffer.h>
#include <rapidjson/writer.h>

#include <algorithm>
#include <filesystem>

#include "pack/input_path.hpp"
#include "support/lsp_client.hpp"
#include "support/lsp_pack.hpp"
#include "support/process.hpp"

namespace armlint {
namespace {

using namespace testing;  // the LSP test driver and the sample pack (tests/support)

TEST(LspCodeActions, QuickfixesAndFixAllMakeWhatFixMakes) {
    Pack pack("lsp-actions");
    LspClient client;
    ASSERT_TRUE(client.initialize());
    client.notify("textDocument/didOpen", testing::open_params(uri(pack.armature), kArmature));
    Message published = diagnostics_where(client, uri(pack.armature),
                                          [](const auto& codes) { return has(codes, "C301"); });
    ASSERT_TRUE(published);
    const auto& start = (*diagnostic_with(*published, "C301"))["range"]["start"];
    Message actions = client.response(client.request(
        "textDocument/codeAction", code_action_params(uri(pack.armature), start["line"].GetInt(),
                                                      start["character"].GetInt())));
    ASSERT_TRUE(actions);
    const rapidjson::Value* quickfix = nullptr;
    const rapidjson::Value* fix_all = nullptr;
    for (const auto& a : (*actions)["result"].GetArray()) {
        const std::string kind = a["kind"].GetString();
        if (kind == "quickfix") quickfix = &a;
        if (kind == "source.fixAll.armlint") fix_all = &a;
    }
    ASSERT_NE(quickfix, nullptr);
    EXPECT_TRUE((*quickfix)["isPreferred"].GetBool());
    EXPECT_EQ(std::string((*quickfix)["diagnostics"][0]["code"].GetString()), "C301");
    const std::string one_fix =
        apply_edits(kArmature, (*quickfix)["edit"]["changes"][uri(pack.armature).c_str()]);
    EXPECT_NE(one_fix.find("\"loop\""), std::string::npos) << one_fix;
    ASSERT_NE(fix_all, nullptr);
    const std::string all =
        apply_edits(kArmature, (*fix_all)["edit"]["changes"][uri(pack.armature).c_str()]);
    // `armlint check --fix` on a copy of the file in a pack of its own.
    Pack copy("lsp-actions-cli");
    testing::run_armlint({"check", "--fix", copy.armature});
    EXPECT_EQ(all, read_file(copy.armature));
    EXPECT_NE(all, kArmature);
    // Only what is asked for: `source.fixAll` wants no quickfix.
    Message only = client.response(
        client.request("textDocument/codeAction",
                       code_action_params(uri(pack.armature), start["line"].GetInt(),
                                          start["character"].GetInt(), "source.fixAll")));
    ASSERT_TRUE(only);
    ASSERT_EQ((*only)["result"].Size(), 1u);
    EXPECT_EQ(std::string((*only)["result"][0]["kind"].GetString()), "source.fixAll.armlint");
    EXPECT_EQ(read_file(pack.armature), kArmature);  // the server never writes files
}

TEST(LspCodeActions, AnUnsafeFixIsOfferedAsSuchAndLeftOutOfFixAll) {
    Pack pack("lsp-unsafe");
    const std::string text =
        "{\"joints\": {\"lid\": {\"0\": [2]}},\n \"clips\": {\"open\": {\"loop\": true, "
        "\"joint_clips\": {\"lid\": [{\"variable\": \"angle\", \"type\": \"uniform\", "
        "\"interpolation\": \"linear\", \"samples\": [0, 90]}, {\"variable\": \"axis_x\", "
        "\"type\": \"uniform\", \"interpolation\": \"nearest\", \"samples\": [1]}]}, "
        "\"events\": {}}}}";
    LspClient client;
    ASSERT_TRUE(client.initialize());
    client.notify("textDocument/didOpen", testing::open_params(uri(pack.armature), text));
    Message published = diagnostics_where(client, uri(pack.armature),
                                          [](const auto& codes) { return has(codes, "J207"); });
    ASSERT_TRUE(published);
    const auto& start = (*diagnostic_with(*published, "J207"))["range"]["start"];
    Message actions = client.response(client.request(
        "textDocument/codeAction", code_action_params(uri(pack.armature), start["line"].GetInt(),
                                                      start["character"].GetInt())));
    ASSERT_TRUE(actions);
    ASSERT_EQ((*actions)["result"].Size(), 1u);  // no fix-all: it applies safe fixes only
    const auto& action = (*actions)["result"][0];
    EXPECT_EQ(std::string(action["kind"].GetString()), "quickfix");
    EXPECT_FALSE(action["isPreferred"].GetBool());
    EXPECT_NE(std::string(action["title"].GetString()).find("unsafe"), std::string::npos);
    EXPECT_EQ(
        apply_edits(text, action["edit"]["changes"][uri(pack.armature).c_str()]).substr(0, 33),
        "{\"joints\": {\"lid\": {\"0\": [1.0]}},");
}

TEST(LspHover, OnADiagnosticTheRulesFullText) {
    Pack pack("lsp-hover");
    LspClient client;
    ASSERT_TRUE(client.initialize());
    client.notify("textDocument/didOpen", testing::open_params(uri(pack.armature), kArmature));
    Message published = diagnostics_where(client, uri(pack.armature),
                                          [](const auto& codes) { return has(codes, "M602"); });
    ASSERT_TRUE(published);
    const auto& start = (*diagnostic_with(*published, "M602"))["range"]["start"];
    Message hover = client.response(client.request(
        "textDocument/hover", testing::position_params(uri(pack.armature), start["line"].GetInt(),
                                                       start["character"].GetInt())));
    ASSERT_TRUE(hover);
    ASSERT_TRUE((*hover)["result"].IsObject());
    const std::string text = (*hover)["result"]["contents"]["value"].GetString();
    const std::string explain = testing::run_armlint({"explain", "M602"}).out;
    ASSERT_FALSE(explain.empty());
    EXPECT_NE(text.find(explain), std::string::npos) << text;
}

TEST(LspHover, OnAKeyWhatTheGrammarSaysOfIt) {
    Pack pack("lsp-hover-key");
    const std::string text =
        "{\"joints\": {\"lid\": {\"0\": [1.0]}},\n \"clips\": {\"open\": {\"loop\": true, "
        "\"joint_clips\": {\"lid\": [{\"variable\": \"angle\", \"type\": \"uniform\", "
        "\"interpolation\": \"linear\", \"samples\": [0, 90]}]}, \"events\": {}}}}";
    LspClient client;
    ASSERT_TRUE(client.initialize());
    client.notify("textDocument/didOpen", testing::open_params(uri(pack.armature), text));
    ASSERT_TRUE(client.diagnostics(uri(pack.armature)));
    const int line = 1;
    const int loop = static_cast<int>(text.find("\"loop\"") - text.find('\n') - 1) + 2;
    Message hover = client.response(client.request(
        "textDocument/hover", testing::position_params(uri(pack.armature), line, loop)));
    ASSERT_TRUE(hover);
    ASSERT_TRUE((*hover)["result"].IsObject());
    EXPECT_EQ(std::string((*hover)["result"]["contents"]["kind"].GetString()), "markdown");
    const std::string value = (*hover)["result"]["contents"]["value"].GetString();
    EXPECT_NE(value.find("Forge treats a missing or null `loop` as `false`"), std::string::npos)
        << value;
    EXPECT_EQ((*hover)["result"]["range"]["start"]["character"].GetInt(), loop - 2);
    const int linear = static_cast<int>(text.find("\"linear\"") - text.find('\n') - 1) + 1;
    Message on_value = client.response(client.request(
        "textDocument/hover", testing::position_params(uri(pack.armature), line, linear)));
    ASSERT_TRUE(on_value);
    ASSERT_TRUE((*on_value)["result"].IsObject());
    EXPECT_NE(
        std::string((*on_value)["result"]["contents"]["value"].GetString()).find("`linear`: "),
        std::string::npos);
}

TEST(LspNavigation, DefinitionReferencesAndTheOutlineAcrossFiles) {
    Pack pack("lsp-definition", 3);
    const std::string machine =
        "{\"parameters\": {},\n \"clips\": {\"c\": \"mod:block/lid@open\"},\n \"states\": "
        "[\"c\"],\n"
        " \"transitions\": {}, \"start_state\": \"c\"}\n";
    const std::string asm_path =
        real_path(pack.dir.write("assets/mod/asms/block/lid.json", machine));
    LspClient client;
    ASSERT_TRUE(client.initialize());
    client.notify("textDocument/didOpen", testing::open_params(uri(asm_path), machine));
    client.notify("textDocument/didOpen", testing::open_params(uri(pack.armature), kArmature));
    // The ASM's reference: the clip `open` of the armature (line 2, after `"clips": {`).
    const int at = static_cast<int>(std::string(" \"clips\": {\"c\": \"mod:block").size());
    Message clip = client.response(
        client.request("textDocument/definition", testing::position_params(uri(asm_path), 1, at)));
    ASSERT_TRUE(clip);
    ASSERT_TRUE((*clip)["result"].IsObject());
    EXPECT_EQ(std::string((*clip)["result"]["uri"].GetString()), uri(pack.armature));
    EXPECT_EQ((*clip)["result"]["range"]["start"]["line"].GetInt(), 2);
    EXPECT_EQ((*clip)["result"]["range"]["start"]["character"].GetInt(),
              static_cast<int>(std::string("  \"clips\": {").size()));
    // The joint's element index 2: the third element of the model.
    Message element = client.response(client.request(
        "textDocument/definition", testing::position_params(uri(pack.armature), 1, 23)));
    ASSERT_TRUE(element);
    ASSERT_TRUE((*element)["result"].IsObject());
    EXPECT_EQ(std::string((*element)["result"]["uri"].GetString()), uri(pack.model));
    EXPECT_EQ((*element)["result"]["range"]["start"]["character"].GetUint(),
              model_with(3).rfind("{\"from\""));
    // And back: the armature clip's uses in the pack's ASMs.
    const int clip_key = static_cast<int>(std::string("  \"clips\": {\"").size());
    std::string params = testing::position_params(uri(pack.armature), 2, clip_key);
    params.insert(params.size() - 1, R"(,"context":{"includeDeclaration":false})");
    Message uses = client.response(client.request("textDocument/references", params));
    ASSERT_TRUE(uses);
    ASSERT_EQ((*uses)["result"].Size(), 1u);
    EXPECT_EQ(std::string((*uses)["result"][0]["uri"].GetString()), uri(asm_path));
    EXPECT_EQ((*uses)["result"][0]["range"]["start"]["line"].GetInt(), 1);
    Message hover = client.response(
        client.request("textDocument/hover", testing::position_params(uri(asm_path), 1, at)));
    ASSERT_TRUE(hover);
    ASSERT_TRUE((*hover)["result"].IsObject());
    EXPECT_EQ(std::string((*hover)["result"]["contents"]["value"].GetString()),
              "The clip `open` of `assets/mod/armatures/block/lid.json`, animating no joint.");
    Message outline = client.response(client.request(
        "textDocument/documentSymbol",
        R"({"textDocument": {"uri": )" + testing::json_string(uri(asm_path)) + "}}"));
    ASSERT_TRUE(outline);
    const auto& symbols = (*outline)["result"];
    ASSERT_EQ(symbols.Size(), 3u);
    EXPECT_EQ(std::string(symbols[1]["name"].GetString()), "clips");
    EXPECT_EQ(std::string(symbols[1]["children"][0]["name"].GetString()), "c");
    EXPECT_EQ(std::string(symbols[2]["children"][0]["name"].GetString()), "c");
}

TEST(LspCompletion, KeysAndPackReferencesThroughTheServer) {
    Pack pack("lsp-completion");
    LspClient client;
    ASSERT_TRUE(client.initialize());
    // The armature's clip lacks `loop`: offered at the start of its object.
    client.notify("textDocument/didOpen", testing::open_params(uri(pack.armature), kArmature));
    const int in_clip = static_cast<int>(std::string("  \"clips\": {\"open\": {").size());
    Message keys = client.response(client.request(
        "textDocument/completion", testing::position_params(uri(pack.armature), 2, in_clip)));
    ASSERT_TRUE(keys);
    ASSERT_TRUE((*keys)["result"].IsObject());
    std::vector<std::string> labels;
    for (const auto& item : (*keys)["result"]["items"].GetArray())
        labels.emplace_back(item["label"].GetString());
    EXPECT_TRUE(has(labels, "loop"));
    EXPECT_FALSE(has(labels, "events"));  // written already
    // An ASM's clip value: the pack's armature clip resolves as `mod:block/lid@open`.
    const std::string machine = R"({"clips": {"c": ""}, "states": ["c"]})";
    const std::string asm_path =
        real_path(pack.dir.write("assets/mod/asms/block/lid.json", machine));
    client.notify("textDocument/didOpen", testing::open_params(uri(asm_path), machine));
    Message refs = client.response(client.request(
        "textDocument/completion",
        testing::position_params(uri(asm_path), 0, static_cast<int>(machine.find("\"\"") + 1))));
    ASSERT_TRUE(refs);
    bool found = false;
    for (const auto& item : (*refs)["result"]["items"].GetArray()) {
        if (std::string_view(item["label"].GetString()) != "mod:block/lid@open") continue;
        found = true;
        EXPECT_EQ(std::string(item["textEdit"]["newText"].GetString()), "\"mod:block/lid@open\"");
        EXPECT_EQ(item["textEdit"]["range"]["start"]["character"].GetUint(), machine.find("\"\""));
    }
    EXPECT_TRUE(found);
}

TEST(LspHover, OnAJointClipTheValuesArmlintSampleGives) {
    Pack pack("lsp-hover-samples");
    const std::string text =
        "{\"joints\": {\"lid\": {\"0\": [1.0]}},\n \"clips\": {\"open\": {\"loop\": false, "
        "\"joint_clips\": {\"lid\": [{\"variable\": \"offset_y\", \"type\": \"uniform\", "
        "\"interpolation\": \"linear\", \"samples\": [0, 0.5, 0.25]}]}, \"events\": {}}}}";
    pack.dir.write("assets/mod/armatures/block/lid.json", text);
    LspClient client;
    ASSERT_TRUE(client.initialize());
    client.notify("textDocument/didOpen", testing::open_params(uri(pack.armature), text));
    const int at = static_cast<int>(text.find("\"lid\": [") - text.find('\n'));
    Message hover = client.response(
        client.request("textDocument/hover", testing::position_params(uri(pack.armature), 1, at)));
    ASSERT_TRUE(hover);
    ASSERT_TRUE((*hover)["result"].IsObject());
    const std::string table = (*hover)["result"]["contents"]["value"].GetString();
    // Each row holds what `armlint sample` prints for that time.
    for (const char* t : {"0", "0.25", "0.5", "0.75", "1"}) {
        const auto run = testing::run_armlint(
            {"sample", pack.armature, "--clip", "open", "--at", t, "--format", "json"});
        rapidjson::Document doc;
        doc.Parse(run.out.c_str());
        ASSERT_FALSE(doc.HasParseError()) << run.out << run.err;
        const auto& value = doc["clips"][0]["samples"][0]["joints"][0]["variables"]["offset_y"];
        rapidjson::StringBuffer b;
        rapidjson::Writer<rapidjson::StringBuffer> w(b);
        value.Accept(w);
        const std::string row = std::string("| ") + t + " | " + b.GetString() + " |";
        EXPECT_NE(table.find(row), std::string::npos) << row << "\n" << table;
    }
}

}  // namespace
}  // namespace armlint
