// Every rule fires on its own bad sample, at the value its pointer names, and nothing fires on
// the good samples. Where on a line each fires is not written here a second time: the rule's
// own bad example places it (rule_examples_test.cpp, from the fragment), and every sample's
// line:column is in the reviewed golden output (tests/golden/check-samples.txt).
#include <gtest/gtest.h>

#include "armlint/rules.hpp"
#include "support/checking.hpp"

namespace armlint {
namespace {

using testing::check_file;
using testing::source_dir;

struct RuleCase {
    std::string_view code;
    std::string_view pointer;
};

// One case per rule: where in samples/bad/<rule-name>.json the rule must fire.
constexpr RuleCase kRuleCases[] = {
#include "rule_cases.inc"
};

const RuleCase* case_for(std::string_view code) {
    for (const RuleCase& c : kRuleCases) {
        if (c.code == code) return &c;
    }
    return nullptr;
}

class RuleSample : public ::testing::TestWithParam<Rule> {};

}  // namespace
// How GoogleTest names a Rule parameter in its output.
void PrintTo(const Rule& rule, std::ostream* os) {
    *os << rule.code << " " << rule.name;
}
namespace {

TEST_P(RuleSample, FiresAtTheValueItsPointerNames) {
    const Rule& rule = GetParam();
    const RuleCase* expected = case_for(rule.code);
    ASSERT_NE(expected, nullptr) << "no case for " << rule.code << " in rule_cases.inc";
    const std::string path = source_dir() + "/samples/bad/" + std::string(rule.name) + ".json";
    const auto checked = check_file(path, testing::options_for_examples(rule.id));
    const auto found = checked.with_code(rule.code);
    ASSERT_FALSE(found.empty()) << path << " does not trigger " << rule.code << ":\n"
                                << checked.describe();
    bool at_expected_place = false;
    for (const Diagnostic* d : found)
        at_expected_place |= d->pointer == expected->pointer;
    EXPECT_TRUE(at_expected_place)
        << rule.code << " expected at " << expected->pointer << ", got:\n"
        << checked.describe();
    EXPECT_EQ(found.front()->severity, rule.severity);
}

// Rules of one file; the pack rules have their samples in samples/pack (tests/pack_test.cpp).
std::vector<Rule> file_rules() {
    std::vector<Rule> out;
    for (const Rule& r : all_rules()) {
        if (r.kind != RuleKind::pack) out.push_back(r);
    }
    return out;
}

INSTANTIATE_TEST_SUITE_P(AllRules, RuleSample, ::testing::ValuesIn(file_rules()),
                         [](const auto& info) {
                             std::string name(info.param.code);
                             return name;
                         });

TEST(GoodSamples, HaveNoDiagnostics) {
    const auto files = testing::json_files_in(source_dir() + "/samples/good");
    ASSERT_GE(files.size(), 3u);
    for (const std::string& file : files) {
        const auto checked = check_file(file);
        EXPECT_TRUE(checked.diagnostics.empty()) << file << ":\n" << checked.describe();
    }
}

TEST(GoodSamples, NoRuleFiresWithSmallChunks) {
    // The lookback across chunk boundaries must not invent or lose diagnostics.
    for (const std::string& file : testing::json_files_in(source_dir() + "/samples/good")) {
        CheckOptions tiny;
        tiny.chunk_size = 16;
        EXPECT_TRUE(check_file(file, tiny).diagnostics.empty()) << file;
    }
}

TEST(BadSamples, SameDiagnosticsWithAnyChunkSize) {
    for (const std::string& file : testing::json_files_in(source_dir() + "/samples/bad")) {
        const std::string normal = check_file(file).describe();
        for (std::size_t chunk : {16, 17, 64, 1000}) {
            CheckOptions options;
            options.chunk_size = chunk;
            EXPECT_EQ(check_file(file, options).describe(), normal) << file << " chunk " << chunk;
        }
    }
}

TEST(BadSamples, OneFilePerRuleAndNoStrays) {
    std::size_t files = testing::json_files_in(source_dir() + "/samples/bad").size();
    EXPECT_EQ(files, file_rules().size());
    for (const Rule& r : file_rules())
        EXPECT_NE(case_for(r.code), nullptr) << r.code;
    EXPECT_EQ(std::size(kRuleCases), file_rules().size());
}

}  // namespace
}  // namespace armlint
