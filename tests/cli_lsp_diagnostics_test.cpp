// `armlint lsp`'s diagnostics through the real binary: the CLI's findings for the open buffer,
// UTF-16 positions, the files whose verdict depends on the edited one (unsaved), watched files,
// the configuration, versions superseding each other, saving and closing.
#include <gtest/gtest.h>
#include <rapidjson/document.h>

#include <algorithm>
#include <filesystem>
#include <map>

#include "pack/input_path.hpp"
#include "support/lsp_client.hpp"
#include "support/lsp_pack.hpp"
#include "support/process.hpp"

namespace armlint {
namespace {

using namespace testing;  // the LSP test driver and the sample pack (tests/support)

// The CLI's diagnostics of `path` (JSON), by code.
std::map<std::string, const rapidjson::Value*> cli_diagnostics(const std::string& path,
                                                               rapidjson::Document& doc) {
    const auto run = testing::run_armlint({"check", "--format", "json", path});
    doc.Parse(run.out.c_str());
    std::map<std::string, const rapidjson::Value*> out;
    if (doc.HasParseError()) return out;
    for (const auto& file : doc["files"].GetArray()) {
        if (real_path(file["path"].GetString()) != path) continue;
        for (const auto& d : file["diagnostics"].GetArray())
            out[d["code"].GetString()] = &d;
    }
    return out;
}

TEST(LspDiagnostics, TheCliDiagnosticsOfTheOpenBuffer) {
    Pack pack("lsp-diagnostics");
    LspClient client;
    ASSERT_TRUE(client.initialize());
    client.notify("textDocument/didOpen", testing::open_params(uri(pack.armature), kArmature, 3));
    Message published = client.diagnostics(uri(pack.armature));
    ASSERT_TRUE(published);
    EXPECT_EQ((*published)["params"]["version"].GetInt(), 3);
    rapidjson::Document cli_doc;
    const auto cli = cli_diagnostics(pack.armature, cli_doc);
    ASSERT_TRUE(cli.count("C301") && cli.count("M602")) << "the CLI's findings changed";
    // The same findings as `armlint check` (info ones hidden by the default --severity).
    std::vector<std::string> codes = testing::codes_of(*published);
    std::sort(codes.begin(), codes.end());
    std::vector<std::string> cli_codes;
    for (const auto& [code, d] : cli)
        cli_codes.push_back(code);
    EXPECT_EQ(codes, cli_codes);
    for (const auto& [code, expected] : cli) {
        const rapidjson::Value* d = diagnostic_with(*published, code);
        ASSERT_NE(d, nullptr) << code;
        EXPECT_EQ((*d)["range"]["start"]["line"].GetInt(), (*expected)["line"].GetInt() - 1);
        EXPECT_EQ((*d)["range"]["start"]["character"].GetInt(), (*expected)["column"].GetInt() - 1);
        EXPECT_TRUE(std::string((*d)["message"].GetString())
                        .starts_with((*expected)["message"].GetString()))
            << code;
        EXPECT_EQ(std::string((*d)["source"].GetString()), "armlint");
        EXPECT_EQ(std::string((*d)["codeDescription"]["href"].GetString()),
                  "https://armlint.dev/rules/" + code);
    }
    EXPECT_EQ((*diagnostic_with(*published, "C301"))["severity"].GetInt(), 2);  // warning
    EXPECT_EQ((*diagnostic_with(*published, "M602"))["severity"].GetInt(), 1);  // error
    // M602 points into the model: another file's location.
    const auto& related = (*diagnostic_with(*published, "M602"))["relatedInformation"];
    ASSERT_GE(related.Size(), 1u);
    EXPECT_EQ(std::string(related[0]["location"]["uri"].GetString()), uri(pack.model));
    const auto& cli_related = (*cli.at("M602"))["related"][0];
    ASSERT_TRUE(cli_related.HasMember("line"));
    EXPECT_EQ(related[0]["location"]["range"]["start"]["line"].GetInt(),
              cli_related["line"].GetInt() - 1);
    EXPECT_EQ(related[0]["location"]["range"]["start"]["character"].GetInt(),
              cli_related["column"].GetInt() - 1);
    EXPECT_EQ(std::string(related[0]["message"].GetString()), cli_related["message"].GetString());
}

TEST(LspDiagnostics, PositionsAreUtf16AndTheBufferWinsOverTheDisk) {
    Pack pack("lsp-utf16");
    // On disk the armature is clean of C301; the buffer is not, and its clip name is non-ASCII.
    const std::string buffer =
        "{\"joints\": {\"lid\": {\"0\": [1.0]}}, \"clips\": {\"\xF0\x9F\x98\x80\xC3\xA9\": "
        "{\"joint_clips\": {}, \"events\": {}}}}";
    LspClient client;
    ASSERT_TRUE(client.initialize());
    client.notify("textDocument/didOpen", testing::open_params(uri(pack.armature), buffer));
    Message published = client.diagnostics(uri(pack.armature));
    ASSERT_TRUE(published);
    const rapidjson::Value* c301 = diagnostic_with(*published, "C301");
    ASSERT_NE(c301, nullptr);
    // The clip's object starts after `"😀é": `: the emoji is 2 UTF-16 units, é one.
    const std::size_t byte = buffer.find("{\"joint_clips\"");
    const std::size_t units = byte - 2 - 1;  // the emoji: 4 bytes, 2 units; é: 2 bytes, 1 unit
    EXPECT_EQ((*c301)["range"]["start"]["line"].GetInt(), 0);
    EXPECT_EQ((*c301)["range"]["start"]["character"].GetUint(), units);
    EXPECT_FALSE(has(testing::codes_of(*published), "M602"));  // element 0 of 1 is fine
}

TEST(LspDiagnostics, EditingTheModelUnsavedChangesTheArmaturesVerdict) {
    Pack pack("lsp-dependents");
    LspClient client;
    ASSERT_TRUE(client.initialize());
    client.notify("textDocument/didOpen", testing::open_params(uri(pack.armature), kArmature));
    ASSERT_TRUE(diagnostics_where(client, uri(pack.armature),
                                  [](const auto& codes) { return has(codes, "M602"); }));
    client.notify("textDocument/didOpen", testing::open_params(uri(pack.model), model_with(1)));
    // Add two elements, as an editor sends it: an incremental change before the closing `]`.
    const std::string element = R"(, {"from": [0, 0, 0], "to": [1, 1, 1], "faces": {}})";
    const int at = static_cast<int>(model_with(1).find("]}"));
    client.notify("textDocument/didChange",
                  R"({"textDocument": {"uri": )" + testing::json_string(uri(pack.model)) +
                      R"(, "version": 2}, "contentChanges": [{"range": {"start": {"line": 0,
                      "character": )" +
                      std::to_string(at) + R"(}, "end": {"line": 0, "character": )" +
                      std::to_string(at) + R"(}}, "text": )" +
                      testing::json_string(element + element) + "}]}");
    Message fixed = diagnostics_where(client, uri(pack.armature), [](const auto& codes) {
        return !has(codes, "M602") && has(codes, "C301");
    });
    ASSERT_TRUE(fixed) << "the armature's M602 did not go with the model's unsaved elements";
    EXPECT_EQ(read_file(pack.model), model_with(1));  // nothing was written
    // Back to one element: the error is back.
    client.notify("textDocument/didChange", R"({"textDocument": {"uri": )" +
                                                testing::json_string(uri(pack.model)) +
                                                R"(, "version": 3}, "contentChanges": [{"text": )" +
                                                testing::json_string(model_with(1)) + "}]}");
    ASSERT_TRUE(diagnostics_where(client, uri(pack.armature),
                                  [](const auto& codes) { return has(codes, "M602"); }));
    // Unsaved elements again, then the model closed without saving: the disk's model counts.
    client.notify("textDocument/didChange", R"({"textDocument": {"uri": )" +
                                                testing::json_string(uri(pack.model)) +
                                                R"(, "version": 4}, "contentChanges": [{"text": )" +
                                                testing::json_string(model_with(3)) + "}]}");
    ASSERT_TRUE(diagnostics_where(client, uri(pack.armature),
                                  [](const auto& codes) { return !has(codes, "M602"); }));
    client.notify("textDocument/didClose",
                  R"({"textDocument": {"uri": )" + testing::json_string(uri(pack.model)) + "}}");
    ASSERT_TRUE(diagnostics_where(client, uri(pack.armature),
                                  [](const auto& codes) { return has(codes, "M602"); }));
}

TEST(LspDiagnostics, ABufferNotSavedYetIsCheckedInItsPack) {
    Pack pack("lsp-unsaved");
    const std::string path = pack.dir.str() + "/assets/mod/armatures/block/new.json";
    const std::string text =
        "{\"joints\": {\"lid\": {\"0\": [1.0]}},\n \"clips\": {\"open\": "
        "{\"joint_clips\": {}, \"events\": {}}}}";
    LspClient client;
    ASSERT_TRUE(client.initialize());
    client.notify("textDocument/didOpen", testing::open_params(uri(real_path(path)), text));
    Message published = client.diagnostics(uri(real_path(path)));
    ASSERT_TRUE(published);
    const std::vector<std::string> codes = testing::codes_of(*published);
    EXPECT_TRUE(has(codes, "C301"));
    EXPECT_TRUE(has(codes, "M601"));  // no model `new` in the pack: what Forge would say of it
    EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(LspDiagnostics, AWatchedFileChangeOnDiskReChecksThePack) {
    Pack pack("lsp-watched");
    LspClient client;
    ASSERT_TRUE(client.initialize());
    client.notify("textDocument/didOpen", testing::open_params(uri(pack.armature), kArmature));
    ASSERT_TRUE(diagnostics_where(client, uri(pack.armature),
                                  [](const auto& codes) { return has(codes, "M602"); }));
    pack.dir.write("assets/mod/models/block/lid.json", model_with(3));
    client.notify(
        "workspace/didChangeWatchedFiles",
        R"({"changes": [{"uri": )" + testing::json_string(uri(pack.model)) + R"(, "type": 2}]})");
    ASSERT_TRUE(diagnostics_where(client, uri(pack.armature),
                                  [](const auto& codes) { return !has(codes, "M602"); }));
}

TEST(LspDiagnostics, TheConfigurationOfTheFilesFolderApplies) {
    Pack pack("lsp-config");
    pack.dir.write("armlint.toml", "severity = \"info\"\nignore = [\"M602\"]\n");
    LspClient client;
    ASSERT_TRUE(client.initialize());
    client.notify("textDocument/didOpen", testing::open_params(uri(pack.armature), kArmature));
    Message published = client.diagnostics(uri(pack.armature));
    ASSERT_TRUE(published);
    const std::vector<std::string> codes = testing::codes_of(*published);
    EXPECT_FALSE(has(codes, "M602"));
    EXPECT_TRUE(has(codes, "C303"));  // an info, shown at severity "info"
    const rapidjson::Value* unused = diagnostic_with(*published, "J210");
    ASSERT_NE(unused, nullptr);
    ASSERT_TRUE(unused->HasMember("tags"));
    EXPECT_EQ((*unused)["tags"][0].GetInt(), 1);  // unnecessary
}

TEST(LspDiagnostics, ABrokenConfigurationIsSaidAndTheDefaultsApply) {
    Pack pack("lsp-bad-config");
    pack.dir.write("armlint.toml", "severity = 3\n");
    LspClient client;
    ASSERT_TRUE(client.initialize());
    client.notify("textDocument/didOpen", testing::open_params(uri(pack.armature), kArmature));
    Message shown = client.wait_for([](const rapidjson::Document& m) {
        return m.HasMember("method") &&
               std::string_view(m["method"].GetString()) == "window/showMessage";
    });
    ASSERT_TRUE(shown);
    const std::string message = (*shown)["params"]["message"].GetString();
    EXPECT_NE(message.find("armlint.toml:1:"), std::string::npos) << message;
    Message published = client.diagnostics(uri(pack.armature));
    ASSERT_TRUE(published);
    EXPECT_TRUE(has(testing::codes_of(*published), "M602"));  // checked all the same
}

TEST(LspDiagnostics, ANewerVersionSupersedesTheOlderOnesCheck) {
    Pack pack("lsp-versions");
    LspClient client;
    ASSERT_TRUE(client.initialize());
    client.notify("textDocument/didOpen", testing::open_params(uri(pack.armature), kArmature));
    std::string text = kArmature;
    for (int version = 2; version <= 30; ++version) {
        client.notify("textDocument/didChange",
                      R"({"textDocument": {"uri": )" + testing::json_string(uri(pack.armature)) +
                          R"(, "version": )" + std::to_string(version) +
                          R"(}, "contentChanges": [{"range": {"start": {"line": 0, "character": 1},
                          "end": {"line": 0, "character": 1}}, "text": " "}]})");
    }
    // shutdown answers once every edit has its verdict.
    ASSERT_TRUE(client.response(client.request("shutdown", "null")));
    std::vector<int> versions;
    while (Message m = client.wait_for([](const rapidjson::Document& d) {
        return d.HasMember("method") &&
               std::string_view(d["method"].GetString()) == "textDocument/publishDiagnostics";
    })) {
        versions.push_back((*m)["params"]["version"].GetInt());
        if (versions.back() == 30) break;
    }
    ASSERT_FALSE(versions.empty());
    EXPECT_EQ(versions.back(), 30);
    EXPECT_TRUE(std::is_sorted(versions.begin(), versions.end()));
    client.notify("exit", "null");
    EXPECT_EQ(client.finish(), 0);
}

