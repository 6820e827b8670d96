// `armlint lsp` through the real binary, as an editor drives it: the lifecycle, diagnostics as
// the CLI reports them (and for the files that depend on the edited one, unsaved), code
// actions with the edits of --fix, hover with the rules' texts, and hostile input.
#include <gtest/gtest.h>
#include <rapidjson/document.h>
#include <rapidjson/stringbuffer.h>
#include <rapidjson/writer.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "lsp/uri.hpp"
#include "pack/input_path.hpp"
#include "support/lsp_client.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace armlint {
namespace {

using testing::LspClient;
using testing::Message;
using testing::TempDir;

// An armature without `loop` (C301, fixable), with an empty clip (C303, info) and an unused
// joint (J210, info), whose joint names element 2 of its model.
constexpr const char* kArmature =
    "{\n"
    "  \"joints\": {\"lid\": {\"2\": [1.0]}},\n"
    "  \"clips\": {\"open\": {\"joint_clips\": {}, \"events\": {}}}\n"
    "}\n";

std::string model_with(int elements) {
    std::string list;
    for (int i = 0; i < elements; ++i)
        list += std::string(i ? ", " : "") + R"({"from": [0, 0, 0], "to": [1, 1, 1], "faces": {}})";
    return "{\"elements\": [" + list + "]}\n";
}

struct Pack {
    TempDir dir;
    std::string armature, model;
    explicit Pack(const std::string& name, int elements = 1) : dir(name) {
        armature = real_path(dir.write("assets/mod/armatures/block/lid.json", kArmature));
        model = real_path(dir.write("assets/mod/models/block/lid.json", model_with(elements)));
    }
};

std::string uri(const std::string& path) {
    return lsp::uri_of_path(path);
}

bool has(const std::vector<std::string>& codes, const std::string& code) {
    return std::find(codes.begin(), codes.end(), code) != codes.end();
}

std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// The publishDiagnostics for `uri` whose codes satisfy `wanted` (earlier ones are skipped).
Message diagnostics_where(LspClient& client, const std::string& file_uri,
                          const std::function<bool(const std::vector<std::string>&)>& wanted) {
    return client.wait_for([&](const rapidjson::Document& m) {
        return m.HasMember("method") &&
               std::string_view(m["method"].GetString()) == "textDocument/publishDiagnostics" &&
               m["params"]["uri"].GetString() == file_uri && wanted(testing::codes_of(m));
    });
}

const rapidjson::Value* diagnostic_with(const rapidjson::Document& publish, std::string_view code) {
    for (const auto& d : publish["params"]["diagnostics"].GetArray()) {
        if (d.HasMember("code") && d["code"].GetString() == code) return &d;
    }
    return nullptr;
}

TEST(Lsp, InitializeShutdownExit) {
    LspClient client;
    const int early =
        client.request("textDocument/hover", testing::position_params("file:///a", 0, 0));
    Message refused = client.response(early);
    ASSERT_TRUE(refused);
    EXPECT_EQ((*refused)["error"]["code"].GetInt(), -32002);
    Message init = client.initialize();
    ASSERT_TRUE(init);
    const auto& caps = (*init)["result"]["capabilities"];
    EXPECT_EQ(caps["textDocumentSync"]["change"].GetInt(), 2);  // incremental
    EXPECT_TRUE(caps["hoverProvider"].GetBool());
    EXPECT_EQ(std::string(caps["codeActionProvider"]["codeActionKinds"][1].GetString()),
              "source.fixAll.armlint");
    EXPECT_EQ(std::string((*init)["result"]["serverInfo"]["name"].GetString()), "armlint");
    Message again = client.response(client.request("initialize", "{}"));
    ASSERT_TRUE(again);
    EXPECT_EQ((*again)["error"]["code"].GetInt(), -32600);
    Message down = client.response(client.request("shutdown", "null"));
    ASSERT_TRUE(down);
    EXPECT_TRUE((*down)["result"].IsNull());
    Message after = client.response(client.request("textDocument/hover", "{}"));
    ASSERT_TRUE(after);
    EXPECT_EQ((*after)["error"]["code"].GetInt(), -32600);
    client.notify("exit", "null");
    EXPECT_EQ(client.finish(), 0);
}

TEST(Lsp, ExitWithoutShutdownIsStatusOne) {
    LspClient client;
    ASSERT_TRUE(client.initialize());
    client.notify("exit", "null");
    EXPECT_EQ(client.finish(), 1);
}

TEST(Lsp, HostileMessagesGetErrorsAndTheServerGoesOn) {
    LspClient client;
    ASSERT_TRUE(client.initialize());
    client.send_raw("Content-Length: many\r\n\r\n");
    Message bad_frame = client.wait_for(
        [](const rapidjson::Document& m) { return m.HasMember("error") && m["id"].IsNull(); });
    ASSERT_TRUE(bad_frame);
    EXPECT_EQ((*bad_frame)["error"]["code"].GetInt(), -32600);
    client.send("{\"jsonrpc\": \"2.0\", \"id\": 1, \"method\": ");  // cut short
    Message bad_json = client.wait_for([](const rapidjson::Document& m) {
        return m.HasMember("error") && m["error"]["code"].GetInt() == -32700;
    });
    ASSERT_TRUE(bad_json);
    EXPECT_TRUE((*bad_json)["id"].IsNull());
    client.send(std::string(100000, '[') + std::string(100000, ']'));  // deep, and no object
    client.send(R"({"jsonrpc": "1.0", "id": 7, "method": "shutdown"})");
    Message old_version = client.response(7);
    ASSERT_TRUE(old_version);
    EXPECT_EQ((*old_version)["error"]["code"].GetInt(), -32600);
    client.send(R"({"jsonrpc": "2.0", "id": {"no": 1}, "method": "x"})");
    client.notify("workspace/unknownNotification", "{}");  // ignored: no answer
    client.notify("textDocument/didChange",
                  R"({"textDocument": {"uri": "file:///not/open.json", "version": 2},
                      "contentChanges": [{"text": "{}"}]})");  // out of order: ignored
    Message unknown = client.response(client.request("workspace/symbolsOfTheMoon", "{}"));
    ASSERT_TRUE(unknown);
    EXPECT_EQ((*unknown)["error"]["code"].GetInt(), -32601);
    Message bad_params = client.response(client.request("textDocument/hover", R"({"x": 1})"));
    ASSERT_TRUE(bad_params);
    EXPECT_EQ((*bad_params)["error"]["code"].GetInt(), -32602);
    client.send(R"({"jsonrpc":"2.0","method":"$/cancelRequest","params":{"id":999}})");
    Message down = client.response(client.request("shutdown", "null"));
    ASSERT_TRUE(down);
    EXPECT_TRUE((*down)["result"].IsNull());
    client.notify("exit", "null");
    EXPECT_EQ(client.finish(), 0);
}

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

