// Each grammar pattern is written twice, as a regex for the JSON Schema and as the function the
// checker calls: they must accept exactly the same strings. And a pattern over number keys must
// only admit keys inside the node's key range (so the schema rejects what E503 warns about).
#include <gtest/gtest.h>

#include <random>
#include <regex>
#include <string>
#include <vector>

#include "armlint/armature_grammar.hpp"
#include "armlint/java_numbers.hpp"

namespace armlint {
namespace {

std::vector<std::string> probe_strings() {
    std::vector<std::string> out = {"",
                                    "0",
                                    "1",
                                    "00",
                                    "01",
                                    "10",
                                    "-0",
                                    "-1",
                                    "+0",
                                    "+1",
                                    "0.",
                                    ".5",
                                    "0.5",
                                    "0.50",
                                    "1.0",
                                    "1.00",
                                    "1.5",
                                    "1.01",
                                    "-0.5",
                                    "2",
                                    "9",
                                    "1e1",
                                    "0x1",
                                    " 0",
                                    "0 ",
                                    "NaN",
                                    "!",
                                    "!a",
                                    "a!",
                                    "!transition:",
                                    "!transition:open",
                                    "!Transition:x",
                                    "x",
                                    "12",
                                    "2147483648",
                                    "0.99999999999",
                                    "1.00000001",
                                    "0.0",
                                    "-0.0",
                                    "1.",
                                    "1..0"};
    std::mt19937 random(12345);
    const std::string alphabet = "0123456789.-+e!atrnsio: ";
    for (int i = 0; i < 20000; ++i) {
        std::string s;
        const int length = static_cast<int>(random() % 8);
        for (int k = 0; k < length; ++k)
            s += alphabet[random() % alphabet.size()];
        out.push_back(s);
    }
    return out;
}

void expect_same(const TextPattern& pattern, const std::string& where) {
    const std::regex regex(std::string(pattern.regex), std::regex::ECMAScript);
    for (const std::string& s : probe_strings()) {
        EXPECT_EQ(std::regex_search(s, regex), pattern.matches(s))
            << where << ": `" << pattern.regex << "` and its function disagree on \"" << s << "\"";
    }
}

TEST(GrammarPatterns, RegexAndFunctionAgree) {
    int patterns = 0;
    for (const NodeSpec& spec : armature::grammar().nodes) {
        if (spec.pattern) expect_same(*spec.pattern, std::string(spec.label)), ++patterns;
        if (spec.key_pattern)
            expect_same(*spec.key_pattern, std::string(spec.label) + " keys"), ++patterns;
    }
    EXPECT_EQ(patterns, 3);  // element index keys, event time keys, event texts
}

TEST(GrammarPatterns, EventTimeKeysThatMatchAreInRange) {
    const NodeSpec& events = armature::spec(armature::Node::event_map);
    ASSERT_TRUE(events.key_pattern && events.key_range);
    int matched = 0;
    for (const std::string& s : probe_strings()) {
        if (!events.key_pattern->matches(s)) continue;
        ++matched;
        const std::optional<float> time = java_parse_float(s);
        ASSERT_TRUE(time.has_value()) << s;
        EXPECT_TRUE(events.key_range->contains(*time)) << s;
    }
    EXPECT_GT(matched, 20);
}

}  // namespace
}  // namespace armlint
