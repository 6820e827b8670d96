// The rules on one clip or time value of an ASM: its form, its head and its element count
// (asm-behaviour.md §2 and §3), and how each becomes a node of the StateMachine.
#include <fmt/format.h>

#include <cmath>

#include "armlint/java_numbers.hpp"
#include "armlint/suggest.hpp"
#include "armlint/utf8.hpp"
#include "fix/make_fix.hpp"
#include "kinds/state_machine/handler.hpp"
#include "pack/resource_location.hpp"

namespace armlint::machine {

namespace {
constexpr std::string_view kClipHeads[] = {"apply", "slerp", "trigger_positive"};
}  // namespace

ClipNode Handler::clip_from_string(const json::Scalar& value) {
    ClipNode clip;
    clip.offset = value.span.begin;
    const std::string text = valid_utf8(value.text);
    if (text.starts_with('#')) {
        clip.name = text.substr(1);
        if (clip.name == "identity") return clip;
        clip.form = ClipNode::Form::reference;
        clip_refs_.push_back({clip.name, value.span, walker_.value_pointer(), clip_key_});
        return clip;
    }
    if (std::optional<pack::ModelClipReference> ref = pack::split_model_clip(text)) {
        clip.form = ClipNode::Form::model;
        clip.location = ref->location;
        clip.name = ref->clip;
        facts_.model_clips.push_back(
            {ref->location, ref->clip, value.span, walker_.value_pointer(), {}, {}});
        return clip;
    }
    DiagnosticBuilder d = walker_.diag(RuleId::clip_without_at, value.span);
    if (d) {
        d.at(walker_.value_pointer())
            .says("the clip `{}` has no `@<clip>` and no leading `#`", shown(text));
        d->help = fmt::format(
            "name one of the model's clips, `{}@<clip>`, or write `#<name>` "
            "for a clip of this file",
            shown(text));
    }
    return clip;
}

TimeValue Handler::time_from_scalar(const json::Scalar& value) {
    TimeValue tv;
    tv.offset = value.span.begin;
    if (value.kind == json::JsonKind::number) {
        if (!std::isfinite(value.number)) {
            if (auto d = walker_.diag(RuleId::invalid_time_value, value.span))
                d.at(walker_.value_pointer())
                    .says("`{}` is not a time value: Gson reads it as a string", shown(value.text));
        }
        tv.constant = static_cast<float>(value.number);
        return tv;
    }
    const std::string text = valid_utf8(value.text);
    if (text == "#identity") {
        tv.form = TimeValue::Form::identity;
        return tv;
    }
    if (text.starts_with('#')) {
        tv.form = TimeValue::Form::parameter;
        tv.name = text.substr(1);
        // The owner, for parameter cycles: the parameter whose value holds the reference.
        parameter_refs_.push_back({tv.name, value.span, walker_.value_pointer(),
                                   in_parameters_ ? parameter_key_ : std::string()});
        return tv;
    }
    DiagnosticBuilder d = walker_.diag(RuleId::invalid_time_value, value.span);
    if (!d) return tv;
    d.at(walker_.value_pointer());
    if (const std::optional<double> number = java_parse_double(text)) {
        d.says("`\"{}\"` is a number in quotes: a time value string must start with `#`",
               shown(text));
        d->help = fmt::format("write the number without quotes: `{}`", shown(text));
        // Forge fails on the file, and the number has one evident meaning.
        if (const std::optional<std::string> literal = fix::json_number_literal(text, *number)) {
            d->fix = fix::one_edit(Applicability::safe, Edit::replace(value.span, *literal));
        }
    } else {
        d.says("`\"{}\"` is not a time value", shown(text));
        d->help = fmt::format("a parameter is written `#{}`; a constant is a number", shown(text));
    }
    return tv;
}

void Handler::head(bool is_clip, const json::Scalar& value) {
    if (pending_.empty()) return;
    Pending& p = pending_.back();
    const int form = walker_.top().field;
    const std::string text = valid_utf8(value.text);
    if (is_clip) {
        if (form >= 0) {
            p.clip.form = form == static_cast<int>(ClipForm::apply) ? ClipNode::Form::apply
                          : form == static_cast<int>(ClipForm::slerp)
                              ? ClipNode::Form::slerp
                              : ClipNode::Form::trigger_positive;
            return;
        }
        if (DiagnosticBuilder d = walker_.diag(RuleId::invalid_clip, value.span)) {
            d.at(walker_.value_pointer());
            if (value.kind == json::JsonKind::string) {
                d.says("`{}` is not a clip form", shown(text));
            } else {
                d.says("a clip array must start with its form's name");
            }
            d->help = did_you_mean(text, kClipHeads, "a clip array starts with one of ");
            d->note = "The form names are case-sensitive.";
        }
        return;
    }
    if (form == static_cast<int>(TimeForm::compose)) {
        p.value.form = TimeValue::Form::compose;
        return;
    }
    if (form == static_cast<int>(TimeForm::arithmetic)) {
        p.value.form = TimeValue::Form::arithmetic;
        p.value.operators = text;
        return;
    }
    if (DiagnosticBuilder d = walker_.diag(RuleId::invalid_time_value, value.span)) {
        d.at(walker_.value_pointer());
        if (value.kind == json::JsonKind::string) {
            d.says("`{}` is neither `compose` nor a string of operators", shown(text));
        } else {
            d.says("a time value array must start with `compose` or its operators");
        }
        d->help = "the operators are + - * / m M r R f F, one argument for each";
    }
}

void Handler::check_arity(const json::Frame& frame, Pending& p) {
    const Span span = Span::exact_range(frame.begin, walker_.bracket_end());
    const std::uint32_t elements = frame.count;
    const RuleId rule = p.is_clip ? RuleId::invalid_clip : RuleId::invalid_time_value;
    if (elements == 0) {
        if (auto d = walker_.diag(rule, span))
            d.at(walker_.container_pointer())
                .says("an empty array is not a {}", p.is_clip ? "clip" : "time value");
        return;
    }
    if (frame.field < 0) return;  // the head was reported
    const TaggedForm& form = walker_.spec(frame.node).forms[static_cast<std::size_t>(frame.field)];
    const std::uint32_t arguments = elements - 1;
    if (form.head_pattern != nullptr) {
        const std::size_t operators = p.value.operators.size();
        if (arguments < operators) {
            DiagnosticBuilder d = walker_.diag(RuleId::missing_operator_argument, span);
            if (d) {
                d.at(walker_.container_pointer())
                    .says("`{}` has {} operators but {} argument{}", shown(p.value.operators),
                          operators, arguments, arguments == 1 ? "" : "s");
                d->help = "give one argument per operator character";
            }
        } else if (arguments > operators) {
            const std::size_t extra = arguments - operators;
            if (auto d = walker_.diag(RuleId::extra_operator_argument, span))
                d.at(walker_.container_pointer())
                    .says("`{}` uses {} argument{}; {} more {} ignored", shown(p.value.operators),
                          operators, operators == 1 ? "" : "s", extra, extra == 1 ? "is" : "are");
        }
        return;
    }
    if (arguments != form.arguments.size()) {
        DiagnosticBuilder d = walker_.diag(rule, span);
        if (d) {
            d.at(walker_.container_pointer())
                .says("`{}` takes exactly {} arguments, found {}", form.head, form.arguments.size(),
                      arguments);
            d->help = std::string(form.description);
        }
    }
}

void Handler::attach_clip(ClipNode&& clip) {
    if (!pending_.empty()) {
        if (pending_.back().is_clip) pending_.back().clip.clips.push_back(std::move(clip));
        return;
    }
    for (auto& [name, existing] : machine_.clips) {
        if (name == clip_key_) {
            existing = std::move(clip);  // the last copy of a key wins
            return;
        }
    }
    machine_.clips.emplace_back(clip_key_, std::move(clip));
}

void Handler::attach_time(TimeValue&& value) {
    if (!pending_.empty()) {
        Pending& parent = pending_.back();
        if (parent.is_clip) {
            parent.clip.values.push_back(std::move(value));
        } else {
            parent.value.arguments.push_back(std::move(value));
        }
        return;
    }
    for (auto& [name, existing] : machine_.parameters) {
        if (name == parameter_key_) {
            existing = std::move(value);
            return;
        }
    }
    machine_.parameters.emplace_back(parameter_key_, std::move(value));
}

}  // namespace armlint::machine
