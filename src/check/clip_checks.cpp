// Checks of one clip: `loop`, events (Float.parseFloat at clip init), and the clip-wide rules
// that need the whole clip (the non-looping event hang, single-sample linear variables).
#include <fmt/format.h>

#include <bit>
#include <cmath>
#include <cstring>

#include "armlint/java_numbers.hpp"
#include "check/walker.hpp"

namespace armlint::detail {

namespace {
// Float.compareTo equality, which Forge's event map uses: NaN equals NaN, -0 differs from 0.
bool same_java_float(float a, float b) {
    if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
    return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b);
}

// The usual way to write an event time: a plain JSON-style decimal such as 0, 0.5 or 1.
bool plain_decimal(std::string_view s) {
    std::size_t i = 0;
    if (i < s.size() && s[i] == '-') ++i;
    const std::size_t digits_start = i;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9')
        ++i;
    if (i == digits_start || (s[digits_start] == '0' && i - digits_start > 1)) return false;
    if (i < s.size() && s[i] == '.') {
        const std::size_t frac_start = ++i;
        while (i < s.size() && s[i] >= '0' && s[i] <= '9')
            ++i;
        if (i == frac_start) return false;
    }
    return i == s.size();
}

bool iequals_true(std::string_view s) {
    return s.size() == 4 && (s[0] | 0x20) == 't' && (s[1] | 0x20) == 'r' && (s[2] | 0x20) == 'u' &&
           (s[3] | 0x20) == 'e';
}
}  // namespace

void Walker::on_clip_name(std::string_view name, KeySeen& seen, bool duplicate) {
    clip_.name = name;
    if (!options_.build_armature) return;
    if (!duplicate) {
        seen.model_index = model_.clips.size();
        model_.clips.push_back(Clip{std::string(name), false, {}, {}});
    }
    current_clip_ = &model_.clips[seen.model_index];
    *current_clip_ = Clip{std::string(name), false, {}, {}};
}

void Walker::start_clip() {
    std::string name = std::move(clip_.name);
    clip_.object = ObjectContext{};
    clip_.name = std::move(name);
    clip_.loop.reset();
    clip_.joint_clip_count = clip_.track_count = clip_.event_entries = 0;
    clip_.event_times.clear();
    clip_.event_key_ends.clear();
    clip_.event_model_index.clear();
    clip_.event_owner.clear();
    clip_.events_begin = clip_.events_end = 0;
    clip_.pending_single_sample_linear.clear();
}

void Walker::on_loop(JsonKind kind, std::string_view text, Span span) {
    if (kind == JsonKind::boolean) {
        clip_.loop = text == "true";
        return;
    }
    if (kind != JsonKind::string) {
        wrong_kind(Node::loop, kind, span);
        return;
    }
    const bool value = iequals_true(text);
    clip_.loop = value;
    if (Diagnostic* d = report(RuleId::loop_as_string, span, value_pointer(),
                               fmt::format("`loop` is the string \"{}\"", text))) {
        d->note = fmt::format("Forge reads it with Boolean.parseBoolean: \"{}\" means {}.", text,
                              value ? "true" : "false");
        d->help = fmt::format("write `\"loop\": {}`", value ? "true" : "false");
    }
}

void Walker::end_clip(const Frame& frame) {
    const bool loops = clip_.loop.value_or(false);
    if (current_clip_) current_clip_->loop = loops;
    if (!loops) {
        for (Diagnostic& d : clip_.pending_single_sample_linear)
            push_diagnostic(std::move(d));
        if (clip_.event_times.size() >= 2) {
            Diagnostic* d = report(RuleId::non_looping_events_hang,
                                   Span::exact_range(clip_.events_begin, clip_.events_begin + 1),
                                   container_pointer() + "/events",
                                   fmt::format("clip `{}` does not loop but has {} events",
                                               clip_.name, clip_.event_times.size()));
            if (d && !clip_.loop) d->help = "add `\"loop\": true`, or keep one event";
        }
    }
    clip_.pending_single_sample_linear.clear();
    const ObjectContext& object = clip_.object;
    const bool complete = (object.present & 0b110) == 0b110;  // joint_clips and events given
    if (complete && clip_.track_count == 0 && clip_.event_entries == 0) {
        report(RuleId::empty_clip, Span::exact_range(frame.begin, frame.begin + 1),
               container_pointer(),
               fmt::format("clip `{}` animates nothing and has no events", clip_.name));
    }
    current_clip_ = nullptr;
}

