// Where a file's bytes come from (core/source.cpp): a small regular file is read whole on its
// first read, so every later reader (the sniff, the check, the locator) sees those bytes; a big
// one is read where asked. A file rewritten between its open and its (first) read is said to
// have changed; a big one, rewritten at any time while it is read.
#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <optional>
#include <string>

#include "armlint/source.hpp"
#include "support/temp_dir.hpp"

namespace armlint {
namespace {

std::string read_all(Source& source) {
    std::string out;
    char chunk[7];
    for (std::size_t n; (n = source.read_at(out.size(), chunk, sizeof chunk)) > 0;)
        out.append(chunk, n);
    return out;
}

constexpr const char* kSmall = R"({"joints": {}, "clips": {}})";

// `dir`/a.json holding kSmall, opened.
std::unique_ptr<FileSource> open_small(const testing::TempDir& dir, std::string& path) {
    path = dir.write("a.json", kSmall);
    std::string error;
    auto source = FileSource::open(path, error);
    EXPECT_TRUE(source) << error;
    return source;
}

TEST(FileSource, ASmallFileIsOneSnapshot) {
    testing::TempDir dir("source-small");
    std::string path;
    auto source = open_small(dir, path);
    ASSERT_TRUE(source);
    EXPECT_EQ(read_all(*source), R"({"joints": {}, "clips": {}})");
    EXPECT_EQ(source->read_problem(), "");
    std::ofstream(path, std::ios::binary | std::ios::trunc) << R"({"other": 1})";
    // The bytes the check read are the ones placed: one read, one snapshot, as if the file had
    // changed after the run (no second fstat per file).
    EXPECT_EQ(read_all(*source), R"({"joints": {}, "clips": {}})");
    EXPECT_EQ(source->read_problem(), "");
}

TEST(FileSource, ASmallFileChangedBeforeItsReadIsSaid) {
    testing::TempDir dir("source-small-changed");
    std::string path;
    auto source = open_small(dir, path);
    ASSERT_TRUE(source);
    std::ofstream(path, std::ios::binary | std::ios::trunc) << R"({"other": 1})";
    EXPECT_EQ(read_all(*source), R"({"other": 1})");
    EXPECT_EQ(source->read_problem(), "the file changed while it was read");
}

// The pipeline keeps a small file's bytes from its check to its report: given away once, they
// are the bytes read, and the source reads nothing after.
TEST(FileSource, ASmallFilesBytesAreGivenAwayOnce) {
    testing::TempDir dir("source-release");
    const std::string path = dir.write("a.json", R"({"joints": {}})");
    std::string error;
    auto source = FileSource::open(path, error);
    ASSERT_TRUE(source) << error;
    EXPECT_FALSE(source->release_bytes());  // not read yet: nothing held
    EXPECT_EQ(read_all(*source), R"({"joints": {}})");
    const std::optional<std::string> bytes = source->release_bytes();
    ASSERT_TRUE(bytes);
    EXPECT_EQ(*bytes, R"({"joints": {}})");
    EXPECT_FALSE(source->release_bytes());
    char c = 0;
    EXPECT_EQ(source->read_at(0, &c, 1), 0u);
    EXPECT_EQ(source->read_problem(), "");
}

TEST(FileSource, ABigFileIsReadWhereAsked) {
    testing::TempDir dir("source-big");
    const std::string text(200000, ' ');
    const std::string path = dir.write("big.json", text + "{}");
    std::string error;
    auto source = FileSource::open(path, error);
    ASSERT_TRUE(source) << error;
    char end[4] = {};
    EXPECT_EQ(source->read_at(text.size(), end, sizeof end), 2u);
    EXPECT_EQ(std::string(end, 2), "{}");
    EXPECT_EQ(read_all(*source).size(), text.size() + 2);
}

}  // namespace
}  // namespace armlint
