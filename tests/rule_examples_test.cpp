// Every rule's own examples, as `armlint explain` and the SARIF help show them: the bad one makes
// the rule fire, the good one does not, and the armature they are edits of is clean.
// tests/schema_validate.py runs the same documents through the JSON Schema.
#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "armlint/rules.hpp"
#include "support/checking.hpp"

namespace armlint {
namespace {

using testing::check_text;

TEST(RuleExamples, TheBaseArmatureIsClean) {
    const auto checked = check_text(std::string(kExampleArmature));
    EXPECT_TRUE(checked.diagnostics.empty()) << checked.describe();
}

class RuleExample : public ::testing::TestWithParam<Rule> {};

TEST_P(RuleExample, BadFiresAndGoodDoesNot) {
    const Rule& rule = GetParam();
    // A thousand levels of nesting do not fit an example; samples/bad/deep-nesting.json has them.
    if (rule.id == RuleId::deep_nesting) GTEST_SKIP() << "the example only sketches the nesting";
    if (rule.kind == RuleKind::pack) {
        GTEST_SKIP() << "a pack rule needs several files: tests/pack_test.cpp runs samples/pack";
    }
    const std::string bad = example_document(rule, rule.bad);
    const std::string good = example_document(rule, rule.good);
    ASSERT_NE(bad, good) << rule.code << ": the target `" << rule.example_target
                         << "` is not in the base armature";
    const auto bad_checked = check_text(bad, testing::options_for_examples(rule.id));
    EXPECT_FALSE(bad_checked.with_code(rule.code).empty())
        << rule.code << " does not fire on its bad example:\n"
        << bad << "\n"
        << bad_checked.describe();
    const auto good_checked = check_text(good, testing::options_for_examples(rule.id));
    EXPECT_TRUE(good_checked.with_code(rule.code).empty())
        << rule.code << " fires on its good example:\n"
        << good << "\n"
        << good_checked.describe();
}

// The object or array that holds offset `at` of a JSON text: [its opening bracket, its closing
// one]; the whole text when none does.
std::pair<std::size_t, std::size_t> enclosing_container(const std::string& text, std::size_t at) {
    std::vector<std::size_t> open;
    std::size_t begin = 0;
    bool found = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (c == '"') {
            for (++i; i < text.size() && text[i] != '"'; ++i)
                i += text[i] == '\\';
            continue;
        }
        if (i == at && !open.empty() && !found) begin = open.back(), found = true;
        if (c == '{' || c == '[') open.push_back(i);
        if ((c == '}' || c == ']') && !open.empty()) {
            if (found && open.back() == begin) return {begin, i};
            open.pop_back();
        }
    }
    return {0, text.size()};
}

// Where a rule fires comes from its own bad example, not from a hand-entered line and column:
// inside the object or array the fragment edits in the base armature (the base is clean, so
// nothing outside the edit can be the cause; a rule about what an object lacks, or about its
// other members, fires on that object).
TEST_P(RuleExample, BadFiresWhereItsFragmentIs) {
    const Rule& rule = GetParam();
    if (rule.id == RuleId::deep_nesting) GTEST_SKIP() << "the example only sketches the nesting";
    if (rule.kind == RuleKind::pack) GTEST_SKIP() << "tests/pack_test.cpp places pack rules";
    const ExampleDocument bad = example_placed(rule, rule.bad);
    ASSERT_LE(bad.begin, bad.end);
    const auto [from, to] = rule.example_target.empty()
                                ? std::pair<std::size_t, std::size_t>{0, bad.text.size()}
                                : enclosing_container(bad.text, bad.begin);
    const auto checked = check_text(bad.text, testing::options_for_examples(rule.id));
    bool inside = false;
    for (const Diagnostic* d : checked.with_code(rule.code)) {
        const std::size_t at = d->span.start == SpanStart::exact ? d->span.begin : d->span.end;
        inside |= at >= from && at <= to;
    }
    EXPECT_TRUE(inside) << rule.code << " does not fire in [" << from << ", " << to << "] of\n"
                        << bad.text << "\n"
                        << checked.describe();
}

INSTANTIATE_TEST_SUITE_P(AllRules, RuleExample,
                         ::testing::ValuesIn(all_rules().begin(), all_rules().end()),
                         [](const auto& info) { return std::string(info.param.code); });

TEST(RuleExamples, FragmentsWithAGapAreSpliced) {
    const Rule& c304 = rule_info(RuleId::non_looping_events_hang);
    const std::string doc = example_document(c304, c304.bad);
    EXPECT_NE(doc.find(R"("loop": false, "joint_clips": {"lid": [)"), std::string::npos) << doc;
    EXPECT_NE(doc.find(R"("events": {"0.25": "a", "0.75": "b"}}}})"), std::string::npos) << doc;
}

}  // namespace
}  // namespace armlint
