// Which states can fire which events (asm-behaviour.md §2 "Events and ! specials"): each usable
// state's clip tree is walked as Forge polls it (IClip.pastEvents), through `#clip` references
// and every form: a model clip fires its armature clip's events, a trigger_positive its own
// event, a slerp the events of both sides. The rules on `!transition:` events (A717) read this.
//
// Below an `apply` or a `slerp` whose time is a constant, the clip is polled over the empty
// window [c, c] and fires nothing; a trigger_positive whose time is a constant never sees it go
// from negative to non-negative. The parameters the mod's code supplies that are met on the way
// are kept: they decide whether and when the events fire, which no file says.
#include <algorithm>
#include <functional>
#include <set>

#include "kinds/state_machine/handler.hpp"

namespace armlint::machine {

namespace {

void add_unique(std::vector<std::string>& into, const std::string& name) {
    if (std::find(into.begin(), into.end(), name) == into.end()) into.push_back(name);
}

bool is_constant(const ClipNode& node) {
    return node.values.empty() || node.values[0].form == TimeValue::Form::constant;
}

}  // namespace

void Handler::collect_event_sources() {
    using Names = std::vector<std::string>;
    auto with_time = [this](Names code, const TimeValue& value) {
        add_code_parameters(value, machine_, code);
        return code;
    };
    auto note_state = [](auto& source, const std::string& state, const Names& code) {
        add_unique(source.states, state);
        for (const std::string& name : code)
            add_unique(source.code_parameters, name);
    };
    for (const std::string& state : facts_.states) {
        std::set<std::string> visited{state};
        std::function<void(const ClipNode&, const Names&)> visit = [&](const ClipNode& node,
                                                                       const Names& code) {
            switch (node.form) {
                case ClipNode::Form::identity:
                    return;
                case ClipNode::Form::model:
                    for (StateMachineFacts::ModelClip& m : facts_.model_clips) {
                        if (m.span.begin == node.offset) note_state(m, state, code);
                    }
                    return;
                case ClipNode::Form::reference:
                    if (!visited.insert(node.name).second) return;
                    if (const ClipNode* target = machine_.clip(node.name)) visit(*target, code);
                    return;
                case ClipNode::Form::apply:
                case ClipNode::Form::slerp:
                    if (is_constant(node)) return;  // held at one time: no event fires
                    for (const ClipNode& child : node.clips)
                        visit(child, with_time(code, node.values[0]));
                    return;
                case ClipNode::Form::trigger_positive:
                    if (!is_constant(node)) {
                        const Names own = with_time(code, node.values[0]);
                        for (StateMachineFacts::TriggerEvent& e : facts_.trigger_events) {
                            if (e.clip_offset == node.offset) note_state(e, state, own);
                        }
                    }
                    for (const ClipNode& child : node.clips)
                        visit(child, code);
                    return;
            }
        };
        if (const ClipNode* root = machine_.clip(state)) visit(*root, {});
    }
}

}  // namespace armlint::machine
