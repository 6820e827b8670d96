// The events a clip tree returns for one poll (Clips: IClip.pastEvents(last, now)), newest first.
// Forge merges two event lists with Guava's Iterables.mergeSorted over Event's natural order
// (Float.compare of the offsets); the merge is reproduced with its tie order (merge_events).
#include <utility>
#include <vector>

#include "armlint/evaluate_state_machine.hpp"
#include "clip_references.hpp"

namespace armlint {

namespace {

using asm_eval::ClipWalk;
using Events = std::vector<FiredEvent>;

// Guava's MergingIterator over two sorted lists: a PriorityQueue of the two iterators, keyed by
// their next event. The first list is queued first; a list whose next event only ties the other
// queue head is queued behind it (PriorityQueue.siftUp moves an element only when smaller).
Events merge_events(const Events& first, const Events& second) {
    struct Cursor {
        const Events* events;
        std::size_t next;
    };
    std::vector<Cursor> queue;  // at most two: [head, other]
    auto offer = [&queue](Cursor cursor) {
        if (cursor.next >= cursor.events->size()) return;
        queue.push_back(cursor);
        if (queue.size() == 2) {
            const FiredEvent& added = (*queue[1].events)[queue[1].next];
            const FiredEvent& head = (*queue[0].events)[queue[0].next];
            if (java_float_compare(added.offset, head.offset) < 0) std::swap(queue[0], queue[1]);
        }
    };
    offer({&first, 0});
    offer({&second, 0});
    Events merged;
    while (!queue.empty()) {
        Cursor head = queue.front();
        queue.erase(queue.begin());
        merged.push_back((*head.events)[head.next]);
        ++head.next;
        offer(head);
    }
    return merged;
}

EvalResult<Events> events_of(const ClipNode& node, float last, float now, ClipWalk& walk);

EvalResult<Events> model_events(const ClipNode& node, float last, float now, ClipWalk& walk) {
    const ClipPlay play = walk.resolve_model(node);
    if (play.plays_identity()) return Events{};  // Forge plays the identity clip: no events
    return past_events(*play.clip, last, now);
}

EvalResult<Events> apply_events(const ClipNode& node, float last, float now, ClipWalk& walk) {
    EvalResult<float> from = walk.time_value(node.values.at(0), last);
    if (!from) return from.error();
    EvalResult<float> to = walk.time_value(node.values.at(0), now);
    if (!to) return to.error();
    return events_of(node.clips.at(0), *from, *to, walk);
}

// tv(last) < 0 && tv(now) >= 0, with Java's short circuit: tv(now) only when tv(last) < 0.
EvalResult<Events> trigger_events(const ClipNode& node, float last, float now, ClipWalk& walk) {
    EvalResult<float> before = walk.time_value(node.values.at(0), last);
    if (!before) return before.error();
    bool fires = false;
    if (*before < 0.0f) {
        EvalResult<float> after = walk.time_value(node.values.at(0), now);
        if (!after) return after.error();
        fires = *after >= 0.0f;
    }
    EvalResult<Events> child = events_of(node.clips.at(0), last, now, walk);
    if (!child || !fires) return child;
    return merge_events(*child, Events{FiredEvent{node.event, 0.0f}});
}

// Both clips are polled over [input(last), input(now)] and their events merged; no blending.
EvalResult<Events> slerp_events(const ClipNode& node, float last, float now, ClipWalk& walk) {
    EvalResult<float> from = walk.time_value(node.values.at(0), last);
    if (!from) return from.error();
    EvalResult<float> to = walk.time_value(node.values.at(0), now);
    if (!to) return to.error();
    EvalResult<Events> first = events_of(node.clips.at(0), *from, *to, walk);
    if (!first) return first;
    EvalResult<Events> second = events_of(node.clips.at(1), *from, *to, walk);
    if (!second) return second;
    return merge_events(*first, *second);
}

EvalResult<Events> events_of_form(const ClipNode& node, float last, float now, ClipWalk& walk) {
    switch (node.form) {
        case ClipNode::Form::identity:
            return Events{};
        case ClipNode::Form::model:
            return model_events(node, last, now, walk);
        case ClipNode::Form::reference: {
            EvalResult<const ClipNode*> target = walk.open_reference(node.name);
            if (!target) return target.error();
            EvalResult<Events> events = events_of(**target, last, now, walk);
            walk.close_reference();
            return events;
        }
        case ClipNode::Form::apply:
            return apply_events(node, last, now, walk);
        case ClipNode::Form::trigger_positive:
            return trigger_events(node, last, now, walk);
        case ClipNode::Form::slerp:
            return slerp_events(node, last, now, walk);
    }
    return Events{};
}

EvalResult<Events> events_of(const ClipNode& node, float last, float now, ClipWalk& walk) {
    if (auto error = walk.enter()) return *error;
    EvalResult<Events> events = events_of_form(node, last, now, walk);
    walk.leave();
    return events;
}

}  // namespace

EvalResult<std::vector<FiredEvent>> clip_events(const ClipNode& clip, float last_poll_time,
                                                float time, const MachineContext& context) {
    ClipWalk walk(context);
    return events_of(clip, last_poll_time, time, walk);
}

}  // namespace armlint
