// The structural half of the walker: frames, slots, value kinds and keys. What each grammar
// node means is in the *_checks.cpp files; pointers and diagnostics in walker_report.cpp.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "armlint/java_numbers.hpp"
#include "armlint/suggest.hpp"
#include "check/walker.hpp"

namespace armlint::detail {

namespace {
constexpr std::size_t kMaxForgeDepth = 1000;  // see rule S008 deep-nesting

bool is_asm_key(std::string_view key) {
    return std::find(kAsmRootKeys.begin(), kAsmRootKeys.end(), key) != kAsmRootKeys.end();
}
}  // namespace

Walker::Walker(ChunkedStream& stream, const CheckOptions& options)
    : stream_(stream), options_(options), sink_(options.rules, options.max_diagnostics) {
    frames_.reserve(16);
    keys_.reserve(256);
}

// ---- SAX events ---------------------------------------------------------------------------

bool Walker::Null() {
    begin_token();
    Span span = Span::scalar_token(stream_.Tell());
    if (auto slot = next_slot(JsonKind::null, span)) on_scalar(*slot, JsonKind::null, {}, 0, span);
    end_token();
    return true;
}

bool Walker::Bool(bool b) {
    begin_token();
    Span span = Span::scalar_token(stream_.Tell());
    if (auto slot = next_slot(JsonKind::boolean, span)) {
        on_scalar(*slot, JsonKind::boolean, b ? "true" : "false", 0, span);
    }
    end_token();
    return true;
}

bool Walker::number(double value, bool is_double) {
    begin_token();
    // The hot path: most of a big file is sample values. A finite number in `samples` needs
    // nothing but counting (and keeping, for `sample`); everything else takes the general path.
    if (!frames_.empty()) [[likely]] {
        Frame& frame = frames_.back();
        const float sample = java_double_to_float(value);
        if (frame.node == Node::samples && frame.mode == FrameMode::list && std::isfinite(sample))
            [[likely]] {
            ++frame.count;
            ++track_.sample_count;
            if (options_.build_armature) track_.samples.push_back(sample);
            end_token();
            return true;
        }
    }
    Span span = Span::scalar_token(stream_.Tell());
    auto slot = next_slot(JsonKind::number, span);
    // RapidJSON only hands out non-finite doubles for the bare NaN/Infinity literals.
    if (is_double && !std::isfinite(value)) {
        report(RuleId::non_standard_literal, span, value_pointer(),
               fmt::format("`{}` is not JSON", scalar_text_before(span.end)));
    }
    if (slot) on_scalar(*slot, JsonKind::number, {}, value, span);
    end_token();
    return true;
}

bool Walker::String(const char* str, unsigned length, bool) {
    begin_token(true);
    std::string_view text(str, length);
    Span span = Span::string_token(stream_.Tell());
    auto slot = next_slot(JsonKind::string, span, text);
    check_utf8(text, span.end);
    if (slot) on_scalar(*slot, JsonKind::string, text, 0, span);
    end_token();
    return true;
}

// RapidJSON's iterative parser calls the four bracket events before it consumes the bracket:
// Tell() is the bracket's own offset there.
bool Walker::StartObject() {
    begin_token();
    start_value(JsonKind::object);
    last_token_end_ = bracket_end();
    return true;
}

bool Walker::StartArray() {
    begin_token();
    start_value(JsonKind::array);
    last_token_end_ = bracket_end();
    return true;
}

bool Walker::Key(const char* str, unsigned length, bool) {
    begin_token(true);
    std::string_view key(str, length);
    if (!frames_.empty()) {
        Frame& frame = frames_.back();
        if (frame.mode == FrameMode::object) on_object_key(frame, key);
        if (frame.mode == FrameMode::map) on_map_key(frame, key, false);
    }
    check_utf8(key, stream_.Tell());
    end_token();
    return true;
}

bool Walker::EndObject(unsigned) {
    begin_token();
    check_trailing_comma(stream_.Tell());
    end_container();
    last_token_end_ = bracket_end();
    return true;
}

bool Walker::EndArray(unsigned) {
    begin_token();
    check_trailing_comma(stream_.Tell());
    end_container();
    last_token_end_ = bracket_end();
    return true;
}

// ---- slots ----------------------------------------------------------------------------------

// Advances the innermost container to its next value. Returns the grammar node of that value,
// Node::ignored for a value nobody reads (a container then gets a skip frame), or nullopt when
// the value was dealt with here.
std::optional<Node> Walker::next_slot(JsonKind kind, Span span, std::string_view text) {
    if (frames_.empty()) return Node::root;
    Frame& frame = frames_.back();
    switch (frame.mode) {
        case FrameMode::object:
        case FrameMode::map:
            return frame.child;
        case FrameMode::list:
            ++frame.count;
            return node_spec(frame.node).element;
        case FrameMode::pair_list:
            ++frame.count;
            if (kind == JsonKind::array) {
                push(frame.node, FrameMode::pair_entry, span.end - 1);
                return std::nullopt;
            }
            report(RuleId::wrong_kind, span, value_pointer(),
                   fmt::format("expected a [key, value] pair in the {}, found {}",
                               node_spec(frame.node).label, kind_name(kind)));
            return Node::ignored;
        case FrameMode::pair_entry:
            ++frame.count;
            return pair_slot(frame, kind, span, text);
        case FrameMode::skip:
            if (kind == JsonKind::object || kind == JsonKind::array) {
                ++frame.skip_depth;
                check_depth();
            }
            return std::nullopt;
    }
    return std::nullopt;
}

// The elements of one [key, value] pair of a map written as pairs.
std::optional<Node> Walker::pair_slot(Frame& frame, JsonKind kind, Span span,
                                      std::string_view text) {
    if (frame.count == 1) {
        // Gson reads the key with its String adapter, which also takes numbers and booleans.
        if (kind == JsonKind::string) {
            on_map_key(frame, text, true);
            return std::nullopt;
        }
        if (kind == JsonKind::number || kind == JsonKind::boolean) {
            on_map_key(frame, scalar_text_before(span.end), true);
            return std::nullopt;
        }
        report(RuleId::wrong_kind, span, value_pointer(),
               fmt::format("the key of a pair must be a string, found {}", kind_name(kind)));
        return Node::ignored;
    }
    if (frame.count == 2) return frame.child;
    report(RuleId::wrong_kind, span, value_pointer(),
           "a pair has exactly two elements, [key, value]; this is a third one");
    return Node::ignored;
}

// ---- containers -----------------------------------------------------------------------------

void Walker::start_value(JsonKind kind) {
    const std::size_t begin = stream_.Tell();
    auto slot = next_slot(kind, Span::exact_range(begin, begin + 1));
    if (slot) start_container(kind, *slot, begin);
}

void Walker::start_container(JsonKind kind, Node slot, std::size_t begin) {
    const NodeSpec& spec = node_spec(slot);
    Span span = Span::exact_range(begin, begin + 1);
    const bool is_object = kind == JsonKind::object;
    switch (spec.shape) {
        case Shape::object:
            if (!is_object) break;
            if (slot == Node::root) root_is_object_ = true, root_begin_ = begin;
            push(slot, FrameMode::object, begin);
            if (slot == Node::clip) start_clip();
            if (slot == Node::track) start_track();
            return;
        case Shape::map:
            map_context(slot).reset();
            if (is_object) {
                push(slot, FrameMode::map, begin);
            } else {
                report(
                    RuleId::pair_array_map, span, value_pointer(),
                    fmt::format("the {} is written as an array of [key, value] pairs", spec.label));
                push(slot, FrameMode::pair_list, begin);
            }
            start_map(slot);
            return;
        case Shape::list:
            if (is_object) break;
            push(slot, FrameMode::list, begin);
            start_list(slot);
            return;
        case Shape::any:
        case Shape::text:
            if (slot == Node::ignored || slot == Node::schema_ref) {
                push_skip(begin);
                return;
            }
            break;
        default:
            break;
    }
    wrong_kind(slot, kind, span);
    push_skip(begin);
}

void Walker::push(Node node, FrameMode mode, std::size_t begin) {
    Frame frame;
    frame.node = node;
    frame.mode = mode;
    frame.begin = begin;
    if (!frames_.empty()) {
        const Frame& parent = frames_.back();
        frame.key_base = parent.key_base + (parent.has_key ? parent.key_size : 0);
    }
    frames_.push_back(frame);
    check_depth();
}

void Walker::push_skip(std::size_t begin) {
    push(Node::ignored, FrameMode::skip, begin);
}

void Walker::check_depth() {
    if (nesting_reported_ || frames_.empty()) return;
    const std::size_t depth_below_root = frames_.size() - 1 + frames_.back().skip_depth;
    if (depth_below_root <= kMaxForgeDepth) return;
    // Only the maps under `joints` and `clips` are built as trees (recursively) by Gson 2.8.0;
    // unknown top-level keys are skipped without recursion.
    const Node top_field = frames_.front().child;
    if (frames_.front().mode != FrameMode::object ||
        (top_field != Node::joint_map && top_field != Node::clip_map)) {
        return;
    }
    nesting_reported_ = true;
    // Point at the value that holds the deep nesting, the same value the pointer names.
    const std::size_t begin = frames_.back().begin;
    report(RuleId::deep_nesting, Span::exact_range(begin, begin + 1), container_pointer(),
           fmt::format("values are nested more than {} levels deep under `{}`", kMaxForgeDepth,
                       top_field == Node::joint_map ? "joints" : "clips"));
}

void Walker::end_container() {
    if (frames_.empty()) return;
    Frame& frame = frames_.back();
    if (frame.mode == FrameMode::skip && frame.skip_depth > 0) {
        --frame.skip_depth;
        return;
    }
    close_member(frame);
    end_node(frame);
    frames_.pop_back();
    if (frames_.empty()) root_end_ = bracket_end();
}

// ---- keys -----------------------------------------------------------------------------------

void Walker::set_key(Frame& frame, std::string_view key) {
    keys_.resize(frame.key_base);
    keys_.append(key);
    frame.key_size = key.size();
    frame.has_key = true;
    frame.key_end = stream_.Tell();
}

void Walker::on_object_key(Frame& frame, std::string_view key) {
    close_member(frame);
    set_key(frame, key);
    ObjectContext& object = *object_context(frame.node);
    const NodeSpec& spec = node_spec(frame.node);
    const Field* field = find_field(frame.node, key);
    Span key_span = Span::string_token(frame.key_end);
    if (field == nullptr) {
        frame.child = Node::ignored;
        object.current = -1;
        frame.diag_mark = sink_.mark();
        if (frame.node == Node::root && is_asm_key(key)) ++asm_keys_;
        report_unknown_key(spec, key, key_span);
        return;
    }
    const int index = static_cast<int>(field - spec.fields.data());
    const std::uint32_t bit = 1u << index;
    if (object.present & bit) {
        report_duplicate_key(key, key_span, object.fields[index].key_end, false);
        // Forge discards earlier copies inside clips and variable clips before binding; at the
        // top level it binds every copy as it streams in (forge-behaviour.md).
        if (frame.node != Node::root) {
            discard_range(object.fields[index].diag_begin, object.fields[index].diag_end);
        }
    } else {
        object.fields[index].key_end = frame.key_end;
    }
    object.present |= bit;
    object.current = index;
    frame.diag_mark = sink_.mark();
    object.fields[index].diag_begin = object.fields[index].diag_end = frame.diag_mark;
    frame.child = field->value;
}

void Walker::on_map_key(Frame& frame, std::string_view key, bool pair_form) {
    close_member(frame);
    if (!pair_form) set_key(frame, key);
    const std::size_t key_end = stream_.Tell();
    MapContext& map = map_context(frame.node);
    auto [it, inserted] = map.keys.try_emplace(std::string(key));
    KeySeen& seen = it->second;
    if (inserted) {
        seen.key_end = key_end;
    } else if (pair_form) {
        report(RuleId::duplicate_pair_key, Span::string_token(key_end), value_pointer(),
               fmt::format("`{}` appears twice in the {} written as pairs", key,
                           node_spec(frame.node).label));
    } else {
        report_duplicate_key(key, Span::string_token(key_end), seen.key_end, true);
        discard_range(seen.diag_begin, seen.diag_end);
    }
    frame.diag_mark = sink_.mark();
    seen.diag_begin = seen.diag_end = frame.diag_mark;
    map.current = &seen;
    map.current_is_duplicate = !inserted;
    frame.child = node_spec(frame.node).element;
    switch (frame.node) {
        case Node::joint_map:
            on_joint_name(key, seen, !inserted);
            break;
        case Node::joint:
            on_element_index(key, seen, !inserted);
            break;
        case Node::clip_map:
            on_clip_name(key, seen, !inserted);
            break;
        case Node::joint_clip_map:
            on_joint_clip_name(key, seen, !inserted);
            break;
        case Node::event_map:
            on_event_time(key, seen, !inserted);
            break;
        default:
            break;
    }
}

// Called when the member after the current key is complete: remembers which diagnostics its
// value produced, so that a later duplicate key can discard them.
void Walker::close_member(Frame& frame) {
    if (frame.mode == FrameMode::object) {
        ObjectContext* object = object_context(frame.node);
        if (object && object->current >= 0) {
            object->fields[object->current].diag_end = sink_.mark();
        }
    } else if (frame.mode == FrameMode::map || frame.mode == FrameMode::pair_entry) {
        MapContext& map = map_context(frame.node);
        if (map.current) map.current->diag_end = sink_.mark();
    }
}

}  // namespace armlint::detail
