// How the walker words and places diagnostics: JSON pointers, and the diagnostics every level of
// every kind shares (unknown, duplicate and missing keys).
#include <fmt/format.h>

#include <algorithm>
#include <vector>

#include "armlint/suggest.hpp"
#include "armlint/utf8.hpp"
#include "fix/make_fix.hpp"
#include "json/pointer.hpp"
#include "json/token_start.hpp"
#include "json/walker_core.hpp"

namespace armlint::json {

namespace {

enum class Kind : std::uint8_t { armature, state_machine, model };

Kind kind_of(const Grammar& grammar) {
    if (grammar.kind == "animation state machine") return Kind::state_machine;
    if (grammar.kind == "block model") return Kind::model;
    return Kind::armature;
}

}  // namespace

// What Forge does when the file of this kind is rejected at load.
std::string_view WalkerCore::rejected_at_load() const {
    switch (kind_of(grammar_)) {
        case Kind::state_machine:
            return "AnimationStateMachine.load logs it (\"Exception loading Animation State "
                   "Machine\") and returns the fallback machine: the block is not animated.";
        case Kind::model:
            return "Minecraft cannot read the model, and Forge draws the missing model instead.";
        case Kind::armature:
            break;
    }
    return "Forge logs it and the model loads with no animation.";
}

// The rule table words the syntax rules for an armature; an ASM or a model is told what holds
// for it.
void WalkerCore::word_for_kind(Diagnostic& d) const {
    const Kind kind = kind_of(grammar_);
    if (kind == Kind::armature) return;
    const bool machine = kind == Kind::state_machine;
    const std::string rejected(rejected_at_load());
    switch (d.rule) {
        case RuleId::not_json:
            d.note =
                "Gson throws JsonSyntaxException for real syntax errors and for anything "
                "after the top-level value: " +
                rejected;
            break;
        case RuleId::empty_document:
            d.help = machine ? "Write the state machine object (`parameters`, `clips`, `states`, "
                               "`transitions`, `start_state`), or delete the file."
                             : "Write the model object, or delete the file.";
            d.note = machine ? "Gson returns null: AnimationStateMachine.load throws "
                               "NullPointerException, which reaches the mod's code (nothing "
                               "catches it)."
                             : rejected;
            break;
        case RuleId::comment_after_value:
            d.note = R"(JsonIOException/JsonSyntaxException ("document not fully consumed"): )" +
                     rejected;
            break;
        case RuleId::top_level_not_object:
            d.help = machine ? R"(Wrap the content in `{"parameters": {...}, "clips": {...}, )"
                               R"("states": [...], "transitions": {...}, "start_state": "..."}`.)"
                             : R"(Write the model as one object: `{"parent": "...", ...}`.)";
            d.note = machine ? "An array or string is rejected at load: " + rejected +
                                   " A literal null: NullPointerException out of the load, to "
                                   "the mod's code."
                             : rejected;
            break;
        case RuleId::non_standard_literal:
            d.note = machine ? "Lenient Gson reads the literal as a double; in a time value "
                               "Forge's reader rejects it: " +
                                   rejected
                             : "Lenient Gson reads the literal as a double; a NaN or infinite "
                               "number breaks the model's geometry.";
            break;
        case RuleId::deep_nesting:
            d.note =
                "StackOverflowError while Gson builds the value, which is not an Exception: "
                "nothing in Forge catches it.";
            break;
        default:
            break;
    }
}

// The sink decides before anything is formatted, so diagnostics the policy turns off or the cap
// only counts cost no formatting.
DiagnosticBuilder WalkerCore::diag(RuleId rule, Span span) {
    DiagnosticBuilder d = sink_.diag(rule, span);
    if (d && rule_info(rule).kind == RuleKind::syntax) word_for_kind(*d);
    return d;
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
    DiagnosticBuilder d = diag(RuleId::unknown_key, span);
    if (!d) return;
    d.at(value_pointer()).says("unknown key `{}` in the {}", shown(key), s.label);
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
    DiagnosticBuilder d = diag(RuleId::duplicate_key, span);
    if (!d) return;
    d.at(value_pointer()).says("duplicate key `{}`", shown(key));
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

// What goes between the last member of `frame` and a member added after it: `,` and the line
// break and indentation of the last key when that key starts its own line, else `, `.
std::string WalkerCore::member_separator(const Frame& frame) const {
    auto byte_at = [this](std::size_t at, char& c) { return stream_.byte_at(at, c); };
    const std::size_t key_end = frame.key_end;
    const std::optional<std::size_t> key_begin =
        key_end > frame.begin ? string_token_start(key_end - 1, frame.begin, byte_at)
                              : std::nullopt;
    if (!key_begin) return ", ";
    std::size_t line_start = *key_begin;
    char c = 0;
    while (line_start > frame.begin && byte_at(line_start - 1, c) && (c == ' ' || c == '\t'))
        --line_start;
    if (line_start == frame.begin || !byte_at(line_start - 1, c) || c != '\n') return ", ";
    std::string out = ",";
    if (line_start >= 2 && byte_at(line_start - 2, c) && c == '\r') out += '\r';
    out += '\n';
    for (std::size_t i = line_start; i < *key_begin && byte_at(i, c); ++i)
        out += c;
    return out;
}

void WalkerCore::report_missing_fields(const Frame& frame, std::string_view name) {
    const NodeSpec& s = spec(frame.node);
    const Span span = Span::exact_range(frame.begin, frame.begin + 1);
    for (std::size_t i = 0; i < s.fields.size(); ++i) {
        const Field& field = s.fields[i];
        if (frame.has_field(static_cast<int>(i)) || field.presence == Presence::optional) continue;
        DiagnosticBuilder d = diag(field.when_missing, span);
        if (!d) continue;
        d.at(container_pointer()).says("the {} has no `{}`", name, field.key);
        if (!field.added_when_missing.empty()) {
            // After the last member: on a line of its own, indented like it, when the members
            // are one per line; else on the same line.
            const std::string member =
                fmt::format("\"{}\": {}", field.key, field.added_when_missing);
            const std::string before = frame.has_key ? member_separator(frame) : "";
            d->fix =
                fix::one_edit(Applicability::safe, Edit::insert(last_token_end_, before + member));
        }
        if (!field.forge_when_missing.empty()) {
            d->note = std::string(field.forge_when_missing);
        }
        if (field.presence != Presence::required) continue;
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
