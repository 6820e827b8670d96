// What the fuzzers found (fuzz/README.md), kept in the normal suite: every input under
// tests/data/fuzz/ keeps the fuzz targets' invariants, and each finding has its own test of the
// answer it now gets.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "armlint/check.hpp"
#include "armlint/glob.hpp"
#include "support/checking.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace armlint {
namespace {

namespace fs = std::filesystem;
using testing::run_armlint;

std::string fuzz_data(const std::string& name) {
    return testing::source_dir() + "/tests/data/fuzz/" + name;
}

struct Found {
    std::vector<Diagnostic> diagnostics;
    Tally tally;
};

Found check_bytes(const std::string& bytes, FileKind kind, std::size_t chunk_size) {
    MemorySource source("input.json", bytes);
    CheckOptions options;
    options.chunk_size = chunk_size;
    FileCheck file = check_file(source, kind, options);
    Found found;
    found.diagnostics = take_in_file_order(file.sink, found.tally);
    locate(source, found.diagnostics);
    return found;
}

std::string describe(const Found& found) {
    std::string out;
    for (const Diagnostic& d : found.diagnostics) {
        out += fmt::format("{} [{}, {}) {}:{}-{}:{} {}\n", rule_info(d.rule).code, d.span.begin,
                           d.span.end, d.location.start.line, d.location.start.column,
                           d.location.end.line, d.location.end.column, d.message);
    }
    return out;
}

// fuzz_check's invariants on the inputs the fuzzers found: the same diagnostics at every chunk
// size, and every span inside the file.
TEST(FuzzRegression, EveryInputGivesTheSameDiagnosticsAtEveryChunkSize) {
    std::size_t inputs = 0;
    for (const auto& entry : fs::directory_iterator(fuzz_data(""))) {
        if (entry.path().extension() != ".json") continue;
        ++inputs;
        const std::string bytes = testing::read_file(entry.path().string());
        for (FileKind kind : {FileKind::armature, FileKind::block_model, FileKind::state_machine}) {
            const Found reference = check_bytes(bytes, kind, 64 * 1024);
            for (std::size_t chunk : {1, 2, 7, 4096}) {
                EXPECT_EQ(describe(check_bytes(bytes, kind, chunk)), describe(reference))
                    << entry.path() << " at chunk size " << chunk;
            }
            for (const Diagnostic& d : reference.diagnostics) {
                EXPECT_LE(d.span.begin, d.span.end) << entry.path();
                EXPECT_LE(d.span.end, bytes.size()) << entry.path() << "\n" << describe(reference);
            }
        }
    }
    EXPECT_GT(inputs, 0u);
}

// Finding (fuzz smoke, all three JSON targets): a form feed where a value starts ends a
// literal without being blank, so the lenient reader read an empty literal there forever, a
// patch each time, until memory ran out. Gson reads an empty literal as a syntax error.
TEST(FuzzRegression, AFormFeedWhereAValueStartsIsASyntaxError) {
    for (FileKind kind : {FileKind::armature, FileKind::state_machine}) {
        const Found found = check_bytes("{\"joints\": [\f\f], \"clips\": {}}", kind, 64 * 1024);
        const bool at_the_form_feed = std::any_of(
            found.diagnostics.begin(), found.diagnostics.end(),
            [](const auto& d) { return d.rule == RuleId::not_json && d.span.begin == 12; });
        EXPECT_TRUE(at_the_form_feed) << describe(found);
    }
}

// Finding: at the end of the input (an empty file, a file cut short) the diagnostic's span was
// one byte past the end of the file.
TEST(FuzzRegression, AtTheEndOfTheInputTheSpanIsEmpty) {
    const Found empty = check_bytes(testing::read_file(fuzz_data("check-empty.json")),
                                    FileKind::armature, 64 * 1024);
    ASSERT_EQ(empty.diagnostics.size(), 1u) << describe(empty);
    EXPECT_EQ(describe(empty), "S005 [0, 0) 1:1-1:1 the file holds no JSON value\n");
    const std::string cut = testing::read_file(fuzz_data("check-cut-short.json"));
    const Found cut_short = check_bytes(cut, FileKind::armature, 64 * 1024);
    ASSERT_FALSE(cut_short.diagnostics.empty());
    const Diagnostic& last = cut_short.diagnostics.back();
    EXPECT_EQ(last.span.begin, cut.size()) << describe(cut_short);
    EXPECT_EQ(last.span.end, cut.size()) << describe(cut_short);
    const auto run =
        run_armlint({"check", "--format", "concise", "-q", fuzz_data("check-empty.json")});
    EXPECT_EQ(run.exit_code, 1);
    EXPECT_NE(run.out.find("check-empty.json:1:1: error[S005]"), std::string::npos) << run.out;
}

// Findings: toml++ 3.3.0 reaches __builtin_unreachable (undefined behaviour) when it classifies
// some non-ASCII characters (U+00A1 to U+0499 among them): outside strings and comments in a
// valid file (`café = 1`), and anywhere in a broken one. armlint refuses those characters, and
// any non-ASCII character outside strings and comments, before toml++ reads the file.
TEST(FuzzRegression, TomlCharactersThatTomlxxCannotClassifyAreAConfigError) {
    const auto bare_key =
        run_armlint({"check", "--config", fuzz_data("config-non-ascii-bare-key.toml"),
                     "samples/good/door.json"});
    EXPECT_EQ(bare_key.exit_code, 2);
    EXPECT_NE(bare_key.err.find("config-non-ascii-bare-key.toml:3:4: error: armlint's TOML "
                                "reader cannot take the character U+0488"),
              std::string::npos)
        << bare_key.err;
    const auto broken =
        run_armlint({"check", "--config", fuzz_data("config-non-ascii-in-a-broken-value.toml"),
                     "samples/good/door.json"});
    EXPECT_EQ(broken.exit_code, 2);
    EXPECT_NE(broken.err.find("cannot take the character U+0496"), std::string::npos) << broken.err;
    // After a backslash, where an escape is expected (the guard skipped one byte of it).
    const auto escaped =
        run_armlint({"check", "--config", fuzz_data("config-non-ascii-escaped.toml"),
                     "samples/good/door.json"});
    EXPECT_EQ(escaped.exit_code, 2);
    EXPECT_NE(escaped.err.find("config-non-ascii-escaped.toml:1:6: error: armlint's TOML reader "
                               "cannot take the character U+FCFF"),
              std::string::npos)
        << escaped.err;
    const testing::TempDir dir("fuzz-toml");
    const std::string fine = dir.write("armlint.toml",
                                       "# \xE2\x82\xAC \xE6\x97\xA5\n"
                                       "exclude = [\"\xE2\x82\xAC/*.json\", '\xE6\x97\xA5', "
                                       "\"\"\"\xE2\x82\xAC\"\"\"]  # \xE2\x82\xAC\n"
                                       "include = [\"\"\"a\\\n   b\"\"\", '''\xE6\x97\xA5''"
                                       "''']\n");
    const auto accepted = run_armlint({"check", "--config", fine, "samples/good/door.json"});
    EXPECT_EQ(accepted.exit_code, 0) << accepted.err;
    const std::string outside = dir.write("outside.toml", "fail-on = \xE2\x82\xAC\n");
    const auto refused = run_armlint({"check", "--config", outside, "samples/good/door.json"});
    EXPECT_EQ(refused.exit_code, 2);
    EXPECT_NE(refused.err.find("outside.toml:1:11: error: a non-ASCII character outside a string "
                               "or a comment"),
              std::string::npos)
        << refused.err;
    const std::string after_backslash =
        dir.write("backslash.toml", "include = [\"\"\"a\\\n   \xE2\x82\xAC\"\"\"]\n");
    const auto cut = run_armlint({"check", "--config", after_backslash, "samples/good/door.json"});
    EXPECT_EQ(cut.exit_code, 2);
    EXPECT_NE(cut.err.find("backslash.toml:2:4: error: a non-ASCII character first after a "
                           "line-ending backslash"),
              std::string::npos)
        << cut.err;
}

// Finding: toml++'s error descriptions quote the text they stopped at (here a line break), and
// armlint printed them as they were, so a configuration could write control characters to the
// terminal or CI log. Every configuration error is printable now.
TEST(FuzzRegression, ConfigurationErrorsArePrintable) {
    const auto run =
        run_armlint({"check", "--config", fuzz_data("config-line-break-in-message.toml"),
                     "samples/good/door.json"});
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_NE(run.err.find("config-line-break-in-message.toml:1:7: error: Error while parsing "
                           "boolean: expected 'true', saw 't\\n'\n"),
              std::string::npos)
        << run.err;
}

// Finding: RapidJSON 1.1.0's full-precision conversion reads a zero written with a large exponent
// (`0e-45`) through __builtin_clzll(0), which is undefined, and the Release build got
// 1.8189894e-12 for it. armlint reads numbers at RapidJSON's normal precision, and converts a
// literal with an exponent again from its text (std::from_chars), as Java does: a zero, of the
// sign written.
TEST(FuzzRegression, ZeroWithALargeExponentIsZero) {
    const auto run = run_armlint({"sample", "--at", "0,0.25,0.5", "--format", "csv",
                                  fuzz_data("sample-zero-with-exponent.json")});
    EXPECT_EQ(run.exit_code, 0) << run.out << run.err;
    EXPECT_NE(run.out.find("c,0,lid,angle,0\n"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("c,0.25,lid,angle,-0\n"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("c,0.5,lid,angle,0\n"), std::string::npos) << run.out;
}

// Finding: a missing comma after a number was reported at the end of the token before it when
// the number took the walker's fast path, which depends on the '/' bytes loaded so far, so on
// the chunk size. It is reported right after the number at every chunk size.
TEST(FuzzRegression, MissingCommaAfterANumberIsReportedAfterTheNumber) {
    const std::string bytes =
        testing::read_file(fuzz_data("check-missing-comma-after-number.json"));
    const std::size_t brace = bytes.find("[0{") + 2;
    for (std::size_t chunk : {1, 3, 64 * 1024}) {
        const Found found = check_bytes(bytes, FileKind::armature, chunk);
        const auto it = std::find_if(
            found.diagnostics.begin(), found.diagnostics.end(),
            [](const Diagnostic& d) { return d.message == "missing `,` between two elements"; });
        ASSERT_NE(it, found.diagnostics.end()) << describe(found);
        EXPECT_EQ(it->span.begin, brace) << "chunk size " << chunk << "\n" << describe(found);
    }
}

// Finding: a string cut by a line break was placed at its opening quote only when the chunks
// still held reached back to it; otherwise at the line break. locate() finds the quote in the
// source now, and the span is the string up to and with the line break, at every chunk size.
TEST(FuzzRegression, StringCutByALineBreakIsTheStringUpToTheBreak) {
    const std::string bytes =
        testing::read_file(fuzz_data("check-string-cut-by-a-line-break.json"));
    const std::size_t quote = bytes.find("\"netherendingenergy:block/terra_mixer_bla{");
    const std::size_t line_break = bytes.find('\n', quote);
    for (std::size_t chunk : {1, 5, 64 * 1024}) {
        const Found found = check_bytes(bytes, FileKind::armature, chunk);
        const auto it = std::find_if(
            found.diagnostics.begin(), found.diagnostics.end(), [](const Diagnostic& d) {
                return d.message == "the string has no closing quote on its line";
            });
        ASSERT_NE(it, found.diagnostics.end()) << describe(found);
        EXPECT_EQ(it->span.begin, quote) << "chunk size " << chunk;
        EXPECT_EQ(it->span.end, line_break + 1) << "chunk size " << chunk;
    }
}

// Finding: a trailing comma followed by a comment line longer than the two chunks the stream
// held (`"linear",` then `//   "samples": [0, 45, 90]` then `}`) was found only when the chunks
// reached back to the comma. Bytes the chunks no longer hold are read again from the source now.
TEST(FuzzRegression, TrailingCommaBeforeALongCommentIsFoundAtEveryChunkSize) {
    const std::string bytes =
        testing::read_file(fuzz_data("check-trailing-comma-before-a-long-comment.json"));
    const std::size_t comma = bytes.find("\"linear\",") + std::string("\"linear\"").size();
    for (std::size_t chunk : {1, 16, 17, 64 * 1024}) {
        const Found found = check_bytes(bytes, FileKind::armature, chunk);
        const auto it =
            std::find_if(found.diagnostics.begin(), found.diagnostics.end(),
                         [](const Diagnostic& d) { return d.rule == RuleId::trailing_comma; });
        ASSERT_NE(it, found.diagnostics.end()) << "chunk size " << chunk << "\n" << describe(found);
        EXPECT_EQ(it->span.begin, comma) << "chunk size " << chunk;
    }
}

// Finding: a message that quotes a number as written (`the weight `555...` is outside [0, 1]`)
// read it back from the chunks the stream still held, so a number longer than a chunk was quoted
// cut short, at a length that depended on the chunk size. The walker now reads a number's text
// back from wherever it is (the chunks held, or the source again), and the message quotes all
// of it.
TEST(FuzzRegression, LongNumbersAreQuotedTheSameAtEveryChunkSize) {
    const std::string bytes = testing::read_file(fuzz_data("check-long-number-quoted.json"));
    const Found reference = check_bytes(bytes, FileKind::armature, 64 * 1024);
    const std::size_t begin = bytes.find("1.0555");
    const std::string literal = bytes.substr(begin, bytes.find(']', begin) - begin);
    EXPECT_NE(describe(reference).find("the weight `" + literal + "`"), std::string::npos)
        << describe(reference);
    for (std::size_t chunk : {1, 7, 16})
        EXPECT_EQ(describe(check_bytes(bytes, FileKind::armature, chunk)), describe(reference));
}

}  // namespace
}  // namespace armlint

namespace armlint {
namespace {

// fuzz_config found a glob of 25 stars that took more than 15 s to match against a deep path
// (backtracking without memory). A pull request's armlint.toml is read in CI: the run must stay
// fast, and the glob must still mean what it says.
TEST(FuzzRegression, AGlobOfManyStarsMatchesInBoundedTime) {
    const std::string deep = "a/b/c/d/e/f/g/h/i/j/k/l/m/n/o/p/q/r/s/t/u/v/w/x/y/z/aa/generatedoff";
    // The work, counted rather than timed: each (pattern, path) position is tried at most once
    // for each folder on the way down, where backtracking without memory tries ~10^9.
    const std::string stars = "*************************/a*/generatedon";
    std::size_t tries = 0;
    EXPECT_FALSE(glob_match(stars, deep, &tries));
    EXPECT_GT(tries, 0u);
    EXPECT_LE(tries, (stars.size() + 1) * (deep.size() + 1) * 28) << "positions tried";
    EXPECT_TRUE(glob_match("*************************/a*/generatedoff", deep));
    EXPECT_TRUE(glob_match("**/**/**/**/**/**/**/**/**/**/**/aa/*off", deep));
    EXPECT_FALSE(glob_match("**/**/**/**/**/**/**/**/**/**/**/ab/*off", deep));
    const auto run = testing::run_armlint(
        {"check", "--config", fuzz_data("config-glob-backtracking.toml"), "-q", "samples/good"});
    EXPECT_EQ(run.exit_code, 0) << run.err;
}

}  // namespace
}  // namespace armlint
