// How the walker words and places diagnostics: JSON pointers, and the diagnostics every level of
// every kind shares (unknown, duplicate and missing keys).
#include <fmt/format.h>

#include <algorithm>
#include <vector>

#include "armlint/suggest.hpp"
#include "armlint/utf8.hpp"
#include "fix/make_fix.hpp"
#include "json/pointer.hpp"
#include "json/walker_core.hpp"

namespace armlint::json {

Diagnostic WalkerCore::make_diagnostic(RuleId rule, Span span, std::string pointer,
                                       std::string message) const {
    return rule_diagnostic(rule, span, std::move(message), std::move(pointer));
}

// The sink decides before the message is formatted, so diagnostics the policy turns off or the
// cap only counts cost no formatting.
Diagnostic* WalkerCore::report(RuleId rule, Span span, std::string pointer, std::string message) {
    if (!sink_.admit(rule)) return nullptr;
    return sink_.keep(make_diagnostic(rule, span, std::move(pointer), std::move(message)));
}

std::string WalkerCore::pointer_upto(std::size_t frame_count, bool include_last_key) const {
    std::string out;
    for (std::size_t i = 0; i < frame_count; ++i) {
        const Frame& f = frames_[i];
        if (i + 1 == frame_count && !include_last_key) break;
        switch (f.mode) {
            case FrameMode::object:
            case FrameMode::map:
                if (f.has_key) {
                    append_pointer_token(out,
                                         std::string_view(keys_).substr(f.key_base, f.key_size));
                }
                break;
            case FrameMode::list:
            case FrameMode::pair_list:
            case FrameMode::pair_entry:
            case FrameMode::tagged:
                if (f.count > 0) out += fmt::format("/{}", f.count - 1);
                break;
            case FrameMode::skip:
                return out;
        }
    }
    return out;
}

std::string WalkerCore::value_pointer() const {
    return pointer_upto(frames_.size(), true);
}

std::string WalkerCore::container_pointer() const {
    return pointer_upto(frames_.size(), false);
}

void WalkerCore::report_unknown_key(const Frame& frame, std::string_view key, Span span) {
    const NodeSpec& s = spec(frame.node);
    Diagnostic* d = report(RuleId::unknown_key, span, value_pointer(),
                           fmt::format("unknown key `{}` in the {}", shown(key), s.label));
    if (d == nullptr) return;
    std::vector<std::string_view> known;
    for (const Field& f : s.fields)
        known.push_back(f.key);
    d->help = did_you_mean(key, known,
                           fmt::format("delete it, or start it with `{}` to keep it as a comment; "
                                       "the {} keys are ",
                                       kCommentKeyPrefix, s.label));
    // The rename, unless the object already has that key (it would become a duplicate).
    if (const auto sole = sole_closest_name(key, known)) {
        const auto index =
            static_cast<int>(std::find(known.begin(), known.end(), *sole) - known.begin());
        if (!frame.has_field(index)) {
            d->fix =
                fix::one_edit(Applicability::unsafe, Edit::replace(span, fix::json_string(*sole)));
        }
    }
}

void WalkerCore::report_duplicate_key(const NodeSpec& s, std::string_view key, Span span,
                                      const KeyEntry& earlier) {
    Diagnostic* d = report(RuleId::duplicate_key, span, value_pointer(),
                           fmt::format("duplicate key `{}`", shown(key)));
    if (d == nullptr) return;
    d->related.push_back(Related::at(Span::string_token(earlier.key_end), "first defined here"));
    // Forge ignores the earlier copy: delete it, up to the key after it. In a map the kept value
    // sits where the first key was, so only a copy right before this one can go unnoticed.
    const bool in_order = s.shape != Shape::map || earlier.follower_key_end == span.end;
    if (s.duplicates == DuplicateKeys::last_wins && earlier.copy_key_end != 0 &&
        earlier.follower_key_end != 0 && in_order) {
        Edit deletion = Edit::replace(Span::string_token(earlier.copy_key_end), "");
        deletion.until = Span::string_token(earlier.follower_key_end);
        d->fix = fix::one_edit(Applicability::safe, std::move(deletion));
    }
    switch (s.duplicates) {
        case DuplicateKeys::last_wins:
            d->note = s.shape == Shape::map
                          ? "Forge keeps the last value, at the position of the first key."
                          : "Forge keeps the last value; the earlier one is never used.";
            break;
        case DuplicateKeys::bind_each:
            d->note =
                "Forge binds both copies in order and keeps the last; an invalid first copy "
                "still fails the load.";
            break;
        case DuplicateKeys::merged:
            d->note =
                "Forge merges the two copies: the state keeps the transitions of both, so "
                "deleting one loses its edges.";
            d->help = fmt::format(
                "write one entry with the targets of both copies, `\"{}\": [\"a\", \"b\"]`",
                shown(key));
            break;
    }
}

void WalkerCore::report_missing_fields(const Frame& frame, std::string_view name) {
    const NodeSpec& s = spec(frame.node);
    const Span span = Span::exact_range(frame.begin, frame.begin + 1);
    for (std::size_t i = 0; i < s.fields.size(); ++i) {
        const Field& field = s.fields[i];
        if (frame.has_field(static_cast<int>(i)) || field.presence == Presence::optional) continue;
        Diagnostic* d = report(field.when_missing, span, container_pointer(),
                               fmt::format("the {} has no `{}`", name, field.key));
        if (d != nullptr && !field.added_when_missing.empty()) {
            // After the last member, so that the new one joins its line.
            const std::string member =
                fmt::format("\"{}\": {}", field.key, field.added_when_missing);
            d->fix = fix::one_edit(
                Applicability::safe,
                Edit::insert(last_token_end_, frame.has_key ? ", " + member : member));
        }
        if (d != nullptr && !field.forge_when_missing.empty()) {
            d->note = std::string(field.forge_when_missing);
        }
        if (d == nullptr || field.presence != Presence::required) continue;
        const NodeSpec& value = spec(field.value);
        if (!value.default_json.empty()) {
            d->help = fmt::format("add `\"{}\": {}`", field.key, value.default_json);
        } else if (value.shape == Shape::map) {
            d->help = fmt::format("add `\"{}\": {{}}`", field.key);
        } else {
            d->help = fmt::format("add the `{}` key", field.key);
        }
    }
}

}  // namespace armlint::json
