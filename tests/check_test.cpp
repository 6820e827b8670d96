// The checker on small inputs: Forge's tolerance and failure cases from forge-behaviour.md that
// the per-rule samples do not pin down (duplicates, pair maps, coercions, positions).
#include <gtest/gtest.h>

#include "support/checking.hpp"

namespace armlint {
namespace {

using testing::check_text;

std::string codes(const std::string& json, CheckOptions options = {}) {
    std::string out;
    for (const Diagnostic& d : check_text(json, options).diagnostics) {
        out += std::string(out.empty() ? "" : " ") + std::string(rule_info(d.rule).code);
    }
    return out;
}

// A valid armature with `clip_body` as the only clip's members (joint `lid` declared).
std::string with_clip(const std::string& clip_body) {
    return R"({"joints": {"lid": {"0": [1]}}, "clips": {"c": {)" + clip_body + "}}}";
}
const std::string kTrack =
    R"({"variable": "offset_x", "type": "uniform", "interpolation": "linear", "samples": [0, 1]})";
std::string with_track(const std::string& track) {
    return with_clip(R"("loop": true, "joint_clips": {"lid": [)" + track + R"(]}, "events": {})");
}

TEST(Check, ValidFileHasNoDiagnostics) {
    EXPECT_EQ(codes(with_track(kTrack)), "");
}

TEST(Check, DuplicateInsideAClipDiscardsTheEarlierValue) {
    // forge-behaviour.md: inside clip objects an invalid earlier value ("loop":1) is harmless.
    EXPECT_EQ(codes(with_clip(R"("loop": 1, "loop": true, "joint_clips": {"lid": [)" + kTrack +
                              R"(]}, "events": {})")),
              "K101");
}

TEST(Check, DuplicateAtTopLevelKeepsTheEarlierFailure) {
    // At the top level both copies are bound in order: an invalid first `clips` fails the load.
    const std::string json =
        R"({"joints": {"lid": {"0": [1]}}, "clips": 5, "clips": {"c": {"loop": true,
        "joint_clips": {"lid": [)" +
        kTrack + R"(]}, "events": {}}}})";
    EXPECT_EQ(codes(json), "K105 K101");
}

TEST(Check, DuplicateMapKeyReportsBothPlaces) {
    const auto checked = check_text(
        "{\"joints\": {\"lid\": {\"0\": []},\n \"lid\": {\"0\": [1]}}, \"clips\": {\"c\": "
        "{\"loop\": "
        "true, \"joint_clips\": {\"lid\": [" +
        kTrack + "]}, \"events\": {}}}}");
    ASSERT_EQ(checked.diagnostics.size(), 1u) << checked.describe();  // J204 was discarded
    const Diagnostic& d = checked.diagnostics[0];
    EXPECT_EQ(rule_info(d.rule).code, "K101");
    EXPECT_EQ(d.location.start.line, 2u);
    EXPECT_EQ(d.location.start.column, 2u);
    EXPECT_EQ(d.pointer, "/joints/lid");
    ASSERT_EQ(d.related.size(), 1u);
    EXPECT_EQ(d.related[0].location.start.line, 1u);
    EXPECT_EQ(d.related[0].location.start.column, 13u);
}

TEST(Check, PairArrayMapsLoadLikeObjects) {
    const std::string pairs = R"({"joints": [["lid", {"0": [1]}]], "clips": {"c": {"loop": true,
        "joint_clips": [["lid", [)" +
                              kTrack + R"(]]], "events": [["0.5", "x"]]}}})";
    EXPECT_EQ(codes(pairs), "K106 K106 K106");
    CheckOptions build;
    build.build_armature = true;
    const auto checked = check_text(pairs, build);
    ASSERT_TRUE(checked.check.armature.has_value());
    const Armature& a = *checked.check.armature;
    ASSERT_EQ(a.joints.size(), 1u);
    EXPECT_EQ(a.joints[0].name, "lid");
    ASSERT_EQ(a.clips[0].joint_clips.size(), 1u);
    EXPECT_EQ(a.clips[0].joint_clips[0].joint, "lid");
    ASSERT_EQ(a.clips[0].events.size(), 1u);
    EXPECT_EQ(a.clips[0].events[0].text, "x");
}

TEST(Check, PairArrayMistakes) {
    EXPECT_EQ(codes(R"({"joints": [["a", {}], ["a", {}]], "clips": {}})"),
              "K106 J210 J211 K107 J211");
    EXPECT_EQ(codes(R"({"joints": [["a", {}, 3]], "clips": {}})"), "K106 J210 J211 K105");
    EXPECT_EQ(codes(R"({"joints": [["a"]], "clips": {}})"), "K106 K105 J210");
    EXPECT_EQ(codes(R"({"joints": [5], "clips": {}})"), "K106 K105");
}

TEST(Check, NumbersWrittenAsStrings) {
    EXPECT_EQ(
        codes(with_track(
            R"({"variable": "offset_x", "type": "uniform", "interpolation": "linear", "samples": [" 2 ", "1e1", "0x1p-1"]})")),
        "K108 K108 K108");
    EXPECT_EQ(
        codes(with_track(
            R"({"variable": "offset_x", "type": "uniform", "interpolation": "linear", "samples": ["abc", 1]})")),
        "K109");
    EXPECT_EQ(
        codes(with_track(
            R"({"variable": "offset_x", "type": "uniform", "interpolation": "linear", "samples": ["NaN", 1]})")),
        "K108 V405");
}

TEST(Check, SlashesInStringsAreNotComments) {
    EXPECT_EQ(codes(with_clip(R"("loop": true, "joint_clips": {"lid": [)" + kTrack +
                              R"(]}, "events": {"0.5": "a//b/*c*/"})")),
              "");
    // ... also when every chunk is tiny and the string crosses chunk boundaries.
    CheckOptions tiny;
    tiny.chunk_size = 16;
    EXPECT_EQ(codes(with_clip(R"("loop": true, "joint_clips": {"lid": [)" + kTrack +
                              R"(]}, "events": {"0.5": "say \"a//b\" ok"})"),
                    tiny),
              "");
}

TEST(Check, CommentsAndTrailingCommasTogether) {
    EXPECT_EQ(
        codes(with_track(
            R"({"variable": "offset_x", "type": "uniform", "interpolation": "linear", "samples": [0, 1, /* two */ ]})")),
        "S003 S002");
    EXPECT_EQ(
        codes(with_track(
            R"({"variable": "offset_x", "type": "uniform", "interpolation": "linear", "samples": [0, 1 /* no comma, */ ]})")),
        "S002");
}

TEST(Check, ElementIndexKeys) {
    EXPECT_EQ(codes(R"({"joints": {"lid": {"1": [1], "01": [1]}}, "clips": {}})"),
              "J210 J203 J202");
    EXPECT_EQ(codes(R"({"joints": {"lid": {"-1": [1]}}, "clips": {}})"), "J210 J203");
    EXPECT_EQ(codes(R"({"joints": {"lid": {"+2": [1]}}, "clips": {}})"), "J210 J203");
    EXPECT_EQ(codes(R"({"joints": {"lid": {"1.0": [1]}}, "clips": {}})"), "J210 J201");
    EXPECT_EQ(codes(R"({"joints": {"lid": {"99999999999": [1]}}, "clips": {}})"), "J210 J201");
    // The same key twice is a JSON duplicate (the last wins), not an index collision.
    EXPECT_EQ(codes(R"({"joints": {"lid": {"1": [1], "1": [0.5]}}, "clips": {}})"), "J210 K101");
}

TEST(Check, NonLoopingClipsWithEventsHang) {
    const std::string tracks = R"("joint_clips": {"lid": [)" + kTrack + "]}";
    EXPECT_EQ(codes(with_clip(R"("loop": false, )" + tracks +
                              R"(, "events": {"0.25": "a", "0.75": "b"})")),
              "C304");
    EXPECT_EQ(codes(with_clip(R"("loop": true, )" + tracks +
                              R"(, "events": {"0.25": "a", "0.75": "b"})")),
              "");
    EXPECT_EQ(codes(with_clip(tracks + R"(, "events": {"0.25": "a", "0.75": "b"})")), "C301 C304");
    // Times that are the same float collapse into one event: no hang, but a warning.
    EXPECT_EQ(codes(with_clip(R"("loop": false, )" + tracks +
                              R"(, "events": {"0.5": "a", "0.50": "b"})")),
              "E505");
}

TEST(Check, SingleSampleVariables) {
    const auto track = [](const char* interpolation) {
        return std::string(R"({"variable": "offset_x", "type": "uniform", "interpolation": ")") +
               interpolation + R"(", "samples": [1]})";
    };
    const auto clip = [&](const char* loop, const char* interpolation) {
        return with_clip(std::string(R"("loop": )") + loop + R"(, "joint_clips": {"lid": [)" +
                         track(interpolation) + R"(]}, "events": {})");
    };
    EXPECT_EQ(codes(clip("false", "linear")), "V408");
    EXPECT_EQ(codes(clip("true", "linear")), "");
    EXPECT_EQ(codes(clip("false", "nearest")), "");
}

TEST(Check, LoopStringsAndNull) {
    CheckOptions build;
    build.build_armature = true;
    const auto loop = [&](const char* value) {
        auto checked =
            check_text(with_clip(std::string(R"("loop": )") + value +
                                 R"(, "joint_clips": {"lid": [)" + kTrack + R"(]}, "events": {})"),
                       build);
        return checked.check.armature ? checked.check.armature->clips[0].loop : false;
    };
    EXPECT_TRUE(loop("\"TRUE\""));
    EXPECT_FALSE(loop("\"yes\""));
    EXPECT_FALSE(loop("null"));
    EXPECT_EQ(codes(with_clip(R"("loop": "yes", "joint_clips": {"lid": [)" + kTrack +
                              R"(]}, "events": {})")),
              "C302");
    EXPECT_EQ(codes(with_clip(R"("loop": null, "joint_clips": {"lid": [)" + kTrack +
                              R"(]}, "events": {})")),
              "C301");
}

TEST(Check, NumbersBeyondFloatAndDouble) {
    const auto samples = [](const char* list) {
        return with_track(
            std::string(
                R"({"variable": "offset_x", "type": "uniform", "interpolation": "linear", "samples": )") +
            list + "}");
    };
    EXPECT_EQ(codes(samples("[1e40, 0]")), "V406");
    EXPECT_EQ(codes(samples("[NaN, 0]")), "S009 V405");
    EXPECT_EQ(codes(samples("[-Infinity, 0]")), "S009 V405");
    // Too big even for RapidJSON's double: read as Gson reads it, Infinity, and on past it.
    EXPECT_EQ(codes(samples("[1e400, 0]")), "V405");
    EXPECT_EQ(codes(samples("[1e400, 1e40]")), "V405 V406");
    // Finite as written but beyond double range: Gson reads Infinity, and the file reads on.
    EXPECT_EQ(codes(samples("[1.8e308, 0]")), "V405");
    const auto beyond = check_text(samples("[0, -1.8e308]")).diagnostics;
    ASSERT_EQ(beyond.size(), 1u);
    EXPECT_EQ(beyond[0].message, "the sample `-1.8e308` is beyond double range, so infinite");
    const auto infinite = check_text(samples("[\"Infinity\"]")).diagnostics;
    ASSERT_FALSE(infinite.empty());
    EXPECT_EQ(infinite.back().message, "the sample is infinite");
    EXPECT_EQ(codes(samples("[1e-50, 0]")), "");  // underflows to 0 like in Forge
}

TEST(Check, NullsWhereForgeBindsValues) {
    EXPECT_EQ(codes(R"({"joints": {"lid": null}, "clips": {}})"), "J210 K104");
    EXPECT_EQ(codes(R"({"joints": null, "clips": {}})"), "K104");
    EXPECT_EQ(
        codes(with_track(
            R"({"variable": null, "type": "uniform", "interpolation": "linear", "samples": [0, 1]})")),
        "K104");
    EXPECT_EQ(
        codes(with_track(
            R"({"variable": "offset_x", "type": null, "interpolation": "linear", "samples": [0, 1]})")),
        "V402");
    EXPECT_EQ(
        codes(with_track(
            R"({"variable": "offset_x", "type": "uniform", "interpolation": "linear", "samples": [0, null]})")),
        "K104");
    EXPECT_EQ(codes("null"), "S007");
}

TEST(Check, EnumNamesAreCaseSensitiveAndNumbersAreTheirText) {
    const auto checked = check_text(with_track(
        R"({"variable": "Offset_X", "type": "uniform", "interpolation": "LINEAR", "samples": [0, 1]})"));
    ASSERT_EQ(checked.diagnostics.size(), 2u) << checked.describe();
    EXPECT_EQ(checked.diagnostics[0].help, "did you mean `offset_x`?");
    EXPECT_EQ(checked.diagnostics[1].help, "did you mean `linear`?");
    EXPECT_EQ(
        codes(with_track(
            R"({"variable": 5, "type": "uniform", "interpolation": "linear", "samples": [0, 1]})")),
        "V401");
    EXPECT_EQ(
        codes(with_track(
            R"({"variable": true, "type": "uniform", "interpolation": "linear", "samples": [0, 1]})")),
        "K105");
}

TEST(Check, UnknownKeySuggestsTheRealOne) {
    const auto checked = check_text(with_track(
        R"({"variable": "offset_x", "type": "uniform", "interpolaton": "linear", "samples": [0, 1]})"));
    ASSERT_EQ(checked.diagnostics.size(), 2u) << checked.describe();
    EXPECT_EQ(rule_info(checked.diagnostics[0].rule).code, "K103");  // interpolation missing
    EXPECT_EQ(rule_info(checked.diagnostics[1].rule).code, "K102");
    EXPECT_EQ(checked.diagnostics[1].help, "did you mean `interpolation`?");
}

TEST(Check, ColumnsCountCharactersAndTabs) {
    const auto checked =
        check_text("{\"joints\": {\"t\xC3\xAAte\": {\"0\": [1]}},\n\t\"clips\": 5}");
    const auto kind = checked.with_code("K105");
    ASSERT_EQ(kind.size(), 1u) << checked.describe();
    EXPECT_EQ(kind[0]->location.start.line, 2u);
    EXPECT_EQ(kind[0]->location.start.column, 11u);
    const auto accented = check_text("{\"joints\": {\"t\xC3\xAAte\": {\"0\": []}}, \"clips\": {}}");
    ASSERT_FALSE(accented.diagnostics.empty());
    // `[` is the 27th character of the line (the accented e is one character, two bytes).
    EXPECT_EQ(accented.with_code("J204").at(0)->location.start.column, 27u) << accented.describe();
}

TEST(Check, ByteOrderMarkIsSkippedAndDoesNotShiftColumns) {
    const auto checked = check_text("\xEF\xBB\xBF{\"joints\": {}, \"clips\": 5}");
    ASSERT_EQ(checked.diagnostics.size(), 2u) << checked.describe();
    EXPECT_EQ(rule_info(checked.diagnostics[0].rule).code, "S010");
    EXPECT_EQ(checked.diagnostics[1].location.start.column, 25u);  // `5`, counted after the BOM
}

TEST(Check, EventTextsAreCoercedLikeGson) {
    CheckOptions build;
    build.build_armature = true;
    const auto checked =
        check_text(with_clip(R"("loop": true, "joint_clips": {"lid": [)" + kTrack +
                             R"(]}, "events": {"0.1": 1.50, "0.2": -0, "0.3": true, "0.4": 1e2})"),
                   build);
    EXPECT_EQ(checked.with_code("E506").size(), 4u);
    ASSERT_TRUE(checked.check.armature);
    const auto& events = checked.check.armature->clips[0].events;
    ASSERT_EQ(events.size(), 4u);
    EXPECT_EQ(events[0].text, "1.50");
    EXPECT_EQ(events[1].text, "0");
    EXPECT_EQ(events[2].text, "true");
    EXPECT_EQ(events[3].text, "1e2");
}

}  // namespace
}  // namespace armlint

namespace armlint {
namespace {

// forge-behaviour.md: equal-float event times collapse and the later key wins; a raw key
// repeated verbatim keeps its first position (with its last value), so it only wins when no
// other raw key took the float over after its first occurrence.
TEST(Check, CollapsedEventTextsFollowForgesKeyOrder) {
    CheckOptions build;
    build.build_armature = true;
    const auto text_of = [&](const std::string& events) {
        const auto checked = testing::check_text(
            R"({"joints": {"lid": {"0": [1]}}, "clips": {"c": {"loop": true, "joint_clips": {"lid": [{"variable": "offset_x", "type": "uniform", "interpolation": "linear", "samples": [0, 1]}]}, "events": )" +
                events + "}}}",
            build);
        const auto& clip_events = checked.check.armature->clips[0].events;
        return clip_events.size() == 1 ? clip_events[0].text : std::string("?");
    };
    EXPECT_EQ(text_of(R"({"0.5": "A", "0.50": "B"})"), "B");
    EXPECT_EQ(text_of(R"({"0.5": "A", "0.50": "B", "0.5": "C"})"), "B");
    EXPECT_EQ(text_of(R"({"0.50": "B", "0.5": "A", "0.50": "C"})"), "A");
    EXPECT_EQ(text_of(R"({"0.5": "A", "0.5": "C", "0.50": "B", "0.50": "D"})"), "D");
}

}  // namespace
}  // namespace armlint
