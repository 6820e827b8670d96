// Hostile inputs through the real binary (issue 13): each ends in a diagnostic or an unreadable
// report, with the exit status that says so, ending by itself in bounded memory, and the other
// files of the same run are still checked. Big inputs are written as they are read (a pipe from the
// test) or generated once into a temporary folder.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>

#include "support/fixtures.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace armlint {
namespace {

namespace fs = std::filesystem;
using testing::run_armlint;
using testing::TempDir;

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
// The sanitizers make every byte about ten times dearer: the files that are read to their end are
// a tenth as big under them.
constexpr std::size_t kSanitizerScale = kSanitized ? 10 : 1;
// The million-key files, a tenth as big under the sanitizers (as in scale_test.cpp).
constexpr std::size_t kKeys = kSanitized ? 100000 : 1000000;

// A file with one V401, checked beside every hostile input: it must still be reported.
constexpr const char* kBad = testing::kV401Armature;

// "In bounded time", without timing anything: the run ended by itself, before the hang guard
// (support/process.hpp) killed it. Reading past a limit, or work that grows faster than the
// input, would meet the guard; what the run read and kept is asserted beside it (bytes written to
// its input, peak memory).
void expect_ended(const testing::ProcessResult& run) {
    EXPECT_FALSE(run.hung) << "still running after " << testing::kHangGuardSeconds << " s";
    EXPECT_EQ(run.signal, 0) << "killed by signal " << run.signal;
}

// Writes `head`, `count` times `each(i)`, then `tail` to `path`.
template <typename Each>
void write_generated(const std::string& path, const std::string& head, std::size_t count, Each each,
                     const std::string& tail) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    std::fputs(head.c_str(), f);
    for (std::size_t i = 0; i < count; ++i)
        std::fputs(each(i).c_str(), f);
    std::fputs(tail.c_str(), f);
    std::fclose(f);
}

TEST(Hostile, GigabyteOfWhitespaceOnStandardInputIsReadOnlyUpToTheLimit) {
    TempDir dir("hostile-stdin");
    const std::string bad = dir.write("bad.json", kBad);
    const std::string spaces(1 << 20, ' ');
    std::size_t written = 0;
    auto gigabyte = [&]() -> std::string_view {
        if (written >= 1000u * 1000 * 1000) return {};
        written += spaces.size();
        return spaces;
    };
    const auto run = testing::run_process(
        {ARMLINT_BINARY, "check", "--format", "concise", "-q", "-", bad}, gigabyte);
    expect_ended(run);
    EXPECT_EQ(run.exit_code, 2) << run.out << run.err;
    EXPECT_NE(run.out.find("<stdin>: error: cannot read the file: more than --max-file-size "
                           "67108864 bytes (read no further)"),
              std::string::npos)
        << run.out;
    EXPECT_NE(run.out.find("bad.json:2:40: error[V401]"), std::string::npos) << run.out;
    EXPECT_LT(written, 200u << 20) << "armlint read on past the limit";
    if (!kSanitized) {
        EXPECT_LT(run.max_rss_kib, 160 * 1024) << "peak RSS in KiB";
    }
}

TEST(Hostile, WhitespaceUnderTheLimitIsAnEmptyDocument) {
    const auto run =
        run_armlint({"check", "--format", "concise", "-q", "--max-file-size", "2000000", "-"},
                    std::string(1000000, ' ') + "\n\t\r\n");
    EXPECT_EQ(run.exit_code, 1);
    EXPECT_NE(run.out.find("error[S005]"), std::string::npos) << run.out;
}

