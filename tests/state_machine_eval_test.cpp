// Clip trees and polls of hand-built state machines (Clips.java and AnimationStateMachine.java,
// asm-behaviour.md §2 "Clips", "Events and ! specials", §3 run-time rows).
#include <gtest/gtest.h>

#include "armlint/evaluate_state_machine.hpp"
#include "support/state_machines.hpp"

namespace armlint {
namespace {

using namespace armlint::testing;

// A looping clip `c` moving joint `j` from 0 to 1 with an event at 0.5, and a clip `idle` with
// a `!transition:` event at 0.25.
Armature demo_armature() {
    Track track{Variable::offset_x, Interpolation::linear, {0.0f, 1.0f}};
    Clip c{"c", true, {JointClip{"j", {track}}}, {Event{0.5f, "e"}}};
    Clip idle{"idle", true, {}, {Event{0.25f, "!transition:run"}}};
    return Armature{{Joint{"j", {JointElement{0, {1.0f}}}}}, {c, idle}};
}

struct Fixture {
    StateMachine machine;
    CustomParameters custom;
    Armature armature = demo_armature();
    MachineContext context() const {
        return MachineContext{machine, custom, [this](const std::string& location) {
                                  return location == "mod:block/x" ? &armature : nullptr;
                              }};
    }
};

ClipPlay play(const Fixture& f, const ClipNode& clip, float t) {
    EvalResult<ClipPlay> result = play_clip(clip, t, f.context());
    EXPECT_TRUE(result.has_value()) << (result ? "" : result.error().message());
    return result ? *result : ClipPlay{};
}

EvalError play_error(const Fixture& f, const ClipNode& clip) {
    EvalResult<ClipPlay> result = play_clip(clip, 0.5f, f.context());
    EXPECT_FALSE(result.has_value());
    return result ? EvalError{} : result.error();
}

std::vector<FiredEvent> events(const Fixture& f, const ClipNode& clip, float last, float now) {
    auto result = clip_events(clip, last, now, f.context());
    EXPECT_TRUE(result.has_value()) << (result ? "" : result.error().message());
    return result ? *result : std::vector<FiredEvent>{};
}

void expect_same_events(const std::vector<FiredEvent>& a, const std::vector<FiredEvent>& b) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].text, b[i].text);
        EXPECT_EQ(a[i].offset, b[i].offset);
    }
}

TEST(ClipTree, IdentityPlaysNothing) {
    Fixture f;
    const ClipPlay p = play(f, identity_clip(), 0.5f);
    EXPECT_TRUE(p.plays_identity());
    EXPECT_EQ(p.model, nullptr);
    EXPECT_TRUE(events(f, identity_clip(), 0.0f, 1.0f).empty());
}

TEST(ClipTree, AModelClipPlaysTheArmatureClipAtTheAsmTime) {
    Fixture f;
    const ClipNode clip = model_clip("mod:block/x", "c");
    const ClipPlay p = play(f, clip, 0.25f);
    ASSERT_FALSE(p.plays_identity());
    EXPECT_EQ(p.clip, &f.armature.clips[0]);
    EXPECT_EQ(p.time, 0.25f);
    expect_same_events(events(f, clip, 0.25f, 0.75f),
                       *past_events(f.armature.clips[0], 0.25f, 0.75f));
}

TEST(ClipTree, AMissingModelOrClipPlaysTheIdentity) {
    Fixture f;
    for (const ClipNode& clip :
         {model_clip("mod:block/none", "c"), model_clip("mod:block/x", "nope")}) {
        const ClipPlay p = play(f, clip, 0.25f);
        EXPECT_TRUE(p.plays_identity());
        EXPECT_EQ(p.model, &clip);
        EXPECT_TRUE(events(f, clip, 0.0f, 0.9f).empty());
    }
}

