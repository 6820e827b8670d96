// One AnimationStateMachine.apply(time) poll (asm-behaviour.md §2 "Events and ! specials"): the
// current state's events, then every event starting with '!' handled oldest first: a
// `!transition:NAME` calls transition(NAME) with NAME verbatim, any other is logged and dropped.
// A transition that throws aborts the poll; the state keeps what the earlier ones did.
#include <algorithm>
#include <string_view>

#include "armlint/evaluate_state_machine.hpp"
#include "clip_references.hpp"

namespace armlint {

namespace {

constexpr std::string_view kTransitionPrefix = "!transition:";

bool has_edge(const StateMachine& machine, const std::string& from, const std::string& to) {
    return std::any_of(machine.transitions.begin(), machine.transitions.end(),
                       [&](const auto& edge) { return edge.first == from && edge.second == to; });
}

// AnimationStateMachine.transition(target) from `current`; nothing when it succeeds.
std::optional<EvalError> transition_error(const StateMachine& machine, const std::string& current,
                                          const std::string& target) {
    if (!usable_state(machine, target)) {
        return asm_eval::state_machine_error(
            EvalErrorKind::unknown_state,
            "unknown state: " + target +
                ": Forge throws IllegalStateException (a state must be listed in `states` and "
                "have a clip)");
    }
    if (!has_edge(machine, current, target)) {
        return asm_eval::state_machine_error(
            EvalErrorKind::no_transition,
            "Forge throws IllegalArgumentException: no transition from current clip \"" + current +
                "\" to the clip \"" + target + "\" found.");
    }
    return std::nullopt;
}

}  // namespace

bool usable_state(const StateMachine& machine, const std::string& name) {
    return machine.clip(name) != nullptr &&
           std::find(machine.states.begin(), machine.states.end(), name) != machine.states.end();
}

StatePoll poll_state(const std::string& state, float last_poll_time, float time,
                     const MachineContext& context) {
    StatePoll poll;
    poll.state_after = state;
    const ClipNode* clip = context.machine.clip(state);
    if (clip == nullptr || !usable_state(context.machine, state)) {
        poll.error = transition_error(context.machine, state, state);
        return poll;
    }
    EvalResult<std::vector<FiredEvent>> fired = clip_events(*clip, last_poll_time, time, context);
    if (!fired) {
        poll.error = fired.error();
        return poll;
    }
    for (const FiredEvent& event : *fired)
        poll.events.push_back({event, StateEvent::Effect::for_mod, {}});
    for (auto it = poll.events.rbegin(); it != poll.events.rend(); ++it) {
        const std::string& text = it->event.text;
        if (text.empty() || text.front() != '!') continue;
        if (poll.error) {
            it->effect = StateEvent::Effect::not_reached;
            continue;
        }
        if (text.compare(0, kTransitionPrefix.size(), kTransitionPrefix) != 0) {
            it->effect = StateEvent::Effect::dropped;
            continue;
        }
        it->target = text.substr(kTransitionPrefix.size());
        poll.error = transition_error(context.machine, poll.state_after, it->target);
        if (poll.error) {
            it->effect = StateEvent::Effect::failed;
        } else {
            it->effect = StateEvent::Effect::transition;
            poll.state_after = it->target;
        }
    }
    return poll;
}

}  // namespace armlint
