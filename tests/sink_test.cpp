// The diagnostic sink: the policy before the cap, a cap that never drops an error, counts that
// include what was not kept, and discarding (a later duplicate key) across the cap.
#include <gtest/gtest.h>

#include "armlint/sink.hpp"

namespace armlint {
namespace {

// Asks the sink about a diagnostic of `rule`: true when it is kept (and then filled in).
bool ask(DiagnosticSink& sink, RuleId rule) {
    DiagnosticBuilder d = sink.diag(rule, Span::exact_range(0, 1));
    if (d) d.says("a diagnostic");
    return static_cast<bool>(d);
}

TEST(Sink, CapCountsWarningsButKeepsEveryError) {
    DiagnosticSink sink({}, 3);
    for (int i = 0; i < 10; ++i)
        ask(sink, RuleId::number_as_string);  // warning
    ask(sink, RuleId::unknown_variable);      // error, after the cap is full
    Tally tally;
    const auto kept = sink.take_diagnostics(tally);
    ASSERT_EQ(kept.size(), 4u);
    EXPECT_EQ(kept.back().rule, RuleId::unknown_variable);
    EXPECT_EQ(tally.errors, 1u);
    EXPECT_EQ(tally.warnings, 10u);
    EXPECT_EQ(tally.not_shown, 7u);
    EXPECT_EQ(tally.cap, 3u);
}

TEST(Sink, PolicyComesBeforeTheCap) {
    FileRules rules;
    rules.turn_off(RuleId::number_as_string);
    rules.set(RuleId::empty_clip, Severity::error);
    DiagnosticSink sink(rules, 2);
    for (int i = 0; i < 10; ++i)
        EXPECT_FALSE(ask(sink, RuleId::number_as_string));
    ask(sink, RuleId::unknown_key);
    ask(sink, RuleId::empty_clip);
    EXPECT_TRUE(sink.has_errors());
    Tally tally;
    const auto kept = sink.take_diagnostics(tally);
    ASSERT_EQ(kept.size(), 2u);  // the ignored rule took no place under the cap
    EXPECT_EQ(kept[1].severity, Severity::error);
    EXPECT_EQ(tally.warnings, 1u);
    EXPECT_EQ(tally.errors, 1u);
    EXPECT_EQ(tally.not_shown, 0u);
    ASSERT_EQ(tally.by_rule.size(), 2u);
    EXPECT_EQ(tally.by_rule[1].rule, RuleId::empty_clip);
    EXPECT_EQ(tally.by_rule[1].severity, Severity::error);
}

TEST(Sink, DiscardingReachesDiagnosticsOverTheCap) {
    DiagnosticSink sink({}, 2);
    ask(sink, RuleId::comment);  // a syntax rule: never discarded
    const DiagnosticSink::Mark from = sink.mark();
    for (int i = 0; i < 6; ++i)
        ask(sink, RuleId::number_as_string);
    ask(sink, RuleId::unknown_variable);
    const DiagnosticSink::Mark middle = sink.mark();
    for (int i = 0; i < 4; ++i)
        ask(sink, RuleId::zero_weight);
    // Discard the value diagnostics of the first member only: 6 warnings and the error.
    sink.discard_values(from, middle);
    EXPECT_FALSE(sink.has_errors());
    Tally tally;
    const auto kept = sink.take_diagnostics(tally);
    EXPECT_EQ(tally.errors, 0u);
    EXPECT_EQ(tally.warnings, 5u);  // the comment and four zero weights
    ASSERT_EQ(tally.by_rule.size(), 2u);
    EXPECT_EQ(tally.by_rule[0].rule, RuleId::comment);
    EXPECT_EQ(tally.by_rule[1].count, 4u);
    EXPECT_EQ(tally.not_shown + kept.size(), tally.total());
}

TEST(Sink, DiscardingSplitsARunOfCountedDiagnostics) {
    DiagnosticSink sink({}, 0);
    for (int i = 0; i < 5; ++i)
        ask(sink, RuleId::number_as_string);
    const DiagnosticSink::Mark from = sink.mark();
    for (int i = 0; i < 5; ++i)
        ask(sink, RuleId::number_as_string);
    const DiagnosticSink::Mark to = sink.mark();
    for (int i = 0; i < 5; ++i)
        ask(sink, RuleId::number_as_string);
    sink.discard_values(from, to);
    sink.discard_values(from, to);  // twice is the same as once
    Tally tally;
    sink.take_diagnostics(tally);
    EXPECT_EQ(tally.warnings, 10u);
    EXPECT_EQ(tally.not_shown, 10u);
}

TEST(Sink, BelowTheShownSeverityIsCountedNotKeptAndTakesNoPlaceUnderTheCap) {
    FileRules rules;
    rules.show_from(Severity::warning);
    DiagnosticSink sink(rules, 2);
    for (int i = 0; i < 5; ++i)
        EXPECT_FALSE(ask(sink, RuleId::empty_clip));  // info: counted only
    ask(sink, RuleId::unknown_key);
    ask(sink, RuleId::number_as_string);
    ask(sink, RuleId::unknown_variable);
    Tally tally;
    const auto kept = sink.take_diagnostics(tally);
    ASSERT_EQ(kept.size(), 3u);  // both warnings fit under the cap of 2
    EXPECT_EQ(tally.infos, 5u);
    EXPECT_EQ(tally.hidden(), 5u);
    EXPECT_EQ(tally.not_shown, 0u);  // the cap hid nothing
    EXPECT_EQ(tally.lowest_shown, Severity::warning);
}

TEST(Sink, DiscardingReachesDiagnosticsBelowTheShownSeverity) {
    FileRules rules;
    rules.show_from(Severity::error);
    DiagnosticSink sink(rules, 10);
    const DiagnosticSink::Mark from = sink.mark();
    for (int i = 0; i < 3; ++i)
        ask(sink, RuleId::number_as_string);  // a value rule: discarded with its value
    sink.discard_values(from, sink.mark());
    Tally tally;
    sink.take_diagnostics(tally);
    EXPECT_EQ(tally.warnings, 0u);
    EXPECT_EQ(tally.hidden(), 0u);
}

// The cross-file rules run again after reading what they asked for (pack/pipeline.cpp): what a
// run added is taken back whole, kept and counted alike, and what came before stays.
TEST(Sink, RewindTakesBackEverythingSinceTheMark) {
    DiagnosticSink sink({}, 2);
    ask(sink, RuleId::number_as_string);
    const DiagnosticSink::Mark mark = sink.mark();
    for (int i = 0; i < 5; ++i)
        ask(sink, RuleId::number_as_string);  // one kept, four over the cap
    ask(sink, RuleId::unknown_variable);
    EXPECT_TRUE(sink.has_errors());
    sink.rewind(mark);
    EXPECT_FALSE(sink.has_errors());
    EXPECT_EQ(sink.kept_count(), 1u);
    // The cap is free again for what the next run finds.
    EXPECT_TRUE(ask(sink, RuleId::number_as_string));
    Tally tally;
    const auto kept = sink.take_diagnostics(tally);
    EXPECT_EQ(kept.size(), 2u);
    EXPECT_EQ(tally.warnings, 2u);
    EXPECT_EQ(tally.errors, 0u);
    EXPECT_EQ(tally.not_shown, 0u);
}

}  // namespace
}  // namespace armlint
