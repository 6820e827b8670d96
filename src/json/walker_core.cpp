// The structural half of the generic walker: frames, slots and keys. Values are in values.cpp,
// pointers and shared diagnostics in walker_report.cpp, the bytes between tokens in syntax.cpp.
#include "json/walker_core.hpp"

#include <fmt/format.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "armlint/utf8.hpp"

namespace armlint::json {

WalkerCore::WalkerCore(ChunkedStream& stream, const Grammar& grammar, DiagnosticSink& sink)
    : stream_(stream), grammar_(grammar), sink_(sink) {
    frames_.reserve(16);
    keys_.reserve(256);
}

// Advances the innermost container to its next value.
Slot WalkerCore::next_slot(JsonKind kind, Span span) {
    if (frames_.empty()) return {SlotKind::value, grammar_.root};
    Frame& frame = frames_.back();
    switch (frame.mode) {
        case FrameMode::object:
        case FrameMode::map:
            return {SlotKind::value, frame.child};
        case FrameMode::list:
            ++frame.count;
            return {SlotKind::value, spec(frame.node).element};
        case FrameMode::pair_list:
            ++frame.count;
            if (kind == JsonKind::array) {
                rewrite_pair_open(span.end - 1);
                push(frame.node, FrameMode::pair_entry, span.end - 1);
                return {SlotKind::none, 0};
            }
            pair_rewrite_impossible();
            if (auto d = diag(RuleId::wrong_kind, span))
                d.at(value_pointer())
                    .says("expected a [key, value] pair in the {}, found {}",
                          spec(frame.node).label, kind_name(kind));
            return {SlotKind::value, grammar_.ignored};
        case FrameMode::pair_entry:
            ++frame.count;
            if (frame.count == 1) {
                // Gson reads the key with its String adapter, which also takes numbers and
                // booleans.
                if (kind == JsonKind::string || kind == JsonKind::number ||
                    kind == JsonKind::boolean) {
                    return {SlotKind::pair_key, 0};
                }
                pair_rewrite_impossible();
                if (auto d = diag(RuleId::wrong_kind, span))
                    d.at(value_pointer())
                        .says("the key of a pair must be a string, found {}", kind_name(kind));
                return {SlotKind::value, grammar_.ignored};
            }
            if (frame.count == 2) {
                rewrite_pair_separator();
                return {SlotKind::value, frame.child};
            }
            pair_rewrite_impossible();
            if (auto d = diag(RuleId::wrong_kind, span))
                d.at(value_pointer())
                    .says("a pair has exactly two elements, [key, value]; this is a third one");
            return {SlotKind::value, grammar_.ignored};
        case FrameMode::tagged: {
            ++frame.count;
            const NodeSpec& s = spec(frame.node);
            if (frame.count == 1) return {SlotKind::value, s.element};  // the head
            if (frame.field < 0) return {SlotKind::value, grammar_.ignored};
            const TaggedForm& form = s.forms[static_cast<std::size_t>(frame.field)];
            const std::size_t argument = frame.count - 2;
            if (form.head_pattern != nullptr) return {SlotKind::value, form.each_argument};
            if (argument < form.arguments.size()) {
                return {SlotKind::value, form.arguments[argument]};
            }
            return {SlotKind::value, grammar_.ignored};  // one too many: the kind reports it
        }
        case FrameMode::skip:
            if (kind == JsonKind::object || kind == JsonKind::array) {
                ++frame.skip_depth;
                check_depth();
            }
            return {SlotKind::none, 0};
    }
    return {SlotKind::none, 0};
}

bool WalkerCore::open_container(JsonKind kind, NodeId slot, std::size_t begin) {
    const NodeSpec& s = spec(slot);
    const Span span = Span::exact_range(begin, begin + 1);
    const bool is_object = kind == JsonKind::object;
    switch (s.shape) {
        case Shape::object:
            if (!is_object) break;
            if (frames_.empty()) root_is_object_ = true, root_begin_ = begin;
            push(slot, FrameMode::object, begin);
            return true;
        case Shape::map:
            if (!is_object && !s.judged) break;  // JsonUtils takes no [key, value] pairs
            if (is_object) {
                push(slot, FrameMode::map, begin);
            } else {
                DiagnosticBuilder d = diag(RuleId::pair_array_map, span);
                if (d) {
                    d.at(value_pointer())
                        .says("the {} is written as an array of [key, value] pairs", s.label);
                }
                start_pair_rewrite(static_cast<bool>(d), begin);
                push(slot, FrameMode::pair_list, begin);
            }
            return true;
        case Shape::list:
            if (is_object) break;
            push(slot, FrameMode::list, begin);
            return true;
        case Shape::tagged:
            if (is_object) break;
            push(slot, FrameMode::tagged, begin);
            return true;
        case Shape::any:
            push(grammar_.ignored, FrameMode::skip, begin);
            return false;
        default:
            break;
    }
    wrong_kind(slot, kind, span);
    push(grammar_.ignored, FrameMode::skip, begin);
    return false;
}

namespace {
// std::nextafter(x, INFINITY) for a finite x, without the library call (a list is opened for
// every track).
double next_double_up(double x) {
    if (x == 0) return std::numeric_limits<double>::denorm_min();
    if (!std::isfinite(x)) return x;
    const auto bits = std::bit_cast<std::uint64_t>(x);
    return std::bit_cast<double>(x > 0 ? bits + 1 : bits - 1);
}
}  // namespace

void WalkerCore::push(NodeId node, FrameMode mode, std::size_t begin) {
    Frame frame;
    frame.node = node;
    frame.mode = mode;
    frame.begin = begin;
    if (!frames_.empty()) {
        const Frame& parent = frames_.back();
        frame.key_base = parent.key_base + (parent.has_key ? parent.key_size : 0);
        if (mode == FrameMode::pair_entry) frame.key_set = parent.key_set;
    }
    const NodeSpec& s = spec(node);
    if (mode == FrameMode::object) {
        frame.first_field_slot = static_cast<std::uint32_t>(field_slots_.size());
        field_slots_.resize(field_slots_.size() + s.fields.size());
    } else if (mode == FrameMode::map || mode == FrameMode::pair_list) {
        if (open_maps_ == key_sets_.size()) key_sets_.emplace_back();
        key_sets_[open_maps_].clear();
        frame.key_set = open_maps_++;
    } else if (mode == FrameMode::list) {
        // A list of numbers with a range and no length limit (samples), or any list of numbers
        // for a handler that reads none of them (a model's coordinates, when only checked).
        const NodeSpec& element = spec(s.element);
        const bool ranged = element.range && s.max_items == kUnbounded;
        if (element.shape == Shape::number && (ranged || (number_lists_unread_ && number_runs_))) {
            frame.fast_numbers = true;
            frame.fast_limit = s.max_items;
            frame.fast_lowest = -std::numeric_limits<double>::max();
            frame.fast_highest = std::numeric_limits<double>::max();
            if (element.range) {
                const NumberRange& r = *element.range;
                frame.fast_lowest = r.minimum_exclusive ? next_double_up(r.minimum) : r.minimum;
                frame.fast_highest = r.maximum_exclusive ? -next_double_up(-r.maximum) : r.maximum;
            }
        }
    }
    frames_.push_back(frame);
    check_depth();
}

void WalkerCore::check_depth() {
    if (nesting_reported_ || frames_.empty()) return;
    const std::size_t depth_below_root = frames_.size() - 1 + frames_.back().skip_depth;
    if (depth_below_root <= max_depth_) return;
    // Gson 2.8.0 builds some values as trees, recursively; values it streams past are fine.
    const Frame& root = frames_.front();
    if (root.mode != FrameMode::object || !spec(root.child).parsed_as_tree) return;
    nesting_reported_ = true;
    // Point at the value that holds the deep nesting, the same value the pointer names.
    const std::size_t begin = frames_.back().begin;
    if (auto d = diag(RuleId::deep_nesting, Span::exact_range(begin, begin + 1)))
        d.at(container_pointer())
            .says("values are nested more than {} levels deep under `{}`", max_depth_,
                  shown(std::string_view(keys_).substr(root.key_base, root.key_size)));
}

Frame* WalkerCore::closing_frame() {
    if (frames_.empty()) return nullptr;
    Frame& frame = frames_.back();
    if (frame.mode == FrameMode::skip) {
        if (frame.skip_depth > 0) {
            --frame.skip_depth;
            return nullptr;
        }
        return &frame;
    }
    close_member(frame);
    if (frame.mode == FrameMode::pair_entry && frame.count < 2) {
        pair_rewrite_impossible();
        if (auto d = diag(RuleId::wrong_kind, Span::exact_range(frame.begin, bracket_end())))
            d.at(container_pointer()).says("a pair needs two elements, [key, value]");
    }
    return &frame;
}

void WalkerCore::pop_frame() {
    const Frame& frame = frames_.back();
    if (frame.mode == FrameMode::pair_list || frame.mode == FrameMode::pair_entry) {
        rewrite_pair_close(frame, stream_.Tell());
    }
    if (frame.mode == FrameMode::object) field_slots_.resize(frame.first_field_slot);
    if (frame.mode == FrameMode::map || frame.mode == FrameMode::pair_list) --open_maps_;
    frames_.pop_back();
}

void WalkerCore::set_key(Frame& frame, std::string_view key) {
    keys_.resize(frame.key_base);
    keys_.append(key);
    frame.key_size = key.size();
    frame.has_key = true;
    frame.key_end = stream_.Tell();
}

const Field* WalkerCore::object_key(Frame& frame, std::string_view key, bool& duplicate) {
    close_member(frame, true);
    set_key(frame, key);
    duplicate = false;
    const NodeSpec& s = spec(frame.node);
    const Field* field = grammar_.find_field(frame.node, key);
    const Span key_span = Span::string_token(frame.key_end);
    if (field == nullptr) {
        frame.child = grammar_.ignored;
        frame.field = -1;
        if (!key.starts_with(kCommentKeyPrefix)) report_unknown_key(frame, key, key_span);
        return nullptr;
    }
    const int index = static_cast<int>(field - s.fields.data());
    KeyEntry& seen = field_slots_[frame.first_field_slot + static_cast<std::size_t>(index)];
    if (frame.has_field(index)) {
        duplicate = true;
        report_duplicate_key(s, key, key_span, seen);
        if (s.duplicates == DuplicateKeys::last_wins) discard(seen.diag_begin, seen.diag_end);
    } else {
        seen.key_end = frame.key_end;
    }
    seen.copy_key_end = frame.key_end;
    seen.follower_key_end = 0;
    frame.present |= 1u << index;
    frame.field = index;
    seen.diag_begin = seen.diag_end = sink_.mark();
    frame.child = field->value;
    return field;
}

KeyEntry& WalkerCore::map_key(Frame& frame, std::string_view key, bool pair_form, bool& duplicate) {
    close_member(frame, !pair_form);
    if (!pair_form) set_key(frame, key);
    const std::size_t key_end = stream_.Tell();
    const NodeSpec& s = spec(frame.node);
    KeySet& keys = key_sets_[frame.key_set];
    auto [index, inserted] = keys.insert(key);
    KeyEntry& seen = keys.entry(index);
    duplicate = !inserted;
    if (inserted) {
        seen.key_end = key_end;
    } else if (pair_form) {
        pair_rewrite_impossible();  // Gson fails on it: the object form would load
        if (auto d = diag(RuleId::duplicate_pair_key, Span::string_token(key_end)))
            d.at(value_pointer())
                .says("`{}` appears twice in the {} written as pairs", shown(key), s.label);
    } else {
        report_duplicate_key(s, key, Span::string_token(key_end), seen);
        if (s.duplicates == DuplicateKeys::last_wins) discard(seen.diag_begin, seen.diag_end);
    }
    seen.copy_key_end = pair_form ? 0 : key_end;
    seen.follower_key_end = 0;
    seen.diag_begin = seen.diag_end = sink_.mark();
    frame.entry = index;
    frame.entry_is_duplicate = duplicate;
    frame.child = s.element;
    return seen;
}

void WalkerCore::select_form(Frame& frame, const Scalar& head) {
    frame.field = head.kind == JsonKind::string ? grammar_.find_form(frame.node, head.text) : -1;
}

bool WalkerCore::key_matches(const Frame& frame, std::string_view key) const {
    const TextPattern* pattern = spec(frame.node).key_pattern;
    return pattern == nullptr || pattern->matches(key);
}

// Called when the member after the current key is complete: remembers which diagnostics its
// value produced, so that a later duplicate key can discard them.
// `by_key`: the next key closes it (the stream is at that key's end), not the closing bracket.
void WalkerCore::close_member(Frame& frame, bool by_key) {
    KeyEntry* entry = nullptr;
    if (frame.mode == FrameMode::object) {
        if (frame.field >= 0) {
            entry = &field_slots_[frame.first_field_slot + static_cast<std::size_t>(frame.field)];
        }
    } else if (frame.mode == FrameMode::map || frame.mode == FrameMode::pair_entry) {
        if (frame.entry != kNoEntry) entry = &key_sets_[frame.key_set].entry(frame.entry);
    }
    if (entry == nullptr) return;
    entry->diag_end = sink_.mark();
    if (by_key && frame.mode != FrameMode::pair_entry) entry->follower_key_end = stream_.Tell();
}

}  // namespace armlint::json