// The same gigabyte as a file on disk: files are streamed whatever their size, so it is read to
// its end, in chunks, and is an empty document. (A tenth of it under the sanitizers.)
TEST(Hostile, GigabyteFileOfWhitespaceIsStreamedInBoundedMemory) {
    TempDir dir("hostile-big-file");
    const std::string bad = dir.write("bad.json", kBad);
    const std::string big = (fs::path(dir.path()) / "blank.json").string();
    const std::string spaces(1 << 20, ' ');
    write_generated(
        big, "", kSanitized ? 100 : 1000, [&](std::size_t) { return spaces; }, "\n");
    const auto run = run_armlint({"check", "--format", "concise", "-q", big, bad});
    expect_ended(run);
    EXPECT_EQ(run.exit_code, 1) << run.out << run.err;
    const std::size_t line = run.out.find("blank.json:");
    ASSERT_NE(line, std::string::npos) << run.out;
    const std::string report = run.out.substr(line, run.out.find('\n', line) - line);
    EXPECT_NE(report.find("error[S005]"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("bad.json:2:40: error[V401]"), std::string::npos) << run.out;
    if (!kSanitized) {
        EXPECT_LT(run.max_rss_kib, 32 * 1024) << "peak RSS in KiB";
    }
}

TEST(Hostile, MillionKeysInOneObjectInBoundedMemory) {
    TempDir dir("hostile-keys");
    const std::string path = dir.str() + "/keys.json";
    write_generated(
        path, R"({"joints": {)", kKeys,
        [](std::size_t i) { return fmt::format(R"({}"j{}": {{"0": [1]}})", i ? "," : "", i); },
        R"(}, "clips": {}})");
    const std::string bad = dir.write("bad.json", kBad);
    const auto run = run_armlint({"check", "--format", "concise", path, bad});
    expect_ended(run);
    EXPECT_EQ(run.exit_code, 1) << run.out.substr(0, 2000);
    EXPECT_NE(run.out.find("bad.json:2:40: error[V401]"), std::string::npos);
    // A million joints that no clip uses: each is an info, counted and not shown.
    EXPECT_NE(run.out.find(fmt::format("1 error, 0 warnings ({} infos hidden", kKeys)),
              std::string::npos)
        << run.out.substr(run.out.size() > 500 ? run.out.size() - 500 : 0);
    // Each joint's key and facts are kept (duplicates, the pack rules): about 350 bytes a joint
    // today (350 MB for this 22 MB file), which bounds it but is more than it needs.
    if (!kSanitized) {
        EXPECT_LT(run.max_rss_kib, 512 * 1024) << "peak RSS in KiB";
    }
}

TEST(Hostile, MillionDuplicateKeysInFlatMemory) {
    TempDir dir("hostile-duplicates");
    const std::string path = dir.str() + "/duplicates.json";
    write_generated(
        path, R"({"joints": {)", kKeys,
        [](std::size_t i) { return fmt::format(R"({}"j": {{"0": [1]}})", i ? "," : ""); },
        R"(}, "clips": {}})");
    const auto run = run_armlint({"check", "--format", "concise", path});
    expect_ended(run);
    EXPECT_EQ(run.exit_code, 0) << run.out.substr(0, 2000);
    EXPECT_NE(run.out.find("warning[K101]"), std::string::npos);
    EXPECT_NE(run.out.find(fmt::format("0 errors, {} warnings", kKeys - 1)), std::string::npos)
        << run.out.substr(run.out.size() > 500 ? run.out.size() - 500 : 0);
    if (!kSanitized) {
        EXPECT_LT(run.max_rss_kib, 32 * 1024) << "peak RSS in KiB";
    }
}

// A 10,000-digit number where armlint reads a float: a weight and a sample (values, parsed by
// RapidJSON) and an event time (a key, parsed like Float.parseFloat). The digits after a point
// are fine; as a whole number they are too big even for a double.
TEST(Hostile, TenThousandDigitNumbers) {
    const std::string digits(10000, '7');
    auto check = [](const std::string& json) {
        auto run = run_armlint({"check", "--format", "concise", "-q", "-"}, json);
        expect_ended(run);
        if (!kSanitized) {
            EXPECT_LT(run.max_rss_kib, 32 * 1024) << "peak RSS in KiB";
        }
        return run;
    };
    const auto weight = check(R"({"joints": {"lid": {"0": [)" + digits + R"(]}}, "clips": {}})");
    EXPECT_EQ(weight.exit_code, 1) << weight.out;
    // Gson reads it as Infinity, and so does armlint, which reads on past it.
    EXPECT_NE(weight.out.find("<stdin>:1:27: error[J206]: the weight `7777"), std::string::npos)
        << weight.out;
    EXPECT_NE(weight.out.find("` is beyond double range, so infinite"), std::string::npos)
        << weight.out;
    const std::string clip =
        R"({"joints": {"lid": {"0": [1]}}, "clips": {"open": {"loop": true, "joint_clips": )";
    const auto samples =
        check(clip +
              R"({"lid": [{"variable": "angle", "type": "uniform", "interpolation": "linear", )"
              R"("samples": [0.)" +
              digits + ", -" + digits + R"(]}]}, "events": {}}}})");
    EXPECT_EQ(samples.exit_code, 1) << samples.out;
    EXPECT_NE(samples.out.find("error[V405]: the sample `-7777"), std::string::npos) << samples.out;
    EXPECT_EQ(samples.out.find("error["), samples.out.rfind("error[")) << "one error only";
    const auto events =
        check(clip + R"({}, "events": {"0.)" + digits + R"(": "a", ")" + digits + R"(": "b"}}}})");
    EXPECT_EQ(events.exit_code, 1) << events.out.substr(0, 300);
    EXPECT_NE(events.out.find("error[E502]: the event time `7777"), std::string::npos)
        << events.out.substr(0, 300);
}

// `armlint check` given a directory where a file is meant, and a file where a directory is.
TEST(Hostile, DirectoryWhereAFileIsExpected) {
    TempDir dir("hostile-directory");
    const std::string bad = dir.write("bad.json", kBad);
    dir.write("named.json/armatures/inner.json", kBad);
    // A folder named like a file is walked as the folder it is.
    const auto walked =
        run_armlint({"check", "--format", "concise", "-q", dir.str() + "/named.json", bad});
    EXPECT_EQ(walked.exit_code, 1) << walked.out << walked.err;
    EXPECT_NE(walked.out.find("inner.json:2:40: error[V401]"), std::string::npos) << walked.out;
    EXPECT_NE(walked.out.find("bad.json:2:40: error[V401]"), std::string::npos) << walked.out;
    // Where only a file will do, the run stops before checking anything, with a usage error.
    const auto config = run_armlint({"check", "--config", dir.str(), bad});
    EXPECT_EQ(config.exit_code, 2) << config.out;
    EXPECT_NE(config.err.find("it is a folder, not a file"), std::string::npos) << config.err;
    const auto report = run_armlint({"check", "--format", "json=" + dir.str(), bad});
    EXPECT_EQ(report.exit_code, 2) << report.out;
    EXPECT_NE(report.err.find("armlint: cannot write " + dir.str()), std::string::npos)
        << report.err;
}

TEST(Hostile, FileWhereADirectoryIsExpected) {
    TempDir dir("hostile-not-a-directory");
    const std::string bad = dir.write("bad.json", kBad);
    const auto inside = run_armlint({"check", "--format", "concise", "-q", bad + "/x.json", bad});
    EXPECT_EQ(inside.exit_code, 2) << inside.out;
    EXPECT_NE(inside.out.find("bad.json/x.json: error: cannot read the file: Not a directory"),
              std::string::npos)
        << inside.out;
    EXPECT_NE(inside.out.find("bad.json:2:40: error[V401]"), std::string::npos) << inside.out;
    const auto assets = run_armlint({"check", "--assets", bad, bad});
    EXPECT_EQ(assets.exit_code, 2) << assets.out;
    EXPECT_NE(assets.err.find("Directory is actually a file"), std::string::npos) << assets.err;
}

// Mode 000 means nothing to root, which CI runs the tests as: the check runs as `nobody`.
TEST(Hostile, UnreadableFileIsReportedAndTheOthersAreChecked) {
    std::vector<std::string> as_user;
    if (::geteuid() == 0) {
        if (::access("/usr/bin/setpriv", X_OK) != 0) GTEST_SKIP() << "root, and no setpriv";
        as_user = {"/usr/bin/setpriv", "--reuid=65534", "--regid=65534", "--clear-groups"};
    }
    TempDir dir("hostile-unreadable");
    const std::string bad = dir.write("bad.json", kBad);
    const std::string secret = dir.write("secret.json", kBad);
    fs::permissions(secret, fs::perms::none);
    std::vector<std::string> argv = as_user;
    argv.insert(argv.end(),
                {ARMLINT_BINARY, "check", "--format", "concise", "-q", "--no-config", secret, bad});
    const auto run = testing::run_process(argv, {}, {}, dir.str());
    expect_ended(run);
    EXPECT_EQ(run.exit_code, 2) << run.out << run.err;
    EXPECT_NE(run.out.find("secret.json: error: cannot read the file: Permission denied"),
              std::string::npos)
        << run.out << run.err;
    EXPECT_NE(run.out.find("bad.json:2:40: error[V401]"), std::string::npos) << run.out;
}

// A valid armature of about `megabytes` MB: one clip with a long sample array.
void write_long_armature(const std::string& path, std::size_t megabytes) {
    std::string row;
    for (int i = 0; i < 100; ++i)
        row += "0.25, 0.5, ";
    row += "\n";
    write_generated(
        path,
        R"({"joints": {"j": {"0": [1]}}, "clips": {"c": {"loop": true, "joint_clips": {"j": [)"
        R"({"variable": "offset_y", "type": "uniform", "interpolation": "linear", "samples": [)",
        megabytes * 1024 * 1024 / row.size(), [&](std::size_t) { return row; },
        R"(0]}]}, "events": {}}}})");
}

// Runs `change(path)` over and over while armlint checks `path` and bad.json.
template <typename Change>
testing::ProcessResult check_while_changing(const TempDir& dir, const std::string& path,
                                            Change change) {
    const std::string bad = dir.write("bad.json", kBad);
    std::atomic<bool> done{false};
    std::thread writer([&] {
        while (!done) {
            change(path);
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
    });
    const auto run = run_armlint({"check", "--format", "concise", "-q", path, bad});
    done = true;
    writer.join();
    return run;
}

TEST(Hostile, FileThatGrowsWhileItIsReadIsReported) {
    TempDir dir("hostile-grows");
    const std::string path = dir.str() + "/growing.json";
    write_long_armature(path, 40 / kSanitizerScale);
    const auto run = check_while_changing(dir, path, [](const std::string& p) {
        std::FILE* f = std::fopen(p.c_str(), "ab");
        std::fputs(std::string(4096, ' ').c_str(), f);
        std::fclose(f);
    });
    expect_ended(run);
    EXPECT_EQ(run.exit_code, 2) << run.out;
    EXPECT_NE(run.out.find("growing.json: error: cannot read the file: the file changed while it "
                           "was read"),
              std::string::npos)
        << run.out;
    EXPECT_NE(run.out.find("bad.json:2:40: error[V401]"), std::string::npos) << run.out;
    if (!kSanitized) {
        EXPECT_LT(run.max_rss_kib, 32 * 1024) << "peak RSS in KiB";
    }
}

TEST(Hostile, FileThatShrinksWhileItIsReadIsReported) {
    TempDir dir("hostile-shrinks");
    const std::string path = dir.str() + "/shrinking.json";
    write_long_armature(path, 40 / kSanitizerScale);
    const auto run = check_while_changing(dir, path, [](const std::string& p) {
        std::error_code ec;
        const auto size = fs::file_size(p, ec);
        if (!ec && size > 65536) fs::resize_file(p, size - 65536, ec);
    });
    expect_ended(run);
    // Either the cut lands while armlint reads the file (it says so, exit 2), or, on a slow
    // (sanitized) run, before armlint opens it: then it is a file cut short (S001, exit 1).
    const bool changed = run.out.find(
                             "shrinking.json: error: cannot read the file: the file "
                             "changed while it was read") != std::string::npos;
    const bool cut = run.out.find("shrinking.json:") != std::string::npos &&
                     run.out.find("error[S001]") != std::string::npos;
    EXPECT_TRUE(changed || cut) << run.out;
    EXPECT_EQ(run.exit_code, changed ? 2 : 1) << run.out;
    EXPECT_NE(run.out.find("bad.json:2:40: error[V401]"), std::string::npos) << run.out;
    if (!kSanitized) {
        EXPECT_LT(run.max_rss_kib, 32 * 1024) << "peak RSS in KiB";
    }
}

// --max-depth moves rule S008's limit; one level over it is reported, the limit itself is not.
TEST(Hostile, MaxDepthIsTheLimitOfRuleS008) {
    auto nested = [](std::size_t levels) {
        // Below the root, the clip map is level 1 and the clip level 2; each bracket of the
        // unknown key's value is one more.
        return R"({"joints": {}, "clips": {"c": {"loop": true, "joint_clips": {}, "events": {},)"
               R"( "deep": )" +
               std::string(levels - 2, '[') + std::string(levels - 2, ']') + "}}}";
    };
    const auto at =
        run_armlint({"check", "--format", "concise", "--max-depth", "40", "-"}, nested(40));
    EXPECT_EQ(at.exit_code, 0) << at.out;
    const auto over =
        run_armlint({"check", "--format", "concise", "--max-depth", "40", "-"}, nested(41));
    EXPECT_EQ(over.exit_code, 1) << over.out;
    EXPECT_NE(over.out.find("error[S008]: values are nested more than 40 levels deep under "
                            "`clips`"),
              std::string::npos)
        << over.out;
    EXPECT_EQ(run_armlint({"check", "-"}, nested(41)).exit_code, 0);
    EXPECT_EQ(run_armlint({"check", "--max-depth", "0", "-"}, nested(41)).exit_code, 2);
}

}  // namespace
}  // namespace armlint
