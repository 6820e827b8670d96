// Event firing (MBClip.pastEvents): one or more tests per bullet of forge-behaviour.md's
// "Event firing" section, plus the event-time rules of "Clip init". Offsets are derived by
// hand by following pastEvents step by step; each test says how.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>

#include "armlint/evaluate.hpp"

namespace armlint {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

Clip clip_with_events(bool loop, std::vector<Event> events) {
    return Clip{"c", loop, {}, std::move(events)};
}

std::vector<FiredEvent> poll(const Clip& clip, float last, float now) {
    EvalResult<std::vector<FiredEvent>> fired = past_events(clip, last, now);
    EXPECT_TRUE(fired.has_value()) << (fired ? "" : fired.error().message());
    return fired ? *fired : std::vector<FiredEvent>{};
}

// The stored offset of a looping clip: 1 - (1 - (first - t)) % 1.
float looping_offset(float first, float time) {
    return 1.0f - std::fmod(1.0f - (first - time), 1.0f);
}

std::uint32_t bits(float v) {
    return std::bit_cast<std::uint32_t>(v);
}

void expect_fired(const std::vector<FiredEvent>& fired,
                  const std::vector<std::pair<std::string, float>>& expected) {
    ASSERT_EQ(fired.size(), expected.size());
    for (std::size_t i = 0; i < fired.size(); ++i) {
        EXPECT_EQ(fired[i].text, expected[i].first) << i;
        EXPECT_EQ(bits(fired[i].offset), bits(expected[i].second))
            << i << ": " << fired[i].offset << " vs " << expected[i].second;
    }
}

const Clip kThreeEvents = clip_with_events(true, {{0.2f, "a"}, {0.4f, "b"}, {0.6f, "c"}});

// ---- "Nothing fires when last >= now" ----

TEST(Polling, NothingFiresWhenLastIsNotBeforeNow) {
    Clip clip = clip_with_events(true, {{0.5f, "a"}});
    EXPECT_TRUE(poll(clip, 0.5f, 0.5f).empty());
    EXPECT_TRUE(poll(clip, 0.6f, 0.4f).empty());
}

// ---- only fractional parts; swap; swap back as a wrap ----

TEST(Polling, OnlyFractionalPartsAreUsed) {
    // fract(2.7f) = 2.7f - 2 = 0.70000005; c at 0.6 fires first, b at 0.4 next (see below).
    expect_fired(poll(kThreeEvents, 2.3f, 2.7f),
                 {{"c", (2.7f - 2.0f) - 0.6f}, {"b", looping_offset(0.2f, 0.4f)}});
}

TEST(Polling, OutOfOrderFractionsAreSwapped) {
    // (0.7, 1.3): fractions 0.7 and 0.29999995 are swapped; the gap 0.40000004 <= 0.5 keeps
    // them swapped, so the poll covers [0.3, 0.7): "mid" fires although the clock passed 0.9.
    Clip clip = clip_with_events(true, {{0.5f, "mid"}, {0.9f, "late"}});
    expect_fired(poll(clip, 0.7f, 1.3f), {{"mid", 0.7f - 0.5f}});
}

TEST(Polling, GapOverOneHalfIsReadAsAWrapThroughOne) {
    // (0.3, 0.9): gap 0.6 > 0.5 so the poll runs 0.9 -> 1 -> 0.3. floorKey(0.3) = 0.1 fires
    // with offset 0.3 - 0.1; 0.75 is reached next with stop 0.9 and 0.75 <= 0.9 ends it.
    Clip clip = clip_with_events(true, {{0.1f, "a"}, {0.75f, "b"}});
    expect_fired(poll(clip, 0.3f, 0.9f), {{"a", 0.3f - 0.1f}});
}

TEST(Polling, WholeCyclePollsDoNotFireEveryEvent) {
    // Both fractions are 0: floorKey(0) is empty, the loop wraps to 0.75 (checked as -0.25,
    // offset 0 - -0.25), and 0.25 then settles the stop time to 1 and ends the iteration.
    Clip clip = clip_with_events(true, {{0.25f, "a"}, {0.75f, "b"}});
    expect_fired(poll(clip, 0.0f, 1.0f), {{"b", 0.25f}});
    expect_fired(poll(clip, 0.0f, 2.0f), {{"b", 0.25f}});
}

// ---- last <= t_event < now ----

TEST(Polling, EventExactlyAtNowWaitsForTheNextPoll) {
    Clip clip = clip_with_events(true, {{0.5f, "a"}});
    EXPECT_TRUE(poll(clip, 0.25f, 0.5f).empty());           // 0.5 >= now: checked as -0.5
    expect_fired(poll(clip, 0.5f, 0.75f), {{"a", 0.25f}});  // last <= 0.5 fires
}

// ---- newest first, offsets ----

TEST(Polling, EventsAreNewestFirstWithTheStoredOffsetAfterTheFirst) {
    // c: offset since it fired, 0.7 - 0.6. b: reach 0.4 + 0.8 = 1.2 < 1.3 keeps the stop at
    // 0.3, 0.4 > 0.3 fires with its stored offset. a: 0.2 <= 0.3 stops.
    expect_fired(poll(kThreeEvents, 0.3f, 0.7f),
                 {{"c", 0.7f - 0.6f}, {"b", looping_offset(0.2f, 0.4f)}});
}

TEST(Polling, OlderEventsFireOnlyWhenTheWindowStartsAfterTheEarliestEvent) {
    // Derived from pastEvents' next(): every looping offset is measured from the smallest
    // time, so key + offset = 1.2 for a. With stop 0.1 the stop time settles at 1.1 and
    // a (0.2 <= 1.1) ends the iteration although 0.1 <= 0.2 < 0.5: only b fires.
    expect_fired(poll(kThreeEvents, 0.1f, 0.5f), {{"b", 0.5f - 0.4f}});
}

TEST(StoredOffsets, LoopingOffsetsAreMeasuredFromTheSmallestTime) {
    std::vector<StoredEvent> stored = stored_events(kThreeEvents);
    ASSERT_EQ(stored.size(), 3u);
    EXPECT_EQ(stored[0].offset, 1.0f);  // 1 - (1 - 0) % 1
    EXPECT_EQ(stored[1].offset, looping_offset(0.2f, 0.4f));
    EXPECT_EQ(stored[2].offset, looping_offset(0.2f, 0.6f));
}

TEST(StoredOffsets, NonLoopingOffsetsAreInfinite) {
    for (const StoredEvent& event :
         stored_events(clip_with_events(false, {{0.25f, "a"}, {0.75f, "b"}}))) {
        EXPECT_EQ(event.offset, kInf);
    }
}

TEST(Polling, FirstEventOfNonLoopingClipCarriesTheTimeSinceItFired) {
    Clip clip = clip_with_events(false, {{0.5f, "x"}});
    expect_fired(poll(clip, 0.4f, 0.6f), {{"x", 0.6f - 0.5f}});
}

// ---- Hang ----

TEST(Hang, NonLoopingClipFiringAnEventWithAnEarlierOneIsAnError) {
    // After 0.75 fires, 0.25 + Infinity >= stop + 1 holds for every stop: Forge spins forever.
    Clip clip = clip_with_events(false, {{0.25f, "a"}, {0.75f, "b"}});
    EvalResult<std::vector<FiredEvent>> fired = past_events(clip, 0.7f, 0.8f);
    ASSERT_FALSE(fired.has_value());
    EXPECT_EQ(fired.error().kind, EvalErrorKind::poll_hangs);
    EXPECT_EQ(fired.error().clip, "c");
}

TEST(Hang, FiringTheEarliestEventOfANonLoopingClipIsFine) {
    Clip clip = clip_with_events(false, {{0.25f, "a"}, {0.75f, "b"}});
    expect_fired(poll(clip, 0.2f, 0.3f), {{"a", 0.3f - 0.25f}});
}

TEST(Hang, HugeFiniteReachAlsoHangsOnTheStuckCounter) {
    // A looping event at 1e30 (offset 1): after "half" fires, the wrap reaches it with
    // key + offset = 1e30, and stop++ sticks at 2^24 long before.
    Clip clip = clip_with_events(true, {{0.5f, "half"}, {1e30f, "far"}});
    EvalResult<std::vector<FiredEvent>> fired = past_events(clip, 0.45f, 0.6f);
    ASSERT_FALSE(fired.has_value());
    EXPECT_EQ(fired.error().kind, EvalErrorKind::poll_hangs);
}

// ---- times outside [0, 1), NaN and Infinity ----

TEST(OddTimes, EventAtExactlyOneFiresInLoopingClipsOnly) {
    // floorKey(0.100000024) is empty; looping wraps to 1.0, checked as 0 against stop -0.1.
    expect_fired(poll(clip_with_events(true, {{1.0f, "one"}}), 0.9f, 1.1f), {{"one", 1.1f - 1.0f}});
    EXPECT_TRUE(poll(clip_with_events(false, {{1.0f, "one"}}), 0.9f, 1.1f).empty());
}

TEST(OddTimes, NegativeTimesAreReachedThroughFloorKey) {
    // Wrap poll 0.85 -> 1.02: floorKey(0.02) = -0.1, stop checked as 0.85 - 1 = -0.15.
    Clip clip = clip_with_events(true, {{-0.1f, "neg"}});
    expect_fired(poll(clip, 0.85f, 1.02f), {{"neg", (1.02f - 1.0f) - -0.1f}});
}

TEST(OddTimes, InfinityAndNaNTimesFireOnTheWrapInLoopingClips) {
    // After "half", lowerKey is empty and the loop wraps to the last key, whose offset is
    // NaN: the NaN comparisons never stop the iteration, so it fires too.
    const float nan = std::numeric_limits<float>::quiet_NaN();
    auto fired = poll(clip_with_events(true, {{0.5f, "half"}, {kInf, "inf"}}), 0.3f, 0.7f);
    ASSERT_EQ(fired.size(), 2u);
    EXPECT_EQ(fired[0].text, "half");
    EXPECT_EQ(fired[0].offset, 0.7f - 0.5f);
    EXPECT_EQ(fired[1].text, "inf");
    EXPECT_TRUE(std::isnan(fired[1].offset));
    fired = poll(clip_with_events(true, {{nan, "nan"}, {0.5f, "half"}}), 0.3f, 0.7f);
    ASSERT_EQ(fired.size(), 2u);
    EXPECT_EQ(fired[1].text, "nan");
}

TEST(OddTimes, LoneNaNEventInLoopingClipNeverEnds) {
    Clip clip = clip_with_events(true, {{std::numeric_limits<float>::quiet_NaN(), "nan"}});
    EvalResult<std::vector<FiredEvent>> fired = past_events(clip, 0.1f, 0.2f);
    ASSERT_FALSE(fired.has_value());
    EXPECT_EQ(fired.error().kind, EvalErrorKind::poll_never_ends);
}

// ---- ordering and collapsing (Clip init) ----

TEST(EventOrder, FloatCompareOrdersNegativeZeroBeforeZeroAndNaNLast) {
    EXPECT_LT(java_float_compare(-0.0f, 0.0f), 0);
    EXPECT_GT(java_float_compare(std::nanf(""), kInf), 0);
    EXPECT_EQ(java_float_compare(std::nanf(""), std::nanf("")), 0);
    auto stored = stored_events(
        clip_with_events(true, {{std::nanf(""), "nan"}, {0.0f, "pos"}, {-0.0f, "neg"}}));
    ASSERT_EQ(stored.size(), 3u);
    EXPECT_EQ(stored[0].text, "neg");
    EXPECT_TRUE(std::signbit(stored[0].time));
    EXPECT_EQ(stored[1].text, "pos");
    EXPECT_EQ(stored[2].text, "nan");
}

TEST(EventOrder, EqualTimesCollapseAndTheLaterTextWins) {
    auto stored = stored_events(clip_with_events(true, {{0.5f, "first"}, {0.5f, "second"}}));
    ASSERT_EQ(stored.size(), 1u);
    EXPECT_EQ(stored[0].text, "second");
}

TEST(EventOrder, ClipInitFailureFailsEveryPoll) {
    Track angle{Variable::angle, Interpolation::nearest, {1}};
    Clip clip{"broken", true, {JointClip{"j", {angle, angle}}}, {{0.5f, "a"}}};
    EvalResult<std::vector<FiredEvent>> fired = past_events(clip, 0.9f, 0.1f);
    ASSERT_FALSE(fired.has_value());
    EXPECT_EQ(fired.error().kind, EvalErrorKind::duplicate_variable);
}

}  // namespace
}  // namespace armlint
