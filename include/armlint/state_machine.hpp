// An animation state machine (ASM) file as Forge 1.12.2 binds it (AnimationStateMachine, Clips,
// TimeValues; ../shared/asm-behaviour.md §2): parameters, clips, states, transitions and the start
// state. The checker builds one from a file that has no load errors (CheckOptions
// .build_state_machine); the evaluator (evaluate_state_machine.hpp) plays it. No I/O here.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace armlint {

// A time value: a float -> float function of the ASM's time input (seconds, for blocks).
struct TimeValue {
    enum class Form : unsigned char {
        constant,    // a number
        identity,    // "#identity": returns its input
        parameter,   // "#name": a parameter of the file, or one the mod's code supplies
        compose,     // ["compose", g, f]: g(f(input))
        arithmetic,  // ["+-*/mMrRfF...", a1, a2, ...]: one argument per operator character
    };
    Form form = Form::constant;
    float constant = 0;                // constant: the number, narrowed to float as Gson does
    std::string name;                  // parameter: the name after '#'
    std::string operators;             // arithmetic: the operator characters, in order
    std::vector<TimeValue> arguments;  // compose: {g, f}; arithmetic: a1, a2, ...
    std::size_t offset = 0;            // where the value begins in the file (for messages)
};

// A clip of the ASM's `clips` (or an argument of one).
struct ClipNode {
    enum class Form : unsigned char {
        identity,          // "#identity": no motion, no events
        reference,         // "#name": the entry `name` of this file's `clips`
        model,             // "<location>@<clip>": a clip of a model's armature
        apply,             // ["apply", clip, time]: clip sampled at time(t)
        slerp,             // ["slerp", from, to, input, progress]
        trigger_positive,  // ["trigger_positive", clip, time, event]
    };
    Form form = Form::identity;
    std::string name;      // reference: the clip name; model: the clip name after the last '@'
    std::string location;  // model: the text before the last '@', as written
    std::vector<ClipNode> clips;    // apply, trigger_positive: {clip}; slerp: {from, to}
    std::vector<TimeValue> values;  // apply, trigger_positive: {time}; slerp: {input, progress}
    std::string event;              // trigger_positive: the event text
    std::size_t offset = 0;         // where the clip begins in the file (for messages)
};

struct StateMachine {
    // Duplicate keys: the last copy wins for parameters and clips (Gson builds a map).
    std::vector<std::pair<std::string, TimeValue>> parameters;  // file order, unique names
    std::vector<std::pair<std::string, ClipNode>> clips;        // file order, unique names
    std::vector<std::string> states;                            // file order
    // Every from -> to edge, duplicate keys merged (a multimap), file order.
    std::vector<std::pair<std::string, std::string>> transitions;
    std::string start_state;

    const TimeValue* parameter(const std::string& name) const {
        for (const auto& [n, v] : parameters)
            if (n == name) return &v;
        return nullptr;
    }
    const ClipNode* clip(const std::string& name) const {
        for (const auto& [n, c] : clips)
            if (n == name) return &c;
        return nullptr;
    }
};

// The parameters the mod's code must supply (a `#name` the file's `parameters` do not define)
// that `value` or the clip tree `clip` reads, following the file's parameters and `#clip`
// references; appended to `out` once each, in order of first use
// (src/kinds/state_machine/parameters_from_code.cpp).
void add_code_parameters(const TimeValue& value, const StateMachine& machine,
                         std::vector<std::string>& out);
void add_code_parameters(const ClipNode& clip, const StateMachine& machine,
                         std::vector<std::string>& out);

// Those that any parameter or clip of the file reads.
std::vector<std::string> code_parameters(const StateMachine& machine);

}  // namespace armlint