TEST(ClipTree, ApplySamplesItsClipAtTheTimeValue) {
    Fixture f;
    f.machine.parameters = {{"cycle_length", number(2)}};
    const ClipNode clip =
        apply(model_clip("mod:block/x", "c"), operators("/", {parameter("cycle_length")}));
    EXPECT_EQ(play(f, clip, 1.0f).time, 0.5f);
    // Nested: the outer time value first, then the inner one: (3 / 2) - 1.
    const ClipNode nested =
        apply(apply(model_clip("mod:block/x", "c"), operators("-", {number(1)})),
              operators("/", {parameter("cycle_length")}));
    EXPECT_EQ(play(f, nested, 3.0f).time, 0.5f);
    // Events over [tv(last), tv(now)].
    expect_same_events(events(f, clip, 0.5f, 1.5f),
                       *past_events(f.armature.clips[0], 0.25f, 0.75f));
}

TEST(ClipTree, ReferencesResolveInTheFilesClips) {
    Fixture f;
    f.machine.clips = {{"helper", model_clip("mod:block/x", "c")}};
    const ClipPlay p = play(f, apply(reference("helper"), number(0.75f)), 0.0f);
    EXPECT_EQ(p.clip, &f.armature.clips[0]);
    EXPECT_EQ(p.time, 0.75f);
    const EvalError error = play_error(f, reference("nope"));
    EXPECT_EQ(error.kind, EvalErrorKind::unresolved_clip);
    EXPECT_NE(error.message().find("Couldn't resolve clip nope"), std::string::npos);
    auto missing = clip_events(reference("nope"), 0.0f, 1.0f, f.context());
    ASSERT_FALSE(missing.has_value());
    EXPECT_EQ(missing.error().kind, EvalErrorKind::unresolved_clip);
}

TEST(ClipTree, ReferenceCyclesAreStackOverflows) {
    Fixture f;
    f.machine.clips = {{"a", reference("a")},
                       {"b", apply(reference("c"), number(1))},
                       {"c", trigger_positive(reference("b"), number(1), "x")}};
    EXPECT_EQ(play_error(f, reference("a")).kind, EvalErrorKind::stack_overflow);
    const EvalError error = play_error(f, reference("b"));
    EXPECT_EQ(error.kind, EvalErrorKind::stack_overflow);
    EXPECT_NE(error.message().find("#b -> #c -> #b"), std::string::npos) << error.message();
    auto polled = clip_events(reference("c"), 0.0f, 1.0f, f.context());
    ASSERT_FALSE(polled.has_value());
    EXPECT_EQ(polled.error().kind, EvalErrorKind::stack_overflow);
}

TEST(ClipTree, DeepTreesStopWithStackOverflowInsteadOfRecursingOn) {
    Fixture f;
    ClipNode deep = identity_clip();
    TimeValue value = identity_value();
    for (std::size_t i = 0; i <= kMaxEvaluationDepth; ++i) {
        deep = apply(std::move(deep), number(0));
        value = compose(identity_value(), std::move(value));
    }
    EXPECT_EQ(play_error(f, deep).kind, EvalErrorKind::stack_overflow);
    auto polled = clip_events(deep, 0.0f, 1.0f, f.context());
    ASSERT_FALSE(polled.has_value());
    EXPECT_EQ(polled.error().kind, EvalErrorKind::stack_overflow);
    EXPECT_EQ(play_error(f, apply(identity_clip(), value)).kind, EvalErrorKind::stack_overflow);
}

TEST(ClipTree, ReferencesResolveBeforeTimeValuesAreEvaluated) {
    Fixture f;
    // Forge builds the joint clip (resolving #nope) before it evaluates #missing.
    EXPECT_EQ(play_error(f, apply(reference("nope"), parameter("missing"))).kind,
              EvalErrorKind::unresolved_clip);
    EXPECT_EQ(play_error(f, apply(identity_clip(), operators("+-", {number(1)}))).kind,
              EvalErrorKind::missing_argument);
}

