// Whatever bytes a file holds (invalid UTF-8, NUL, escape sequences, line breaks, bidirectional
// overrides) in its keys, values and event texts, every output format is strict UTF-8 without
// control characters, and the JSON formats stay JSON.
#include <gtest/gtest.h>
#include <rapidjson/document.h>

#include <string>

#include "armlint/utf8.hpp"
#include "support/process.hpp"

namespace armlint {
namespace {

using testing::run_armlint;

// Hostile text in every place a message quotes: a key, a loop string, a variable, an event time
// and an event text, a joint name, and raw bytes (\xFF, \x1B) in the source line itself.
const std::string kHostile =
    "{\"joints\": {\"l\\u0000d\xFF\": {\"0\\n\": [1]}}, \"k\\u001b[2J\xC3\": 1,\n"
    " \"clips\": {\"o\\u202Epen\": {\"loop\": \"tr\\u0007\xFE"
    "e\", \"joint_clips\": {\"j\\r\": [\n"
    "  {\"variable\": \"offset_\\u0000\\u009b\", \"type\": \"uniform\", \"interpolation\": "
    "\"linear\", \"samples\": [0, 1]}]},\n"
    "  \"events\": {\"0.5\\t\": \"!\\u001b]8;;x\\u0007\xE9\", \"\xF0\x9F\": 5}}}} \x1B[0m";

bool clean_utf8(const std::string& out, std::string& why) {
    if (!is_valid_utf8(out)) return why = "invalid UTF-8", false;
    for (std::size_t i = 0; i < out.size(); ++i) {
        const auto c = static_cast<unsigned char>(out[i]);
        if ((c < 0x20 && c != '\n' && c != '\t') || c == 0x7F) {
            why = "control character " + std::to_string(c) + " at byte " + std::to_string(i) +
                  ": ..." + out.substr(i > 40 ? i - 40 : 0, 80);
            return false;
        }
    }
    return true;
}

class PrintableOutput : public ::testing::TestWithParam<const char*> {};

TEST_P(PrintableOutput, IsStrictUtf8WithoutControlCharacters) {
    const std::string format = GetParam();
    const auto run = run_armlint({"check", "--format", format, "--color", "never",
                                  "--stdin-filename", "x\x1b\xFF.json", "-"},
                                 kHostile);
    EXPECT_EQ(run.exit_code, 1) << run.err;
    EXPECT_FALSE(run.out.empty());
    std::string why;
    EXPECT_TRUE(clean_utf8(run.out, why)) << format << ": " << why;
    EXPECT_TRUE(clean_utf8(run.err, why)) << format << " (stderr): " << why;
    if (format == "json" || format == "sarif") {
        rapidjson::Document doc;
        EXPECT_FALSE(doc.Parse(run.out.c_str()).HasParseError()) << run.out.substr(0, 500);
    }
}

INSTANTIATE_TEST_SUITE_P(EveryFormat, PrintableOutput,
                         ::testing::Values("text", "concise", "json", "sarif", "github", "junit"));

TEST(PrintableOutput, ExplainPrintsItsExamplesPrintably) {
    const auto run = run_armlint({"explain", "S004"});
    EXPECT_EQ(run.exit_code, 0);
    std::string why;
    EXPECT_TRUE(clean_utf8(run.out, why)) << why;
    EXPECT_NE(run.out.find("\\xE9"), std::string::npos) << run.out;
}

TEST(PrintableOutput, SampleTablesOfHostileNamesAreStrictUtf8) {
    const std::string file =
        "{\"joints\": {\"l\xFF\": {\"0\": [1]}}, \"clips\": {\"c\\u001b\": {\"loop\": true, "
        "\"joint_clips\": {\"l\xFF\": [{\"variable\": \"offset_x\", \"type\": \"uniform\", "
        "\"interpolation\": \"linear\", \"samples\": [0, 1]}]}, \"events\": {\"0.5\": "
        "\"a\xFE\"}}}}";
    const std::string path = ::testing::TempDir() + "/armlint-hostile.json";
    FILE* f = std::fopen(path.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    std::fwrite(file.data(), 1, file.size(), f);
    std::fclose(f);
    for (const char* format : {"json", "csv"}) {
        const auto run = run_armlint({"sample", path, "--format", format, "--poll", "0:0.9"});
        EXPECT_EQ(run.exit_code, 0) << run.err;
        EXPECT_TRUE(is_valid_utf8(run.out)) << format;
    }
}

}  // namespace
}  // namespace armlint
