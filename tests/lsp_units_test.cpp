// The language server's pieces, in process: framing (good and hostile headers), UTF-16
// positions over non-ASCII text, incremental edits, file URIs.
#include <gtest/gtest.h>
#include <unistd.h>

#include <thread>

#include "core/write_all.hpp"
#include "lsp/documents.hpp"
#include "lsp/framing.hpp"
#include "lsp/positions.hpp"
#include "lsp/uri.hpp"

namespace armlint::lsp {
namespace {

// A reader over `bytes`, written by another thread into a pipe (a pipe holds only 64 KiB).
struct PipeFeed {
    int fds[2];
    std::thread writer;
    explicit PipeFeed(std::string bytes) {
        EXPECT_EQ(::pipe(fds), 0);
        writer = std::thread([this, bytes = std::move(bytes)] {
            write_all(fds[1], bytes);
            ::close(fds[1]);
        });
    }
    ~PipeFeed() {
        writer.join();
        ::close(fds[0]);
    }
};

TEST(LspFraming, ReadsMessagesOneAfterTheOther) {
    PipeFeed feed(frame(R"({"a":1})") + "Content-Type: x\r\ncontent-length: 2\r\n\r\n{}");
    MessageReader reader(feed.fds[0]);
    std::string body, error;
    ASSERT_EQ(reader.next(body, error), ReadStatus::message);
    EXPECT_EQ(body, R"({"a":1})");
    ASSERT_EQ(reader.next(body, error), ReadStatus::message);
    EXPECT_EQ(body, "{}");
    EXPECT_EQ(reader.next(body, error), ReadStatus::end);
}

TEST(LspFraming, ABadHeaderIsReportedAndTheNextMessageStillRead) {
    PipeFeed feed("Content-Length: twelve\r\n\r\nNo-Length: 1\r\n\r\n" + frame("[1]"));
    MessageReader reader(feed.fds[0]);
    std::string body, error;
    EXPECT_EQ(reader.next(body, error), ReadStatus::bad_frame);
    EXPECT_NE(error.find("not a number"), std::string::npos) << error;
    EXPECT_EQ(reader.next(body, error), ReadStatus::bad_frame);
    EXPECT_NE(error.find("without Content-Length"), std::string::npos) << error;
    ASSERT_EQ(reader.next(body, error), ReadStatus::message);
    EXPECT_EQ(body, "[1]");
}

TEST(LspFraming, ATooLargeBodyIsSkippedUnread) {
    PipeFeed feed("Content-Length: 100\r\n\r\n" + std::string(100, 'x') + frame("{}"));
    MessageReader reader(feed.fds[0], 10);
    std::string body, error;
    EXPECT_EQ(reader.next(body, error), ReadStatus::bad_frame);
    EXPECT_NE(error.find("more than the 10"), std::string::npos) << error;
    ASSERT_EQ(reader.next(body, error), ReadStatus::message);
    EXPECT_EQ(body, "{}");
}

TEST(LspFraming, EndlessHeaderBytesAreDroppedNotHeld) {
    PipeFeed feed(std::string(kMaxHeaderBytes * 3, 'h') + "\r\n\r\n" + frame("{}"));
    MessageReader reader(feed.fds[0]);
    std::string body, error;
    ReadStatus status = reader.next(body, error);
    int bad = 0;
    while (status == ReadStatus::bad_frame) {
        ++bad;
        status = reader.next(body, error);
    }
    EXPECT_GE(bad, 1);
    ASSERT_EQ(status, ReadStatus::message);
    EXPECT_EQ(body, "{}");
}

TEST(LspFraming, AMessageCutShortIsTheEnd) {
    PipeFeed feed("Content-Length: 10\r\n\r\n{\"a\"");
    MessageReader reader(feed.fds[0]);
    std::string body, error;
    EXPECT_EQ(reader.next(body, error), ReadStatus::end);
}

TEST(LspPositions, CountUtf16UnitsNotBytes) {
    // "é" is 2 bytes and 1 unit, "€" 3 bytes and 1 unit, "😀" 4 bytes and 2 units.
    const std::string text = "{\"é€😀\": 1,\r\n \"x\": 2}";
    const LineIndex index(text);
    const std::size_t colon = text.find(':');
    EXPECT_EQ(index.position(colon), (LspPosition{0, 7}));  // { " é € 😀(2) "
    EXPECT_EQ(index.offset({0, 7}), colon);
    const std::size_t x = text.find('x');
    EXPECT_EQ(index.position(x), (LspPosition{1, 2}));
    EXPECT_EQ(index.offset({1, 2}), x);
    // Past a line's end: its end, before the \r\n; past the last line: the text's end.
    EXPECT_EQ(index.offset({0, 99}), text.find('\r'));
    EXPECT_EQ(index.offset({7, 0}), text.size());
    // Inside a character: that character's position.
    EXPECT_EQ(index.position(text.find("€") + 1), (LspPosition{0, 3}));
}

TEST(LspPositions, AByteOrderMarkTakesNoColumn) {
    const std::string text = "\xEF\xBB\xBF{}";
    const LineIndex index(text);
    EXPECT_EQ(index.position(3), (LspPosition{0, 0}));
    EXPECT_EQ(index.position(4), (LspPosition{0, 1}));
    EXPECT_EQ(index.offset({0, 1}), 4u);
}

TEST(LspDocuments, IncrementalChangesApplyInOrder) {
    const std::string text = "{\"é\": [1,\n 2]}";
    // Replace "2" (line 1, character 1) by "20", then insert before the é (after the quote).
    const std::string after = apply_changes(text, {{LspPosition{1, 1}, LspPosition{1, 2}, "20"},
                                                   {LspPosition{0, 2}, LspPosition{0, 2}, "a"},
                                                   {LspPosition{0, 4}, LspPosition{0, 4}, "b"}});
    EXPECT_EQ(after, "{\"aéb\": [1,\n 20]}");
    EXPECT_EQ(apply_changes(text, {{std::nullopt, std::nullopt, "whole"}}), "whole");
}

TEST(LspDocuments, ChangesAreNewTextsSoSnapshotsStay) {
    Documents docs;
    docs.open({"file:///a.json", "/a.json", 1, std::make_shared<const std::string>("ab")});
    const auto before = docs.overlays();
    ASSERT_TRUE(docs.change("file:///a.json", 2, {{LspPosition{0, 1}, LspPosition{0, 2}, "c"}}));
    EXPECT_EQ(*before->at("/a.json"), "ab");
    EXPECT_EQ(*docs.overlays()->at("/a.json"), "ac");
    EXPECT_EQ(docs.find("file:///a.json")->version, 2);
    EXPECT_FALSE(docs.change("file:///b.json", 1, {}));
}

TEST(LspUri, FileUrisDecodeAndEncode) {
    EXPECT_EQ(path_of_uri("file:///home/x/My%20Mod/a%C3%A9.json"), "/home/x/My Mod/aé.json");
    EXPECT_EQ(path_of_uri("file://localhost/a/../b.json"), "/b.json");
    EXPECT_EQ(path_of_uri("untitled:Untitled-1"), std::nullopt);
    EXPECT_EQ(path_of_uri("file://server/share/a.json"), std::nullopt);
    EXPECT_EQ(uri_of_path("/home/x/My Mod/aé.json"), "file:///home/x/My%20Mod/a%C3%A9.json");
    EXPECT_EQ(path_of_uri(uri_of_path("/a b/#c%.json")), "/a b/#c%.json");
}

}  // namespace
}  // namespace armlint::lsp
