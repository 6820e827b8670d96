// Every row of the table in ../shared/asm-behaviour.md §3 ("What Forge does with bad input") has
// a bad sample, and armlint reports it with the rule the row calls for, as an error where Forge
// fails (logged, at load or at run time). The samples of rows that have a rule of their own are
// samples/bad/<rule-name>.json (tests/rule_samples_test.cpp places them exactly); the cross-file
// rows are in samples/pack/assets/asmpack (tests/pack_test.cpp). The rest are here.
#include <gtest/gtest.h>

#include <cctype>

#include "armlint/rules.hpp"
#include "support/checking.hpp"
#include "support/process.hpp"

namespace armlint {
namespace {

struct Row {
    const char* sample;  // below samples/bad/
    const char* code;    // the rule the row calls for
    const char* row;     // the §3 row
};

constexpr Row kRows[] = {
    {"asms/missing-parameters.json", "K103", "parameters/clips/states/transitions missing"},
    {"asms/null-clips.json", "K104", "... or null"},
    {"asms/missing-start-state.json", "K103", "start_state missing"},
    {"unknown-start-state.json", "A701", "start_state not in states"},
    {"asms/empty-file.json", "S005", "empty file"},
    {"asms/comment-only.json", "S005", "comment-only file"},
    {"asms/null-document.json", "S007", "the literal null"},
    {"asms/top-level-array.json", "S007", "top-level array"},
    {"asms/syntax-error.json", "S001", "a syntax error"},
    {"asms/comment-after-object.json", "S006", "anything after the top-level object"},
    {"asms/states-as-string.json", "K105", "states a string"},
    {"asms/transition-target-number.json", "K105", "a transitions value that is a number"},
    {"asms/transition-target-object.json", "K105", "... an object"},
    {"asms/transition-target-null.json", "K104", "... null"},
    {"asms/null-in-states.json", "K104", "null in states"},
    {"asms/trailing-comma-in-states.json", "S003", "the implicit null of a trailing comma"},
    {"asms/trailing-comma-in-clip.json", "S003", "trailing comma inside a clip array"},
    {"asms/duplicate-clip-key.json", "K101", "duplicate key inside clips"},
    {"asms/duplicate-top-level-key.json", "K101", "duplicate top-level key"},
    {"invalid-clip.json", "A705", "clip with an unknown head"},
    {"asms/clip-wrong-count.json", "A705", "wrong element count"},
    {"asms/clip-empty-array.json", "A705", "an empty array"},
    {"asms/clip-number.json", "A705", "a number"},
    {"asms/clip-boolean.json", "K105", "a boolean"},
    {"asms/clip-object.json", "K105", "an object"},
    {"asms/clip-null.json", "K104", "null"},
    {"clip-without-at.json", "A706", "clip string with no @ and no #"},
    {"asms/clip-empty-string.json", "A706", "... \"\""},
    {"asms/time-unknown-operators.json", "A707", "unknown operator string \"+x\""},
    {"asms/time-empty-operators.json", "A707", "... \"\""},
    {"asms/time-string-without-hash.json", "A707", "a string without #"},
    {"invalid-time-value.json", "A707", "a quoted number"},
    {"asms/time-nan.json", "A707", "bare NaN"},
    {"asms/time-boolean.json", "K105", "a boolean"},
    {"asms/time-object.json", "K105", "an object"},
    {"asms/time-null.json", "K104", "null"},
    {"asms/time-compose-one-argument.json", "A707", "compose with 1 argument"},
    {"missing-operator-argument.json", "A708", "fewer arguments than characters"},
    {"extra-operator-argument.json", "A709", "more arguments than characters"},
    {"undefined-clip.json", "A710", "#name clip not in clips"},
    {"asms/bare-hash-clip.json", "A710", "a bare #"},
    {"parameter-from-code.json", "A711", "#name parameter in neither (code may supply it)"},
    {"undefined-parameter.json", "A712", "... with asm-parameters declared"},
    {"reference-cycle.json", "A713", "reference cycle of clips"},
    {"asms/parameter-cycle.json", "A713", "parameters p -> q -> p"},
    {"state-without-clip.json", "A702", "a state without a clip"},
    {"transition-to-unknown-state.json", "A704", "a transition target that is not a state"},
    {"unknown-special-event.json", "E507", "!foo (in an armature clip)"},
    {"asms/trigger-event-boolean.json", "K105", "trigger_positive event that is a boolean"},
    {"asms/trigger-event-array.json", "K105", "... an array"},
};

class AsmRow : public ::testing::TestWithParam<Row> {};

TEST_P(AsmRow, TheSampleGetsTheRowsRule) {
    const Row& row = GetParam();
    const std::string path = testing::source_dir() + "/samples/bad/" + row.sample;
    const Rule* rule = find_rule(row.code);
    ASSERT_NE(rule, nullptr) << row.code;
    const auto checked = testing::check_file(path, testing::options_for_examples(rule->id));
    const auto found = checked.with_code(row.code);
    ASSERT_FALSE(found.empty()) << row.row << ": " << row.sample << " does not get " << row.code
                                << ":\n"
                                << checked.describe();
    // Forge fails on every row but the duplicate keys (the last copy wins), the extra
    // arguments (ignored) and the parameters code may supply: errors there, and only there.
    const bool forge_fails =
        std::string_view(row.code) != "K101" && std::string_view(row.code) != "A709" &&
        std::string_view(row.code) != "A711" && std::string_view(row.code) != "E507";
    EXPECT_EQ(found.front()->severity == Severity::error, forge_fails) << row.row;
}

INSTANTIATE_TEST_SUITE_P(Section3, AsmRow, ::testing::ValuesIn(kRows), [](const auto& info) {
    std::string name = info.param.sample;
    for (char& c : name) {
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    }
    return name;
});

// The files of samples/bad/asms are ASMs by their folder (the real binary walks asms/): checked
// as such, so no S011, and each is in a row of the table above.
TEST(AsmRows, SamplesInAsmsFoldersAreCheckedAsStateMachines) {
    const auto files = testing::json_files_in(testing::source_dir() + "/samples/bad/asms");
    ASSERT_GE(files.size(), 30u);
    for (const std::string& file : files) {
        bool listed = false;
        for (const Row& row : kRows)
            listed |= file.ends_with(row.sample);
        EXPECT_TRUE(listed) << file << " is in no row";
    }
    const auto run = testing::run_armlint(
        {"check", "--format", "concise", "--severity", "info", "samples/bad/asms"});
    EXPECT_EQ(run.exit_code, 1);
    EXPECT_EQ(run.out.find("[S011]"), std::string::npos) << run.out;
    for (const std::string& file : files) {
        const std::string name = file.substr(file.rfind('/') + 1);
        EXPECT_NE(run.out.find("samples/bad/asms/" + name + ":"), std::string::npos)
            << name << " gets nothing:\n"
            << run.out;
    }
}

}  // namespace
}  // namespace armlint
