// The walker reads runs of plain decimals in a number list in place (json/plain_decimal.hpp)
// instead of handing each to RapidJSON. Whatever the list holds and wherever the chunks end, a
// check with the runs must say exactly what the check without them says, and keep the same
// samples, bit for bit.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "armlint/check.hpp"
#include "armlint/rules.hpp"
#include "armlint/source.hpp"
#include "json/plain_decimal.hpp"
#include "support/checking.hpp"

namespace armlint {
namespace {

using testing::check_text;

std::string armature_with_samples_text(const std::string& list) {
    return R"({"joints": {"lid": {"0": [1.0]}}, "clips": {"open": {"loop": true, "joint_clips": )"
           R"({"lid": [{"variable": "offset_x", "type": "uniform", "interpolation": "linear", )"
           R"("samples": )" +
           list + R"(}]}, "events": {}}}})";
}

// A number list of `count` elements, mostly plain decimals, with now and then something the run
// must stop at and hand back to RapidJSON: an exponent, a long or huge literal, a leading zero,
// NaN, a string, a comment, a missing or doubled comma, a trailing comma, odd white space.
std::string random_list(std::mt19937_64& random, int count) {
    auto digits = [&](int n) {
        std::string out;
        for (int i = 0; i < n; ++i)
            out += static_cast<char>('0' + random() % 10);
        return out;
    };
    auto plain = [&] {
        std::string out = random() % 4 == 0 ? "-" : "";
        const int whole = 1 + static_cast<int>(random() % 4);
        std::string w = digits(whole);
        if (w.size() > 1 && w[0] == '0') w[0] = '1';
        out += w;
        if (random() % 3 != 0) out += "." + digits(1 + static_cast<int>(random() % 6));
        return out;
    };
    static const char* const kOdd[] = {"1e3",
                                       "2.5E-2",
                                       "1234567890123456",
                                       "0.12345678901234567",
                                       "1e400",
                                       "-1e400",
                                       "012",
                                       "00",
                                       "NaN",
                                       "-Infinity",
                                       "\"3\"",
                                       "null",
                                       "true",
                                       "[1]",
                                       "{}",
                                       "1.",
                                       "-",
                                       "1.5x",
                                       "0x10",
                                       "+1",
                                       ".5",
                                       "3.4028236e38",
                                       "-0",
                                       "-0.0"};
    static const char* const kGaps[] = {", ",         ",",         " , ", ",\n  ", "\t,\t",
                                        ", /* c */ ", " // c\n, ", ",, ", " ",     ",\r\n"};
    std::string list = "[";
    for (int i = 0; i < count; ++i) {
        if (i > 0) list += random() % 12 == 0 ? kGaps[random() % std::size(kGaps)] : ", ";
        list += random() % 15 == 0 ? kOdd[random() % std::size(kOdd)] : plain();
    }
    if (random() % 10 == 0) list += ", ";
    list += random() % 20 == 0 ? "" : "]";
    return list;
}

std::vector<std::uint32_t> kept_bits(const testing::Checked& checked) {
    std::vector<std::uint32_t> out;
    if (!checked.check.armature) return out;
    for (const auto& clip : checked.check.armature->clips)
        for (const auto& joint_clip : clip.joint_clips)
            for (const auto& track : joint_clip.tracks)
                for (float sample : track.samples)
                    out.push_back(std::bit_cast<std::uint32_t>(sample));
    return out;
}

TEST(NumberRuns, SayAndKeepWhatRapidJsonsEventsDo) {
    std::mt19937_64 random(20261224);
    for (int round = 0; round < 600; ++round) {
        // Short lists as often as long ones: the first element and the `]` are where the runs
        // hand the stream back to RapidJSON.
        const int count = static_cast<int>(random() % 2 ? random() % 4 : random() % 60);
        const std::string text = armature_with_samples_text(random_list(random, count));
        for (bool build : {false, true}) {
            CheckOptions reference;
            reference.build_armature = build;
            reference.number_runs = false;
            reference.chunk_size = 1 << 16;
            const auto expected = check_text(text, reference);
            for (std::size_t chunk : {16, 61, 1 << 10, 1 << 16}) {
                CheckOptions options = reference;
                options.number_runs = true;
                options.chunk_size = chunk;
                const auto actual = check_text(text, options);
                ASSERT_EQ(actual.describe(), expected.describe())
                    << text << "\nwith chunks of " << chunk << (build ? ", building" : "");
                ASSERT_EQ(kept_bits(actual), kept_bits(expected)) << text;
            }
        }
    }
}

// A model's coordinate lists take the fast path when only checked: what the check says and
// the facts the pack rules read must be what the slow path gives.
TEST(NumberRuns, AModelsCoordinatesSayWhatTheSlowPathSays) {
    std::mt19937_64 random(20261225);
    for (int round = 0; round < 300; ++round) {
        std::string elements;
        const int count = static_cast<int>(random() % 4);
        for (int i = 0; i < count; ++i) {
            elements += std::string(i ? ", " : "") + R"({"from": )" +
                        random_list(random, static_cast<int>(random() % 5)) + R"(, "to": )" +
                        random_list(random, 3) + R"(, "faces": {"north": {"uv": )" +
                        random_list(random, 4) + R"(, "texture": "#all"}}})";
        }
        const std::string text = R"({"parent": "block/cube", "elements": [)" + elements + "]}";
        auto said = [&](bool runs, std::size_t chunk) {
            CheckOptions options;
            options.number_runs = runs;
            options.chunk_size = chunk;
            MemorySource source("m.json", text);
            FileCheck check = check_file(source, FileKind::block_model, options);
            Tally tally;
            std::string out;
            for (const Diagnostic& d : check.sink.take_diagnostics(tally)) {
                out += fmt::format("{} {} {} {} {}\n", rule_info(d.rule).code, d.span.begin,
                                   d.span.end, d.pointer, d.message);
            }
            const ModelFacts& facts = check.facts.model();
            out += fmt::format("elements {} {} problem '{}' at {}\n", facts.has_elements,
                               facts.element_count, facts.problem, facts.problem_span.begin);
            return out;
        };
        const std::string expected = said(false, 1 << 16);
        for (std::size_t chunk : {16, 61, 1 << 16})
            ASSERT_EQ(said(true, chunk), expected) << text << "\nwith chunks of " << chunk;
    }
}

// The run counts its elements: a list's length rules see every one.
TEST(NumberRuns, CountEveryElementTheyRead) {
    CheckOptions options;
    options.build_armature = true;
    std::string list = "[";
    for (int i = 0; i < 1000; ++i)
        list += (i ? ", " : "") + fmt::format("{}.25", i % 7);
    list += "]";
    const auto checked = check_text(armature_with_samples_text(list), options);
    ASSERT_TRUE(checked.check.armature) << checked.describe();
    EXPECT_EQ(kept_bits(checked).size(), 1000u);
    EXPECT_EQ(checked.check.armature->clips.at(0).joint_clips.at(0).tracks.at(0).samples.at(999),
              5.25f);
}

TEST(PlainDecimal, TakesOnlyWhatItsValueIsCertainFor) {
    struct Case {
        const char* text;
        bool taken;
        double value;
    };
    const Case cases[] = {
        {"1.0884,", true, 1.0884},
        {"-82.5]", true, -82.5},
        {"0 ", true, 0.0},
        {"123456789012345,", true, 123456789012345.0},  // 15 digits
        {"1234567890123456,", false, 0},                // 16: RapidJSON's
        {"0.00000000000001,", true, 1e-14},
        {"012,", false, 0},
        {"1.,", false, 0},
        {"1e3,", false, 0},
        {"1.5x", false, 0},
        {"-,", false, 0},
        {"--1,", false, 0},
    };
    // The scanner needs kLookahead bytes after a literal's start (the chunk's rest): padded.
    const std::string padding(json::kLookahead, ' ');
    for (const Case& c : cases) {
        const std::string text = c.text + padding;
        const char* last = text.data() + text.size() - 1;
        json::PlainDecimal number;
        const char* end = json::plain_decimal(text.data(), last, number);
        EXPECT_EQ(end != nullptr, c.taken) << c.text;
        if (end != nullptr && c.taken) {
            EXPECT_EQ(number.value(), c.value) << c.text;
            EXPECT_EQ(end - text.data(), static_cast<long>(std::strcspn(c.text, " ,]")));
        }
        // Its shape alone: the same verdict.
        EXPECT_EQ(json::plain_decimal<false>(text.data(), last, number), end) << c.text;
    }
    // Fewer bytes left than the longest literal may need: left to RapidJSON.
    const std::string near_end = "1.5," + std::string(json::kLookahead - 5, ' ');
    json::PlainDecimal number;
    EXPECT_EQ(json::plain_decimal(near_end.data(), near_end.data() + near_end.size() - 1, number),
              nullptr);
    json::PlainDecimal minus_zero;
    const std::string integer = "-0," + padding, decimal = "-0.0," + padding;
    ASSERT_TRUE(
        json::plain_decimal(integer.data(), integer.data() + integer.size() - 1, minus_zero));
    EXPECT_FALSE(std::signbit(minus_zero.value()));  // a long to Gson: +0.0
    ASSERT_TRUE(
        json::plain_decimal(decimal.data(), decimal.data() + decimal.size() - 1, minus_zero));
    EXPECT_TRUE(std::signbit(minus_zero.value()));
}

}  // namespace
}  // namespace armlint
