// Which parameters of a state machine the mod's code must supply (asm-behaviour.md §2 "Custom
// parameters from mod code"): a `#name` that the file's `parameters` do not define. The file's
// own parameters are followed (a cycle is visited once), `#clip` references too.
#include "armlint/state_machine.hpp"

#include <algorithm>
#include <set>

namespace armlint {

namespace {

void add_unique(std::vector<std::string>& out, const std::string& name) {
    if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
}

void value_parameters(const TimeValue& value, const StateMachine& machine,
                      std::set<std::string>& seen, std::vector<std::string>& out) {
    if (value.form == TimeValue::Form::parameter) {
        if (!seen.insert(value.name).second) return;
        if (const TimeValue* defined = machine.parameter(value.name)) {
            value_parameters(*defined, machine, seen, out);
        } else {
            add_unique(out, value.name);
        }
        return;
    }
    for (const TimeValue& argument : value.arguments)
        value_parameters(argument, machine, seen, out);
}

void clip_parameters(const ClipNode& clip, const StateMachine& machine,
                     std::set<std::string>& clips_seen, std::vector<std::string>& out) {
    if (clip.form == ClipNode::Form::reference) {
        if (!clips_seen.insert(clip.name).second) return;
        if (const ClipNode* target = machine.clip(clip.name)) {
            clip_parameters(*target, machine, clips_seen, out);
        }
        return;
    }
    for (const TimeValue& value : clip.values) {
        std::set<std::string> seen;
        value_parameters(value, machine, seen, out);
    }
    for (const ClipNode& child : clip.clips)
        clip_parameters(child, machine, clips_seen, out);
}

}  // namespace

void add_code_parameters(const TimeValue& value, const StateMachine& machine,
                         std::vector<std::string>& out) {
    std::set<std::string> seen;
    value_parameters(value, machine, seen, out);
}

void add_code_parameters(const ClipNode& clip, const StateMachine& machine,
                         std::vector<std::string>& out) {
    std::set<std::string> clips_seen;
    clip_parameters(clip, machine, clips_seen, out);
}

std::vector<std::string> code_parameters(const StateMachine& machine) {
    std::vector<std::string> out;
    for (const auto& [name, value] : machine.parameters)
        add_code_parameters(value, machine, out);
    for (const auto& [name, clip] : machine.clips)
        add_code_parameters(clip, machine, out);
    return out;
}

}  // namespace armlint
