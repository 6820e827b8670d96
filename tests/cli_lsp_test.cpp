// `armlint lsp` through the real binary: the lifecycle (initialize, shutdown, exit, file
// watchers) and hostile input (bad frames, bad JSON, unknown methods, cancellation, a 100 MB
// buffer). The diagnostics and the other capabilities have files of their own.
#include <gtest/gtest.h>
#include <rapidjson/document.h>

#include <algorithm>
#include <filesystem>

#include "pack/input_path.hpp"
#include "support/lsp_client.hpp"
#include "support/lsp_pack.hpp"
#include "support/process.hpp"

namespace armlint {
namespace {

using namespace testing;  // the LSP test driver and the sample pack (tests/support)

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