TEST(Lsp, FileWatchersAreAskedForWhenTheClientRegistersThem) {
    LspClient client;
    const int id = client.request(
        "initialize",
        R"({"processId":null,"rootUri":null,"capabilities":{"workspace":{"didChangeWatchedFiles":{"dynamicRegistration":true}}}})");
    ASSERT_TRUE(client.response(id));
    client.notify("initialized", "{}");
    Message registration = client.wait_for([](const rapidjson::Document& m) {
        return m.HasMember("method") &&
               std::string_view(m["method"].GetString()) == "client/registerCapability";
    });
    ASSERT_TRUE(registration);
    const auto& r = (*registration)["params"]["registrations"][0];
    EXPECT_EQ(std::string(r["method"].GetString()), "workspace/didChangeWatchedFiles");
    EXPECT_EQ(std::string(r["registerOptions"]["watchers"][0]["globPattern"].GetString()),
              "**/*.json");
    // The client's answer is a response, not a request: nothing comes back for it.
    client.send(R"({"jsonrpc":"2.0","id":)" +
                testing::json_string((*registration)["id"].GetString()) + R"(,"result":null})");
    Message down = client.response(client.request("shutdown", "null"));
    ASSERT_TRUE(down);
    EXPECT_TRUE((*down)["result"].IsNull());
    client.notify("exit", "null");
    EXPECT_EQ(client.finish(), 0);
    // The answers to initialize and shutdown, and the registration: no error for the response.
    EXPECT_EQ(client.messages_read(), 3u);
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

// Applies LSP TextEdits (line/character over ASCII text) to `text`, last first.
std::string apply_edits(std::string text, const rapidjson::Value& edits) {
    auto offset = [&](const rapidjson::Value& p) {
        std::size_t at = 0;
        for (int line = 0; line < p["line"].GetInt(); ++line)
            at = text.find('\n', at) + 1;
        return at + p["character"].GetUint();
    };
    std::vector<std::tuple<std::size_t, std::size_t, std::string>> list;
    for (const auto& e : edits.GetArray()) {
        list.emplace_back(offset(e["range"]["start"]), offset(e["range"]["end"]),
                          e["newText"].GetString());
    }
    std::sort(list.rbegin(), list.rend());
    for (const auto& [begin, end, with] : list)
        text.replace(begin, end - begin, with);
    return text;
}

std::string code_action_params(const std::string& file_uri, int line, int character,
                               const std::string& only = "") {
    return R"({"textDocument": {"uri": )" + testing::json_string(file_uri) +
           R"(}, "range": {"start": {"line": )" + std::to_string(line) + R"(, "character": )" +
           std::to_string(character) + R"(}, "end": {"line": )" + std::to_string(line) +
           R"(, "character": )" + std::to_string(character) +
           R"(}}, "context": {"diagnostics": [])" +
           (only.empty() ? "" : R"(, "only": [")" + only + R"("])") + "}}";
}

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

TEST(LspHostile, ACancelledRequestThatWaitsInLineIsAnsweredAsCancelled) {
    LspClient client;
    ASSERT_TRUE(client.initialize());
    // Requests whose answers fill the server's output pipe, which this test does not read yet:
    // the server's dispatching thread waits on it, its reading thread goes on.
    constexpr int kFillers = 3000;
    for (int id = 100; id < 100 + kFillers; ++id) {
        client.send_without_reading(R"({"jsonrpc":"2.0","id":)" + std::to_string(id) +
                                    R"(,"method":"no/such"})");
    }
    client.send_without_reading(
        R"({"jsonrpc":"2.0","id":9999,"method":"textDocument/hover","params":{}})");
    client.send_without_reading(
        R"({"jsonrpc":"2.0","method":"$/cancelRequest","params":{"id":9999}})");
    // More than the input pipe holds: written only once the reader has read (and parsed) the
    // cancellation before it.
    client.send_without_reading(R"({"jsonrpc":"2.0","method":"$/padding","params":")" +
                                std::string(256 * 1024, 'x') + "\"}");
    Message last_filler = client.response(100 + kFillers - 1);
    ASSERT_TRUE(last_filler);
    EXPECT_EQ((*last_filler)["error"]["code"].GetInt(), -32601);
    Message cancelled = client.response(9999);
    ASSERT_TRUE(cancelled);
    EXPECT_EQ((*cancelled)["error"]["code"].GetInt(), -32800);
    Message down = client.response(client.request("shutdown", "null"));
    ASSERT_TRUE(down);
    EXPECT_TRUE((*down)["result"].IsNull());
}

