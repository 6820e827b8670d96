// How the walker words and places its diagnostics: JSON pointers, the per-file cap, discarded
// duplicates, and the diagnostics shared by every level (unknown, duplicate and missing keys).
#include <fmt/format.h>

#include <algorithm>
#include <vector>

#include "armlint/suggest.hpp"
#include "armlint/utf8.hpp"
#include "check/token_start.hpp"
#include "check/walker.hpp"

namespace armlint::detail {

void append_pointer_token(std::string& out, std::string_view token) {
    out.push_back('/');
    // Gson decodes invalid UTF-8 as U+FFFD; the pointer names the key Forge sees.
    for (char c : valid_utf8(token)) {
        if (c == '~') {
            out += "~0";
        } else if (c == '/') {
            out += "~1";
        } else {
            out.push_back(c);
        }
    }
}

Diagnostic Walker::make_diagnostic(RuleId rule, Span span, std::string pointer,
                                   std::string message) const {
    const Rule& info = rule_info(rule);
    Diagnostic d;
    d.rule = rule;
    d.severity = info.severity;
    d.span = span;
    d.pointer = std::move(pointer);
    d.message = std::move(message);
    d.help = std::string(info.fix);
    d.note = std::string(info.forge);
    return d;
}

Diagnostic* Walker::push_diagnostic(Diagnostic&& diagnostic) {
    return sink_.add(std::move(diagnostic));
}

// The sink decides before the message is formatted, so diagnostics the policy turns off or the
// cap only counts cost no formatting.
Diagnostic* Walker::report(RuleId rule, Span span, std::string pointer, std::string message) {
    if (!sink_.admit(rule)) return nullptr;
    return sink_.keep(make_diagnostic(rule, span, std::move(pointer), std::move(message)));
}

CheckResult Walker::take_result() {
    auto diags = sink_.take_diagnostics(result_.tally);
    // Deferred checks (end of clip, end of file) report late: restore file order.
    auto offset = [](const Diagnostic& d) {
        return d.span.start == SpanStart::exact ? d.span.begin : d.span.end;
    };
    std::stable_sort(diags.begin(), diags.end(), [&](const Diagnostic& a, const Diagnostic& b) {
        return offset(a) < offset(b);
    });
    result_.diagnostics = std::move(diags);
    result_.syntax_ok = syntax_ok_;
    if (options_.build_armature && syntax_ok_) result_.armature = std::move(model_);
    return std::move(result_);
}

std::string Walker::pointer_upto(std::size_t frame_count, bool include_last_key) const {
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
                if (f.count > 0) out += fmt::format("/{}", f.count - 1);
                break;
            case FrameMode::skip:
                return out;
        }
    }
    return out;
}

std::string Walker::value_pointer() const {
    return pointer_upto(frames_.size(), true);
}

std::string Walker::container_pointer() const {
    return pointer_upto(frames_.size(), false);
}

void Walker::discard_range(DiagnosticSink::Mark begin, DiagnosticSink::Mark end) {
    sink_.discard_values(begin, end);
}

// The text of the number or literal that ends at `end`, read back from the stream's chunks.
std::string Walker::scalar_text_before(std::size_t end) const {
    auto byte_at = [this](std::size_t at, char& c) { return stream_.byte_at(at, c); };
    const std::size_t begin = scalar_token_start(end, end > 64 ? end - 64 : 0, byte_at);
    std::string text;
    char c;
    for (std::size_t i = begin; i < end && stream_.byte_at(i, c); ++i)
        text.push_back(c);
    return text;
}

MapContext& Walker::map_context(Node node) {
    switch (node) {
        case Node::joint_map:
            return maps_[0];
        case Node::joint:
            return maps_[1];
        case Node::clip_map:
            return maps_[2];
        case Node::joint_clip_map:
            return maps_[3];
        default:
            return maps_[4];
    }
}

ObjectContext* Walker::object_context(Node node) {
    switch (node) {
        case Node::root:
            return &root_.object;
        case Node::clip:
            return &clip_.object;
        case Node::track:
            return &track_.object;
        default:
            return nullptr;
    }
}

void Walker::report_unknown_key(const NodeSpec& spec, std::string_view key, Span span) {
    std::vector<std::string_view> known;
    for (const Field& f : spec.fields)
        known.push_back(f.key);
    Diagnostic* d = report(RuleId::unknown_key, span, value_pointer(),
                           fmt::format("unknown key `{}` in the {}", key, spec.label));
    if (d == nullptr) return;
    d->help = did_you_mean(key, known, fmt::format("delete it; the {} keys are ", spec.label));
}

void Walker::report_duplicate_key(std::string_view key, Span span, std::size_t first_key_end,
                                  bool in_map) {
    Diagnostic* d = report(RuleId::duplicate_key, span, value_pointer(),
                           fmt::format("duplicate key `{}`", key));
    if (d == nullptr) return;
    d->related.push_back({Span::string_token(first_key_end), "first defined here", {}});
    d->note = in_map ? "Forge keeps the last value, at the position of the first key."
                     : "Forge keeps the last value; the earlier one is never used.";
    if (frames_.size() == 1) {
        d->note =
            "Forge binds both copies in order and keeps the last; an invalid first copy "
            "still fails the load.";
    }
}

void Walker::report_missing_fields(const Frame& frame, const ObjectContext& object) {
    const NodeSpec& spec = node_spec(frame.node);
    Span span = Span::exact_range(frame.begin, frame.begin + 1);
    for (std::size_t i = 0; i < spec.fields.size(); ++i) {
        const Field& field = spec.fields[i];
        if ((object.present & (1u << i)) || field.presence == Presence::optional) continue;
        const bool required = field.presence == Presence::required;
        std::string what(spec.label);
        if (frame.node == Node::clip) what = fmt::format("clip `{}`", clip_.name);
        Diagnostic* d =
            report(required ? RuleId::missing_key : RuleId::missing_loop, span, container_pointer(),
                   fmt::format("the {} has no `{}`", what, field.key));
        if (d == nullptr || !required) continue;
        const Shape shape = node_spec(field.value).shape;
        d->help = shape == Shape::map ? fmt::format("add `\"{}\": {{}}`", field.key)
                                      : fmt::format("add the `{}` key", field.key);
        if (field.key == "type") d->help = "add `\"type\": \"uniform\"`";
    }
}

}  // namespace armlint::detail
