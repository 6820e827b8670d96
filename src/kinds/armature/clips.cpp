// Checks of one clip: `loop`, and the clip-wide rules that need the whole clip (the non-looping
// event hang, single-sample linear variables, a clip that does nothing).
#include <fmt/format.h>

#include "armlint/utf8.hpp"
#include "json/pointer.hpp"
#include "kinds/armature/handler.hpp"

namespace armlint::armature {

namespace {
bool iequals_true(std::string_view s) {
    return s.size() == 4 && (s[0] | 0x20) == 't' && (s[1] | 0x20) == 'r' && (s[2] | 0x20) == 'u' &&
           (s[3] | 0x20) == 'e';
}
}  // namespace

void Handler::on_clip_name(std::string_view name, json::KeyEntry& entry, bool duplicate) {
    clip_.name = name;
    if (!duplicate) {
        entry.user = facts_.clips.size();
        facts_.clips.push_back({valid_utf8(name), Span::string_token(entry.key_end), {}});
        if (build_) model_.clips.push_back(Clip{valid_utf8(name), false, {}, {}});
    }
    current_clip_index_ = entry.user;
    facts_.clips[entry.user].events.clear();  // Forge keeps the last value of a duplicate
    current_clip_ = build_ ? &model_.clips[entry.user] : nullptr;
    if (current_clip_) *current_clip_ = Clip{valid_utf8(name), false, {}, {}};
}

void Handler::start_clip() {
    std::string name = std::move(clip_.name);
    clip_ = ClipState{};
    clip_.name = std::move(name);
}

void Handler::on_loop(const json::Scalar& value) {
    if (value.kind == json::JsonKind::boolean) {
        clip_.loop = value.text == "true";
        return;
    }
    const bool loops = iequals_true(value.text);  // Boolean.parseBoolean
    clip_.loop = loops;
    if (auto d = walker_.diag(RuleId::loop_as_string, value.span)) {
        d.at(walker_.value_pointer()).says("`loop` is the string \"{}\"", shown(value.text));
        d->note = fmt::format("Forge reads it with Boolean.parseBoolean: \"{}\" means {}.",
                              shown(value.text), loops ? "true" : "false");
        d->help = fmt::format("write `\"loop\": {}`", loops ? "true" : "false");
        d->fix =
            fix::one_edit(Applicability::safe, Edit::replace(value.span, loops ? "true" : "false"));
    }
}

void Handler::end_clip(const json::Frame& frame) {
    const bool loops = clip_.loop.value_or(false);
    if (current_clip_) current_clip_->loop = loops;
    if (!loops) {
        for (const SingleSampleTrack& track : clip_.single_sample_linear) {
            if (auto d = walker_.diag(RuleId::single_sample_linear, track.samples_span)) {
                d.at(track.pointer)
                    .says(
                        "`{}` of joint `{}` is `linear` with a single sample in clip `{}`, "
                        "which does not loop",
                        track.variable ? variable_name(*track.variable) : "the variable",
                        shown(track.joint), shown(clip_.name));
            }
        }
        if (clip_.event_times.size() >= 2) {
            DiagnosticBuilder d =
                walker_.diag(RuleId::non_looping_events_hang,
                             Span::exact_range(clip_.events_begin, clip_.events_begin + 1));
            if (d) {
                std::string pointer = walker_.container_pointer();
                json::append_pointer_token(pointer,
                                           grammar().key_of(id(Node::clip), id(Node::event_map)));
                d.at(std::move(pointer))
                    .says("clip `{}` does not loop but has {} events", shown(clip_.name),
                          clip_.event_times.size());
                if (!clip_.loop) d->help = "add `\"loop\": true`, or keep one event";
            }
        }
    }
    clip_.single_sample_linear.clear();
    check_reachable_events();
    const auto& g = grammar();
    const bool complete =
        frame.has_field(g.field_index(id(Node::clip), id(Node::joint_clip_map))) &&
        frame.has_field(g.field_index(id(Node::clip), id(Node::event_map)));
    if (complete && clip_.track_count == 0 && clip_.event_entries == 0) {
        if (auto d =
                walker_.diag(RuleId::empty_clip, Span::exact_range(frame.begin, frame.begin + 1)))
            d.at(walker_.container_pointer())
                .says("clip `{}` animates nothing and has no events", shown(clip_.name));
    }
    current_clip_ = nullptr;
}

}  // namespace armlint::armature
