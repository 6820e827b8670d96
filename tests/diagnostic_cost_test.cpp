// A diagnostic costs its formatting only when the sink keeps it: the policy (--select, --ignore,
// --severity) and the cap decide from the rule alone, before a pointer or a message is made.
// Counted with messages_formatted_on_this_thread(), which DiagnosticBuilder::says increments.
#include <gtest/gtest.h>

#include <string>

#include "armlint/check.hpp"
#include "armlint/policy.hpp"

namespace armlint {
namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

// An armature whose one track has `samples` samples, each written as the string "1" (K108, a
// warning), except every `error_every`-th one, written "x" (K109, an error).
std::string quoted_samples(std::size_t samples, std::size_t error_every) {
    std::string json =
        R"({"joints": {"j": {"0": [1]}}, "clips": {"c": {"loop": true, "joint_clips": {"j": [)"
        R"({"variable": "offset_y", "type": "uniform", "interpolation": "linear", "samples": [)";
    json.reserve(json.size() + samples * 4 + 32);
    for (std::size_t i = 1; i <= samples; ++i) {
        json += i % error_every == 0 ? R"("x")" : R"("1")";
        json += i < samples ? ',' : ']';
    }
    json += R"(}]}, "events": {}}}})";
    return json;
}

struct Counted {
    std::vector<Diagnostic> diagnostics;  // in file order
    Tally tally;
    std::uint64_t messages = 0;  // formatted during the check
};

Counted check_counting(const std::string& json, const CheckOptions& options = {}) {
    MemorySource source("test.json", json);
    const std::uint64_t before = messages_formatted_on_this_thread();
    FileCheck check = check_source(source, options);
    Counted out;
    out.messages = messages_formatted_on_this_thread() - before;
    out.diagnostics = take_in_file_order(check.sink, out.tally);
    return out;
}

FileRules rules_of(const Policy& policy) {
    return policy.for_file("armatures/test.json");
}

// 10^7 diagnostics as the issue measured them. Under the sanitizers, where each byte costs
// several times more, 10^6 keep the test within seconds; the counts are the same argument.
TEST(DiagnosticCost, TenMillionCappedDiagnosticsFormatOnlyTheKeptMessages) {
    const std::size_t samples = kSanitized ? 1000000 : 10000000;
    const std::size_t error_every = 1000000;  // 10 errors (1 under the sanitizers), past the cap
    const std::size_t errors = samples / error_every;
    const Counted c = check_counting(quoted_samples(samples, error_every));
    EXPECT_EQ(c.tally.warnings, samples - errors);
    EXPECT_EQ(c.tally.errors, errors);
    EXPECT_EQ(c.tally.not_shown, samples - errors - kDefaultDiagnosticCap);
    ASSERT_EQ(c.diagnostics.size(), kDefaultDiagnosticCap + errors);
    // The cap's warnings and every error: not the ten million found.
    EXPECT_EQ(c.messages, kDefaultDiagnosticCap + errors);
    EXPECT_EQ(c.diagnostics.back().rule, RuleId::invalid_number);
    EXPECT_EQ(c.diagnostics.back().message, R"(`"x"` is not a number)");
    EXPECT_EQ(c.diagnostics.front().message, "the number `1` is written as a string");
    EXPECT_EQ(c.diagnostics.front().pointer, "/clips/c/joint_clips/j/0/samples/0");
}

TEST(DiagnosticCost, AnIgnoredRuleNeverFormatsItsMessage) {
    Policy policy;
    policy.turn_off({RuleId::number_as_string});
    CheckOptions options;
    options.rules = rules_of(policy);
    const Counted c = check_counting(quoted_samples(5000, 1000), options);
    EXPECT_EQ(c.tally.warnings, 0u);  // an ignored rule is not counted either
    EXPECT_EQ(c.tally.errors, 5u);
    EXPECT_EQ(c.messages, 5u);
}

TEST(DiagnosticCost, ASelectionFormatsOnlyTheSelectedRules) {
    Policy policy;
    policy.select_only({RuleId::invalid_number});
    CheckOptions options;
    options.rules = rules_of(policy);
    const Counted c = check_counting(quoted_samples(5000, 1000), options);
    EXPECT_EQ(c.tally.total(), 5u);
    EXPECT_EQ(c.messages, 5u);
}

TEST(DiagnosticCost, BelowTheShownSeverityIsCountedButNeverFormatted) {
    Policy policy;
    policy.lowest_shown = Severity::error;
    CheckOptions options;
    options.rules = rules_of(policy);
    const Counted c = check_counting(quoted_samples(5000, 1000), options);
    EXPECT_EQ(c.tally.warnings, 4995u);
    EXPECT_EQ(c.messages, 5u);
}

TEST(DiagnosticCost, ACapOfZeroFormatsOnlyErrors) {
    CheckOptions options;
    options.max_diagnostics = 0;
    const Counted c = check_counting(quoted_samples(5000, 1000), options);
    EXPECT_EQ(c.tally.warnings, 4995u);
    EXPECT_EQ(c.tally.not_shown, 4995u);
    EXPECT_EQ(c.messages, 5u);
}

// V408 is decided when the clip ends (its `loop` may come after the tracks): an ignored one is
// still never worded.
TEST(DiagnosticCost, AnIgnoredDeferredDiagnosticIsNeverFormatted) {
    std::string joints, tracks;
    for (int j = 0; j < 50; ++j) {
        const std::string sep = j == 0 ? "" : ", ";
        joints += sep + "\"j" + std::to_string(j) + "\": {\"0\": [1]}";
        tracks += sep + "\"j" + std::to_string(j) + R"(": [{"variable": "offset_y", "type": )" +
                  R"("uniform", "interpolation": "linear", "samples": [1]}])";
    }
    const std::string json = "{\"joints\": {" + joints + R"(}, "clips": {"c": {"joint_clips": {)" +
                             tracks + R"(}, "events": {}, "loop": false}}})";
    const Counted reported = check_counting(json);
    EXPECT_EQ(reported.tally.errors, 50u);  // V408 for each track
    Policy policy;
    policy.turn_off({RuleId::single_sample_linear});
    CheckOptions options;
    options.rules = rules_of(policy);
    const Counted ignored = check_counting(json, options);
    EXPECT_EQ(ignored.tally.errors, 0u);
    EXPECT_EQ(reported.messages - ignored.messages, 50u);
    EXPECT_EQ(ignored.messages, ignored.diagnostics.size());
}

}  // namespace
}  // namespace armlint
