// Which events of a clip some poll can fire, decided by polling (past_events, the evaluator's
// pastEvents) rather than by a second statement of Forge's rules. An event at time t in [0, 1]
// fires, if at all, in a poll whose window holds t's fractional part: the tightest windows there
// and a few around it and across the wrap at 1 are tried. Exactly 1 in a clip that does not loop
// is the case none of them fires: floorKey of a fraction below 1 never reaches it, and lowerKey
// only goes down (forge-behaviour.md, "Event firing").
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "armlint/evaluate.hpp"

namespace armlint {

namespace {

float below(float f) {
    return std::nextafter(f, -std::numeric_limits<float>::infinity());
}
float above(float f) {
    return std::nextafter(f, std::numeric_limits<float>::infinity());
}

struct Window {
    float from, to;
};

// Every window tried for an event whose fractional time is `f`.
std::vector<Window> windows_at(float f) {
    return {{f, above(f)},
            {below(f), above(f)},
            {f - 1.0f / 64, f + 1.0f / 64},
            {f - 0.25f, f + 0.25f},
            {f + 1.0f, above(f + 1.0f)},
            {0.99f, 1.01f},
            {0.75f, 1.25f},
            {0.0f, 0.5f},
            {0.5f, 1.0f}};
}

}  // namespace

std::vector<bool> reachable_events(const Clip& clip) {
    std::vector<bool> reachable(clip.events.size(), true);
    if (clip.events.size() > kMaxReachEvents) return reachable;
    // The events alone (a joint clip's init failure is another matter), each text its index.
    Clip probe{clip.name, clip.loop, {}, {}};
    for (std::size_t i = 0; i < clip.events.size(); ++i)
        probe.events.push_back({clip.events[i].time, std::to_string(i)});
    for (std::size_t i = 0; i < clip.events.size(); ++i) {
        const float t = clip.events[i].time;
        if (!std::isfinite(t) || t < 0.0f || t > 1.0f) continue;  // E502, E503
        // A later event with the same Float key replaces this one (E505).
        const bool replaced =
            std::any_of(clip.events.begin() + static_cast<std::ptrdiff_t>(i) + 1, clip.events.end(),
                        [t](const Event& e) { return java_float_compare(e.time, t) == 0; });
        if (replaced) continue;
        const std::string wanted = std::to_string(i);
        const float f = t - static_cast<float>(std::floor(static_cast<double>(t)));
        bool fires = false;
        for (const Window& w : windows_at(f)) {
            EvalResult<std::vector<FiredEvent>> fired = past_events(probe, w.from, w.to);
            // A poll that hangs or never ends may have reached it: not "never".
            fires = !fired || std::any_of(fired->begin(), fired->end(),
                                          [&](const FiredEvent& e) { return e.text == wanted; });
            if (fires) break;
        }
        reachable[i] = fires;
    }
    return reachable;
}

}  // namespace armlint