TEST(ClipTree, TriggerPositivePlaysItsClipAndFiresWhenTheValueTurnsNonNegative) {
    Fixture f;
    const ClipNode child = model_clip("mod:block/x", "c");
    const ClipNode clip = trigger_positive(child, operators("-", {number(2)}), "go");
    const ClipPlay p = play(f, clip, 0.25f);
    EXPECT_EQ(p.clip, &f.armature.clips[0]);
    EXPECT_EQ(p.time, 0.25f);
    // tv(1.25) = -0.75 < 0 <= tv(2.75) = 0.75: fires with offset 0, merged before the clip's
    // own events (all of them have positive offsets here).
    const std::vector<FiredEvent> child_events = *past_events(f.armature.clips[0], 1.25f, 2.75f);
    ASSERT_FALSE(child_events.empty());
    std::vector<FiredEvent> expected = {{"go", 0.0f}};
    expected.insert(expected.end(), child_events.begin(), child_events.end());
    expect_same_events(events(f, clip, 1.25f, 2.75f), expected);
    // tv(last) = 0 is not below 0; both after: nothing of its own.
    expect_same_events(events(f, clip, 2.0f, 2.25f),
                       *past_events(f.armature.clips[0], 2.0f, 2.25f));
    expect_same_events(events(f, trigger_positive(identity_clip(), identity_value(), "z"), -1, 0),
                       {{"z", 0.0f}});
}

TEST(ClipTree, EqualOffsetsMergeInGuavasQueueOrder) {
    Fixture f;
    // Every trigger below fires over (-1, 0] with offset 0. mergeSorted queues the first list
    // first; a list re-queued after its head was taken goes behind an equal head: [a, b] merged
    // with [c] gives a, c, b.
    auto fires = [](ClipNode clip, const char* event) {
        return trigger_positive(std::move(clip), identity_value(), event);
    };
    const ClipNode ab = fires(fires(identity_clip(), "a"), "b");
    expect_same_events(events(f, ab, -1.0f, 0.0f), {{"a", 0.0f}, {"b", 0.0f}});
    const ClipNode merged = slerp(ab, fires(identity_clip(), "c"), identity_value(), number(0));
    expect_same_events(events(f, merged, -1.0f, 0.0f), {{"a", 0.0f}, {"c", 0.0f}, {"b", 0.0f}});
}

TEST(ClipTree, SlerpIsABlendLeafWithItsErrorsAndEvents) {
    Fixture f;
    const ClipNode clip =
        slerp(model_clip("mod:block/x", "c"), identity_clip(), identity_value(), number(0.5f));
    const ClipPlay p = play(f, clip, 0.5f);
    EXPECT_TRUE(p.plays_blend());
    EXPECT_FALSE(p.plays_identity());
    EXPECT_EQ(p.blend, &clip);
    EXPECT_EQ(
        play_error(f, slerp(reference("nope"), identity_clip(), identity_value(), number(0))).kind,
        EvalErrorKind::unresolved_clip);
    expect_same_events(events(f, clip, 0.25f, 0.75f),
                       *past_events(f.armature.clips[0], 0.25f, 0.75f));
}

Fixture two_states() {
    Fixture f;
    f.machine.clips = {{"idle", model_clip("mod:block/x", "idle")},
                       {"run", identity_clip()},
                       {"helper", identity_clip()}};
    f.machine.states = {"idle", "run", "helper_state"};
    f.machine.transitions = {{"idle", "run"}};
    f.machine.start_state = "idle";
    return f;
}

TEST(StatePoll, TransitionEventsChangeTheState) {
    const Fixture f = two_states();
    EXPECT_TRUE(usable_state(f.machine, "idle"));
    EXPECT_FALSE(usable_state(f.machine, "helper"));        // a clip, not a state
    EXPECT_FALSE(usable_state(f.machine, "helper_state"));  // a state without a clip
    const StatePoll poll = poll_state("idle", 0.0f, 0.5f, f.context());
    ASSERT_FALSE(poll.error) << poll.error->message();
    ASSERT_EQ(poll.events.size(), 1u);
    EXPECT_EQ(poll.events[0].effect, StateEvent::Effect::transition);
    EXPECT_EQ(poll.events[0].target, "run");
    EXPECT_EQ(poll.state_after, "run");
    EXPECT_TRUE(poll_state("idle", 0.5f, 0.75f, f.context()).events.empty());
}