TEST(LspHostile, AHundredMegabyteBufferIsCheckedAndSupersededWhileTheServerAnswers) {
    Pack pack("lsp-huge");
    LspClient client;
    ASSERT_TRUE(client.initialize());
    // An armature whose one event text is 100 MB long.
    const std::string head =
        R"({"jsonrpc":"2.0","method":"textDocument/didOpen","params":{"textDocument":{"uri":)" +
        testing::json_string(uri(pack.armature)) +
        R"(,"languageId":"json","version":1,"text":"{\"joints\": {\"lid\": {\"0\": [1.0]}}, )"
        R"(\"clips\": {\"open\": {\"loop\": true, \"joint_clips\": {}, \"events\": {\"0.5\": \")";
    std::string body = head;
    body.append(std::size_t{100} << 20, 'x');
    body += R"(\"}}}}"}}})";
    client.send_raw("Content-Length: " + std::to_string(body.size()) + "\r\n\r\n");
    client.send_raw(body);
    body.clear();
    body.shrink_to_fit();
    // Typed over at once: the small text's verdict is the last one.
    client.notify("textDocument/didChange", R"({"textDocument": {"uri": )" +
                                                testing::json_string(uri(pack.armature)) +
                                                R"(, "version": 2}, "contentChanges": [{"text": )" +
                                                testing::json_string(kArmature) + "}]}");
    Message hover = client.response(
        client.request("textDocument/hover", testing::position_params(uri(pack.armature), 0, 0)));
    ASSERT_TRUE(hover);  // answered, whatever the check is doing
    ASSERT_TRUE(client.response(client.request("shutdown", "null")));  // every verdict is out
    client.notify("exit", "null");
    // The armature's verdicts in the order they came (read to the end): the newer version's
    // last, and none of the 100 MB version after it.
    std::vector<int> versions;
    while (Message m = client.diagnostics(uri(pack.armature)))
        versions.push_back((*m)["params"]["version"].GetInt());
    ASSERT_FALSE(versions.empty());
    EXPECT_EQ(versions.back(), 2);
    EXPECT_EQ(std::count(versions.begin(), versions.end(), 2), 1);
    EXPECT_EQ(client.finish(), 0);
}

}  // namespace
}  // namespace armlint
