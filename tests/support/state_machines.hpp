// Hand-built state machine pieces for the evaluator tests (what the ASM parser would build).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "armlint/state_machine.hpp"

namespace armlint::testing {

inline TimeValue number(float value) {
    TimeValue v;
    v.form = TimeValue::Form::constant;
    v.constant = value;
    return v;
}

inline TimeValue identity_value() {
    TimeValue v;
    v.form = TimeValue::Form::identity;
    return v;
}

inline TimeValue parameter(std::string name) {
    TimeValue v;
    v.form = TimeValue::Form::parameter;
    v.name = std::move(name);
    return v;
}

inline TimeValue operators(std::string ops, std::vector<TimeValue> arguments) {
    TimeValue v;
    v.form = TimeValue::Form::arithmetic;
    v.operators = std::move(ops);
    v.arguments = std::move(arguments);
    return v;
}

inline TimeValue compose(TimeValue g, TimeValue f) {
    TimeValue v;
    v.form = TimeValue::Form::compose;
    v.arguments = {std::move(g), std::move(f)};
    return v;
}

inline ClipNode identity_clip() {
    return ClipNode{};
}

inline ClipNode reference(std::string name) {
    ClipNode c;
    c.form = ClipNode::Form::reference;
    c.name = std::move(name);
    return c;
}

inline ClipNode model_clip(std::string location, std::string clip) {
    ClipNode c;
    c.form = ClipNode::Form::model;
    c.location = std::move(location);
    c.name = std::move(clip);
    return c;
}

inline ClipNode apply(ClipNode clip, TimeValue time) {
    ClipNode c;
    c.form = ClipNode::Form::apply;
    c.clips = {std::move(clip)};
    c.values = {std::move(time)};
    return c;
}

inline ClipNode trigger_positive(ClipNode clip, TimeValue time, std::string event) {
    ClipNode c;
    c.form = ClipNode::Form::trigger_positive;
    c.clips = {std::move(clip)};
    c.values = {std::move(time)};
    c.event = std::move(event);
    return c;
}

inline ClipNode slerp(ClipNode from, ClipNode to, TimeValue input, TimeValue progress) {
    ClipNode c;
    c.form = ClipNode::Form::slerp;
    c.clips = {std::move(from), std::move(to)};
    c.values = {std::move(input), std::move(progress)};
    return c;
}

}  // namespace armlint::testing