TEST(LspDiagnostics, ClosingClearsTheFilesDiagnostics) {
    Pack pack("lsp-close");
    LspClient client;
    ASSERT_TRUE(client.initialize());
    client.notify("textDocument/didOpen", testing::open_params(uri(pack.armature), kArmature));
    ASSERT_TRUE(diagnostics_where(client, uri(pack.armature),
                                  [](const auto& codes) { return !codes.empty(); }));
    client.notify("textDocument/didClose",
                  R"({"textDocument": {"uri": )" + testing::json_string(uri(pack.armature)) + "}}");
    ASSERT_TRUE(diagnostics_where(client, uri(pack.armature),
                                  [](const auto& codes) { return codes.empty(); }));
}

TEST(LspDiagnostics, SavingChecksAgainAndMalformedNotificationsAreLogged) {
    Pack pack("lsp-save");
    LspClient client;
    ASSERT_TRUE(client.initialize());
    client.notify("textDocument/didOpen", testing::open_params(uri(pack.armature), kArmature));
    ASSERT_TRUE(client.diagnostics(uri(pack.armature)));
    client.notify("textDocument/didSave",
                  R"({"textDocument": {"uri": )" + testing::json_string(uri(pack.armature)) + "}}");
    Message again = client.diagnostics(uri(pack.armature));
    ASSERT_TRUE(again);
    EXPECT_TRUE(has(testing::codes_of(*again), "C301"));
    client.notify("textDocument/didChange", R"({"textDocument": {"uri": 1}})");
    Message logged = client.wait_for([](const rapidjson::Document& m) {
        return m.HasMember("method") &&
               std::string_view(m["method"].GetString()) == "window/logMessage";
    });
    ASSERT_TRUE(logged);
    EXPECT_NE(std::string((*logged)["params"]["message"].GetString()).find("didChange without"),
              std::string::npos);
}

}  // namespace
}  // namespace armlint
