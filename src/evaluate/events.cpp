// MBClip's event map and pastEvents(last, now), step for step (forge-behaviour.md,
// "Event firing"). Forge's iterator can spin forever in two ways; both are detected exactly
// and returned as errors instead of being reproduced.
#include <algorithm>
#include <cmath>
#include <limits>

#include "armlint/evaluate.hpp"
#include "armlint/float_format.hpp"
#include "java_float.hpp"

namespace armlint {

namespace {

using EventIndex = std::optional<std::size_t>;

// TreeMap.floorKey: the greatest key that is not above `time` in Float.compare order.
EventIndex floor_event(const std::vector<StoredEvent>& events, float time) {
    EventIndex found;
    for (std::size_t i = 0; i < events.size(); ++i) {
        if (java::float_compare(events[i].time, time) <= 0) found = i;
    }
    return found;
}

EvalError poll_error(const Clip& clip, EvalErrorKind kind, std::string detail) {
    EvalError error;
    error.kind = kind;
    error.clip = clip.name;
    error.detail = std::move(detail);
    return error;
}

// The two `while` loops of next(): move the stop time by whole units until
// stop <= key + offset < stop + 1. A float counter that stops changing (|stop| >= 2^24) or an
// infinite target never gets there: Forge hangs the client thread.
std::optional<float> settle_stop_time(float stop_time, float reach) {
    constexpr float kInfinity = std::numeric_limits<float>::infinity();
    while (reach < stop_time) {
        if (reach == -kInfinity) return std::nullopt;
        float lowered = stop_time - 1.0f;
        if (lowered == stop_time) return std::nullopt;
        stop_time = lowered;
    }
    while (reach >= stop_time + 1.0f) {
        if (reach == kInfinity) return std::nullopt;
        float raised = stop_time + 1.0f;
        if (raised == stop_time) return std::nullopt;
        stop_time = raised;
    }
    return stop_time;
}

struct PollStart {
    EventIndex current;                 // curKey
    std::optional<float> first_offset;  // firstEvent's offset, when it differs from the stored
    float stop_time = 0;
};

// The iterator's initialiser: fractional parts, the two swaps, floorKey with the loop wrap and
// the check that the newest candidate is not older than the stop time.
PollStart start_poll(const std::vector<StoredEvent>& events, bool loop, float last, float now) {
    float fract_time = now - static_cast<float>(std::floor(static_cast<double>(now)));
    float fract_last = last - static_cast<float>(std::floor(static_cast<double>(last)));
    if (fract_last > fract_time) std::swap(fract_time, fract_last);
    // A gap of more than half a cycle is read as a wrap through 1.0: swap back.
    if (fract_time - fract_last > 0.5f) std::swap(fract_time, fract_last);
    PollStart start;
    start.stop_time = fract_last;
    start.current = floor_event(events, fract_time);
    if (!start.current && loop && !events.empty()) start.current = events.size() - 1;
    if (!start.current) return start;
    const StoredEvent& event = events[*start.current];
    float check_current = event.time;
    float check_stop = start.stop_time;
    if (check_current >= fract_time) check_current = check_current - 1.0f;
    if (check_stop >= fract_time) check_stop = check_stop - 1.0f;
    float offset = fract_time - check_current;
    if (check_current < check_stop) {
        start.current.reset();
    } else if (offset != event.offset) {
        start.first_offset = offset;
    }
    return start;
}

// The curKey update at the end of next(): lowerKey, wrapping to lastKey in looping clips.
EvalResult<EventIndex> next_event(const Clip& clip, const std::vector<StoredEvent>& events,
                                  std::size_t current, float stop_time) {
    EventIndex next;
    if (current > 0) next = current - 1;
    if (!next && clip.loop) next = events.size() - 1;
    if (!next) return EventIndex{};
    const StoredEvent& event = events[*next];
    std::optional<float> settled = settle_stop_time(stop_time, event.time + event.offset);
    if (!settled) {
        return poll_error(clip, EvalErrorKind::poll_hangs,
                          "after firing '" + events[current].text +
                              "', Forge's pastEvents "
                              "spins forever measuring the earlier event at " +
                              format_float(event.time) + " (offset " + format_float(event.offset) +
                              "); the client thread hangs");
    }
    if (event.time <= *settled) return EventIndex{};
    return next;
}

}  // namespace

int java_float_compare(float a, float b) {
    return java::float_compare(a, b);
}

std::vector<StoredEvent> stored_events(const Clip& clip) {
    std::vector<StoredEvent> events;
    for (const Event& event : clip.events) {
        auto same_time = std::find_if(events.begin(), events.end(), [&](const StoredEvent& e) {
            return java::float_compare(e.time, event.time) == 0;
        });
        // TreeMap.put on an equal key keeps the key and replaces the value: the later text wins.
        if (same_time != events.end()) {
            same_time->text = event.text;
        } else {
            events.push_back({event.time, event.text, 0});
        }
    }
    std::sort(events.begin(), events.end(), [](const StoredEvent& a, const StoredEvent& b) {
        return java::float_compare(a.time, b.time) < 0;
    });
    if (events.empty()) return events;
    // lastTime is never updated: looping clips measure every offset from the smallest time,
    // non-looping ones keep +Infinity - time.
    float last_time = clip.loop ? events.front().time : std::numeric_limits<float>::infinity();
    for (StoredEvent& event : events) {
        float offset = last_time - event.time;
        if (clip.loop) offset = 1.0f - std::fmod(1.0f - offset, 1.0f);
        event.offset = offset;
    }
    return events;
}

EvalResult<std::vector<FiredEvent>> past_events(const Clip& clip, float last_poll_time,
                                                float time) {
    if (auto error = clip_init_error(clip)) return *error;
    std::vector<FiredEvent> fired;
    if (last_poll_time >= time) return fired;  // false for NaN, which then goes on
    std::vector<StoredEvent> events = stored_events(clip);
    PollStart start = start_poll(events, clip.loop, last_poll_time, time);
    EventIndex current = start.current;
    while (current) {
        // After the first next() the iterator's state is curKey alone: once it has produced
        // as many events as there are keys and still goes on, it repeats a key and never ends.
        if (fired.size() == events.size()) {
            return poll_error(clip, EvalErrorKind::poll_never_ends,
                              "pastEvents' iterator cycles through the events forever; Forge "
                              "never finishes collecting them");
        }
        const StoredEvent& event = events[*current];
        bool first = fired.empty();
        fired.push_back(
            {event.text, first && start.first_offset ? *start.first_offset : event.offset});
        EvalResult<EventIndex> next = next_event(clip, events, *current, start.stop_time);
        if (!next) return next.error();
        current = *next;
    }
    return fired;
}

}  // namespace armlint
