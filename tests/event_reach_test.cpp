// Events no poll can fire (A718): reachable_events, checked against pastEvents itself over a
// dense set of poll windows, and through the real binary against `armlint sample --poll`.
#include <gtest/gtest.h>

#include <string>

#include "armlint/evaluate.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace armlint {
namespace {

Clip clip_with(bool loop, std::vector<Event> events) {
    return Clip{"c", loop, {}, std::move(events)};
}

// Does any window of a 1/1024 grid over [0, 2), of widths up to one cycle, fire `text`?
bool any_dense_poll_fires(const Clip& clip, const std::string& text) {
    for (int from = 0; from < 2048; ++from) {
        for (int width = 1; width <= 1024; width += 37) {
            const auto fired = past_events(clip, from / 1024.0f, (from + width) / 1024.0f);
            if (!fired) continue;
            for (const FiredEvent& e : *fired) {
                if (e.text == text) return true;
            }
        }
    }
    return false;
}

TEST(EventReach, ExactlyOneInAClipThatDoesNotLoopNeverFires) {
    const Clip once = clip_with(false, {{1.0f, "end"}});
    EXPECT_EQ(reachable_events(once), std::vector<bool>{false});
    EXPECT_FALSE(any_dense_poll_fires(once, "end"));
    // Looping, the wrap to the last event fires it.
    const Clip looping = clip_with(true, {{1.0f, "end"}});
    EXPECT_EQ(reachable_events(looping), std::vector<bool>{true});
    EXPECT_TRUE(any_dense_poll_fires(looping, "end"));
}

TEST(EventReach, EventsInsideTheCycleFire) {
    for (bool loop : {false, true}) {
        for (float t : {0.0f, 0.25f, 0.5f, 0.999f}) {
            const Clip clip = clip_with(loop, {{t, "e"}});
            EXPECT_EQ(reachable_events(clip), std::vector<bool>{true}) << t << " loop " << loop;
            EXPECT_TRUE(any_dense_poll_fires(clip, "e")) << t << " loop " << loop;
        }
    }
}

TEST(EventReach, OnlyUndecidedOrOtherRulesCasesAreLeftReachable) {
    // Out of range and non-finite times are E503/E502's; a replaced duplicate E505's.
    const Clip other = clip_with(false, {{1.5f, "a"}, {-0.5f, "b"}, {0.5f, "c"}, {0.5f, "d"}});
    EXPECT_EQ(reachable_events(other), (std::vector<bool>{true, true, true, true}));
    // Beside another event, a non-looping clip's 1 still never fires (and the poll that fires
    // 0.5 does not hang: 0.5 has no earlier event).
    const Clip two = clip_with(false, {{0.5f, "half"}, {1.0f, "end"}});
    EXPECT_EQ(reachable_events(two), (std::vector<bool>{true, false}));
    EXPECT_FALSE(any_dense_poll_fires(two, "end"));
}

TEST(EventReach, CheckWarnsWhereSampleFiresNothing) {
    testing::TempDir dir("a718");
    const std::string file = dir.write(
        "armatures/block/door.json",
        R"({"joints": {"lid": {"0": [1.0]}}, "clips": {"shut": {"loop": false, "joint_clips": {},)"
        R"( "events": {"1": "closed"}}, "swing": {"loop": true, "joint_clips": {}, "events": )"
        R"({"1": "swung"}}}})");
    const auto check = testing::run_armlint({"check", "--format", "concise", file});
    EXPECT_EQ(check.exit_code, 0) << check.out;
    EXPECT_NE(check.out.find(":1:99: warning[A718]: the event `closed` at 1 never fires: no poll "
                             "of clip `shut`, which does not loop, reaches it"),
              std::string::npos)
        << check.out;
    EXPECT_EQ(check.out.find("swung` at 1 never fires"), std::string::npos) << check.out;
    const std::string polls = "0:0.5,0.5:1,0.9:1.1,0.99:1.01,0.999:1,1:1.001,0.75:1.25,3.9:4.1,0:4";
    const auto shut = testing::run_armlint({"sample", file, "--clip", "shut", "--poll", polls});
    EXPECT_EQ(shut.exit_code, 0) << shut.err;
    EXPECT_EQ(shut.out.find("closed"), std::string::npos) << shut.out;
    const auto swing = testing::run_armlint({"sample", file, "--clip", "swing", "--poll", polls});
    EXPECT_NE(swing.out.find("swung"), std::string::npos) << swing.out;
}

}  // namespace
}  // namespace armlint