void Walker::start_events() {
    clip_.event_times.clear();
    clip_.event_key_ends.clear();
    clip_.event_model_index.clear();
    clip_.event_owner.clear();
    clip_.event_entries = 0;
    clip_.events_begin = frames_.back().begin;
    if (current_clip_) current_clip_->events.clear();
}

void Walker::end_events(const Frame&) {
    clip_.events_end = bracket_end();
}

// Forge builds the event map from the raw keys in first-occurrence order (each with its last
// value), and a raw key that parses to an earlier key's float replaces it. So the text of an
// event is the last value of the latest raw key, by first occurrence, with that float: a raw key
// repeated verbatim changes the text only if no other raw key took its float over since.
void Walker::on_event_time(std::string_view key, KeySeen& seen, bool duplicate) {
    current_event_ = SIZE_MAX;
    if (duplicate) {
        const std::size_t i = seen.model_index;  // index into clip_.event_times
        if (i < clip_.event_owner.size() && clip_.event_owner[i] == &seen) {
            current_event_ = clip_.event_model_index[i];
        }
        return;
    }
    seen.model_index = SIZE_MAX;
    ++clip_.event_entries;
    const Span span = Span::string_token(stream_.Tell());
    std::optional<float> time = java_parse_float(key);
    if (!time) {
        report(RuleId::invalid_event_time, span, value_pointer(),
               fmt::format("`\"{}\"` is not an event time", key));
        return;
    }
    if (!std::isfinite(*time)) {
        report(RuleId::non_finite_event_time, span, value_pointer(),
               fmt::format("the event time `{}` is not finite", key));
    } else if (*time < 0 || *time > 1) {
        report(RuleId::event_time_out_of_range, span, value_pointer(),
               fmt::format("the event time `{}` is outside [0, 1]", key));
    } else if (!plain_decimal(key)) {
        if (Diagnostic* d = report(RuleId::unusual_event_time, span, value_pointer(),
                                   fmt::format("the event time is written as `\"{}\"`", key))) {
            d->help = fmt::format("write `\"{}\"`", *time);
        }
    }
    for (std::size_t i = 0; i < clip_.event_times.size(); ++i) {
        if (!same_java_float(clip_.event_times[i], *time)) continue;
        if (Diagnostic* d = report(RuleId::duplicate_event_time, span, value_pointer(),
                                   fmt::format("the event time `{}` is the same float as an "
                                               "earlier one",
                                               key))) {
            d->related.push_back(
                {Span::string_token(clip_.event_key_ends[i]), "the earlier event time", {}});
        }
        current_event_ = clip_.event_model_index[i];
        clip_.event_owner[i] = &seen;
        seen.model_index = i;
        return;
    }
    seen.model_index = clip_.event_times.size();
    clip_.event_times.push_back(*time);
    clip_.event_key_ends.push_back(span.end);
    clip_.event_owner.push_back(&seen);
    if (current_clip_) {
        current_event_ = current_clip_->events.size();
        current_clip_->events.push_back(Event{*time, {}});
    }
    clip_.event_model_index.push_back(current_event_);
}

void Walker::on_event_text(JsonKind kind, std::string_view text, Span span) {
    std::string value(text);
    if (kind == JsonKind::number) {
        // Gson keeps a number's literal text, except that it reads `-0` as the long 0.
        value = scalar_text_before(span.end);
        if (value == "-0") value = "0";
    }
    if (kind != JsonKind::string) {
        if (Diagnostic* d = report(RuleId::event_not_string, span, value_pointer(),
                                   fmt::format("the event text is {}", kind_name(kind)))) {
            d->help = fmt::format("write `\"{}\"`", value);
        }
    } else if (value.starts_with('!') && !value.starts_with("!transition:")) {
        if (Diagnostic* d = report(RuleId::unknown_special_event, span, value_pointer(),
                                   fmt::format("`{}` is not a special event Forge knows", value))) {
            if (value.size() > 1 &&
                (value.starts_with("!Transition:") || value.starts_with("!TRANSITION:"))) {
                d->help = fmt::format("write `!transition:{}`", value.substr(12));
            }
        }
    }
    if (current_clip_ && current_event_ < current_clip_->events.size()) {
        current_clip_->events[current_event_].text = std::move(value);
    }
}

}  // namespace armlint::detail
