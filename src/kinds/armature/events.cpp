// Checks of `events`: event times (Float.parseFloat at clip init) and texts.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "armlint/evaluate.hpp"
#include "armlint/java_numbers.hpp"
#include "armlint/utf8.hpp"
#include "kinds/armature/handler.hpp"

namespace armlint::armature {

namespace {
// Two times that fire at the same instant: equal as floats (so -0 and 0 too), or both NaN.
bool same_instant(float a, float b) {
    return a == b || (std::isnan(a) && std::isnan(b));
}

// How the help line writes a time back: a float's shortest form, `0` for -0.
std::string plain_time(float time) {
    return time == 0 ? "0" : fmt::format("{}", time);
}
}  // namespace

void Handler::start_events(const json::Frame& frame) {
    clip_.event_times.clear();
    clip_.event_key_ends.clear();
    clip_.event_pointers.clear();
    clip_.event_model_index.clear();
    clip_.event_owner.clear();
    clip_.event_entries = 0;
    clip_.events_begin = frame.begin;
    time_fixes_.clear();
    duplicate_time_fixes_.clear();
    event_key_repeated_ = false;
    raw_event_times_.clear();
    if (current_clip_index_ < facts_.clips.size()) facts_.clips[current_clip_index_].events.clear();
    if (current_clip_) current_clip_->events.clear();
}

// Forge builds the event map from the raw keys in first-occurrence order (each with its last
// value), and a raw key that parses to an earlier key's float replaces it (the evaluator's
// java_float_compare: -0 and 0 stay apart). So the text of an event is the last value of the
// latest raw key, by first occurrence, with that float: a raw key repeated verbatim changes the
// text only if no other raw key took its float over since.
void Handler::on_event_time(const json::Frame& map, std::string_view key, json::KeyEntry& entry,
                            bool duplicate, bool plain) {
    current_event_ = SIZE_MAX;
    if (duplicate) {
        event_key_repeated_ = true;
        const std::size_t i = entry.user;  // index into clip_.event_times
        if (i < clip_.event_owner.size() && clip_.event_owner[i] == map.entry) {
            current_event_ = clip_.event_model_index[i];
        }
        return;
    }
    entry.user = SIZE_MAX;
    ++clip_.event_entries;
    const Span span = Span::string_token(walker_.offset());
    const std::optional<float> time = java_parse_float(key);
    if (!time) {
        if (auto d = walker_.diag(RuleId::invalid_event_time, span))
            d.at(walker_.value_pointer()).says("`\"{}\"` is not an event time", shown(key));
        return;
    }
    raw_event_times_.push_back(*time);
    if (!std::isfinite(*time)) {
        if (auto d = walker_.diag(RuleId::non_finite_event_time, span))
            d.at(walker_.value_pointer()).says("the event time `{}` is not finite", shown(key));
    } else if (!spec(Node::event_map).key_range->contains(*time)) {
        if (auto d = walker_.diag(RuleId::event_time_out_of_range, span))
            d.at(walker_.value_pointer()).says("the event time `{}` is outside [0, 1]", shown(key));
    } else if (!plain) {
        if (auto d = walker_.diag(RuleId::unusual_event_time, span)) {
            d.at(walker_.value_pointer()).says("the event time is written as `\"{}\"`", shown(key));
            d->help = fmt::format("write `\"{}\"`", plain_time(*time));
            // -0 stays a key of its own in Forge: writing it as 0 could merge two events.
            if (!std::signbit(*time)) {
                d->fix = fix::one_edit(
                    Applicability::safe,
                    Edit::replace(span, fmt::format("\"{}\"", fix::plain_decimal(*time))));
                time_fixes_.emplace_back(walker_.sink().kept_count() - 1, *time);
            }
        }
    }
    // An earlier time that collapses with this one (the same Float key), else one that fires at
    // the same instant (-0 and 0).
    std::size_t same = SIZE_MAX;
    bool collapses = false;
    for (std::size_t i = 0; i < clip_.event_times.size() && !collapses; ++i) {
        if (!same_instant(clip_.event_times[i], *time)) continue;
        same = i;
        collapses = java_float_compare(clip_.event_times[i], *time) == 0;
    }
    if (same != SIZE_MAX) {
        if (auto d = walker_.diag(RuleId::duplicate_event_time, span)) {
            d.at(walker_.value_pointer())
                .says("the event time `{}` {} as an earlier one", shown(key),
                      collapses ? "is the same float" : "fires at the same instant");
            d->related.push_back(Related::at(Span::string_token(clip_.event_key_ends[same]),
                                             "the earlier event time"));
            if (!collapses) {
                d->note =
                    "Forge keeps both events (the Float keys -0 and 0 differ) and fires "
                    "both at the same time.";
            }
            // The later raw key replaces the earlier one: the earlier member can go, up to the
            // key after it.
            const json::KeyEntry& earlier = walker_.key_set_of(map).entry(clip_.event_owner[same]);
            if (collapses && earlier.follower_key_end != 0) {
                Edit deletion = Edit::replace(Span::string_token(earlier.copy_key_end), "");
                deletion.until = Span::string_token(earlier.follower_key_end);
                d->fix = fix::one_edit(Applicability::safe, std::move(deletion));
                duplicate_time_fixes_.push_back(walker_.sink().kept_count() - 1);
            }
        }
    }
    if (collapses) {
        current_event_ = clip_.event_model_index[same];
        clip_.event_owner[same] = map.entry;
        entry.user = same;
        return;
    }
    entry.user = clip_.event_times.size();
    clip_.event_times.push_back(*time);
    clip_.event_key_ends.push_back(span.end);
    clip_.event_pointers.push_back(walker_.value_pointer());
    clip_.event_owner.push_back(map.entry);
    if (current_clip_index_ < facts_.clips.size()) {
        auto& events = facts_.clips[current_clip_index_].events;
        current_event_ = events.size();
        events.push_back({{}, {}});
        if (current_clip_) current_clip_->events.push_back(Event{*time, {}});
    }
    clip_.event_model_index.push_back(current_event_);
}

// The time fixes hold when each raw key is written once (a repeated key keeps its value at its
// first position, which deleting or rewriting a copy would move), and a rewritten time shares
// its float with no other key (which of them wins depends on their order).
void Handler::end_events() {
    auto drop = [this](std::size_t i) { walker_.sink().kept(i).fix.reset(); };
    for (const auto& [i, time] : time_fixes_) {
        const float written = time;  // (clang 14 cannot capture a structured binding)
        const auto same = std::count_if(raw_event_times_.begin(), raw_event_times_.end(),
                                        [written](float t) { return same_instant(t, written); });
        if (event_key_repeated_ || same > 1) drop(i);
    }
    if (event_key_repeated_) {
        for (std::size_t i : duplicate_time_fixes_)
            drop(i);
    }
    time_fixes_.clear();
    duplicate_time_fixes_.clear();
}

void Handler::on_event_text(const json::Scalar& value) {
    std::string text(value.text);
    // Gson keeps a number's literal text, except that it reads `-0` as the long 0.
    if (value.kind == json::JsonKind::number && text == "-0") text = "0";
    if (value.kind != json::JsonKind::string) {
        if (auto d = walker_.diag(RuleId::event_not_string, value.span)) {
            d.at(walker_.value_pointer()).says("the event text is {}", json::kind_name(value.kind));
            d->help = fmt::format("write `\"{}\"`", shown(text));
        }
    } else if (!value.pattern_ok) {
        if (auto d = walker_.diag(RuleId::unknown_special_event, value.span)) {
            d.at(walker_.value_pointer())
                .says("`{}` is not a special event Forge knows", shown(text));
            if (text.starts_with("!Transition:") || text.starts_with("!TRANSITION:")) {
                d->help = fmt::format("write `!transition:{}`", shown(text.substr(12)));
            }
        }
    }
    // Gson decodes invalid UTF-8 as U+FFFD: that is the text Forge stores.
    text = valid_utf8(text);
    if (current_clip_index_ < facts_.clips.size()) {
        auto& events = facts_.clips[current_clip_index_].events;
        if (current_event_ < events.size()) events[current_event_] = {text, value.span};
    }
    if (current_clip_ && current_event_ < current_clip_->events.size()) {
        current_clip_->events[current_event_].text = std::move(text);
    }
}

// A718: an event time in [0, 1] that no poll fires (exactly 1 in a clip that does not loop),
// decided by the evaluator polling the clip's events (reachable_events).
void Handler::check_reachable_events() {
    Clip probe{clip_.name, clip_.loop.value_or(false), {}, {}};
    for (float time : clip_.event_times)
        probe.events.push_back(Event{time, {}});
    const std::vector<bool> reachable = reachable_events(probe);
    for (std::size_t i = 0; i < reachable.size(); ++i) {
        if (reachable[i]) continue;
        std::string text;
        const std::size_t model = clip_.event_model_index[i];
        if (current_clip_index_ < facts_.clips.size() &&
            model < facts_.clips[current_clip_index_].events.size()) {
            text = facts_.clips[current_clip_index_].events[model].text;
        }
        DiagnosticBuilder d =
            walker_.diag(RuleId::event_never_fires, Span::string_token(clip_.event_key_ends[i]));
        if (d) {
            d.at(clip_.event_pointers[i])
                .says("the event `{}` at {} never fires: no poll of clip `{}`{} reaches it",
                      shown(text), plain_time(clip_.event_times[i]), shown(clip_.name),
                      probe.loop ? "" : ", which does not loop,");
            d->help = R"(move it just below 1 (`"0.99"`), or add `"loop": true`)";
        }
    }
}

}  // namespace armlint::armature