TEST(StatePoll, AnUnlistedEdgeOrAnUnknownStateThrows) {
    Fixture f = two_states();
    f.machine.transitions.clear();
    StatePoll poll = poll_state("idle", 0.0f, 0.5f, f.context());
    ASSERT_TRUE(poll.error);
    EXPECT_EQ(poll.error->kind, EvalErrorKind::no_transition);
    EXPECT_NE(poll.error->message().find(
                  "no transition from current clip \"idle\" to the clip \"run\" found."),
              std::string::npos);
    EXPECT_EQ(poll.events[0].effect, StateEvent::Effect::failed);
    EXPECT_EQ(poll.state_after, "idle");
    f.armature.clips[1].events = {Event{0.25f, "!transition:helper_state"}};
    poll = poll_state("idle", 0.0f, 0.5f, f.context());
    ASSERT_TRUE(poll.error);
    EXPECT_EQ(poll.error->kind, EvalErrorKind::unknown_state);
    EXPECT_NE(poll.error->message().find("unknown state: helper_state"), std::string::npos);
}

TEST(StatePoll, SpecialEventsAreHandledOldestFirstFromTheNewState) {
    Fixture f;
    // Over (-1, 0] the nested triggers return [!transition:b, !transition:c] (newest first, as
    // the merge orders equal offsets): c is handled first, then b from c.
    auto fires = [](ClipNode clip, const char* event) {
        return trigger_positive(std::move(clip), identity_value(), event);
    };
    f.machine.clips = {{"a", fires(fires(identity_clip(), "!transition:b"), "!transition:c")},
                       {"b", identity_clip()},
                       {"c", identity_clip()}};
    f.machine.states = {"a", "b", "c"};
    f.machine.transitions = {{"a", "c"}, {"c", "b"}};
    StatePoll poll = poll_state("a", -1.0f, 0.0f, f.context());
    ASSERT_FALSE(poll.error) << poll.error->message();
    ASSERT_EQ(poll.events.size(), 2u);
    EXPECT_EQ(poll.events[0].target, "b");
    EXPECT_EQ(poll.events[1].target, "c");
    EXPECT_EQ(poll.state_after, "b");
    // Without c -> b the second one throws; the first one has happened.
    f.machine.transitions = {{"a", "c"}};
    poll = poll_state("a", -1.0f, 0.0f, f.context());
    ASSERT_TRUE(poll.error);
    EXPECT_EQ(poll.error->kind, EvalErrorKind::no_transition);
    EXPECT_EQ(poll.events[1].effect, StateEvent::Effect::transition);
    EXPECT_EQ(poll.events[0].effect, StateEvent::Effect::failed);
    EXPECT_EQ(poll.state_after, "c");
    // Without a -> c the first throws and the newer one is never handled.
    f.machine.transitions.clear();
    poll = poll_state("a", -1.0f, 0.0f, f.context());
    EXPECT_EQ(poll.events[1].effect, StateEvent::Effect::failed);
    EXPECT_EQ(poll.events[0].effect, StateEvent::Effect::not_reached);
    EXPECT_EQ(poll.state_after, "a");
}

TEST(StatePoll, OtherSpecialEventsAreLoggedAndDropped) {
    Fixture f = two_states();
    const std::pair<const char*, StateEvent::Effect> cases[] = {
        {"!Transition:run", StateEvent::Effect::dropped},
        {"!foo", StateEvent::Effect::dropped},
        {"transition:run", StateEvent::Effect::for_mod},
    };
    for (const auto& [text, effect] : cases) {
        f.armature.clips[1].events = {Event{0.25f, text}};
        const StatePoll poll = poll_state("idle", 0.0f, 0.5f, f.context());
        ASSERT_FALSE(poll.error) << text;
        ASSERT_EQ(poll.events.size(), 1u) << text;
        EXPECT_EQ(poll.events[0].effect, effect) << text;
        EXPECT_EQ(poll.state_after, "idle");
    }
}

}  // namespace
}  // namespace armlint
