// The generic streaming walker: RapidJSON's SAX handler for a file of any kind. WalkerCore does
// what every kind shares (frames, pointers, keys, kinds, nulls, bounds, syntax); the kind's
// Handler gets one call per event that means something in its grammar. The walker is a template
// over the handler so that these calls are direct (inlined) calls: the hot path of a 100 MB
// armature, a number in `samples`, costs a few instructions.
//
// A Handler derives from KindHandler (which has a do-nothing version of every hook) and is
// constructed with a WalkerCore& first, to report and to ask where the walker is.
#pragma once

#include <rapidjson/reader.h>

#include "armlint/java_numbers.hpp"
#include "json/plain_decimal.hpp"
#include "json/reader_flags.hpp"
#include "json/walker_core.hpp"

namespace armlint::json {

// A number whose value RapidJSON has already given, for KindHandler::list_number.
struct KnownNumber {
    double number;
    double value() const { return number; }
};

class KindHandler {
  public:
    explicit KindHandler(WalkerCore& walker) : walker_(walker) {}
    void open(Frame&) {}                  // a grammar container opened (it is on top)
    void close(const Frame&) {}           // it is about to close (still on top)
    void too_few(const Frame&) {}         // a list closes with fewer than min_items
    void too_many(const Frame&, Span) {}  // the element after max_items
    void field(Frame&, const Field&, bool /*duplicate*/) {}
    void unknown_field(Frame&, std::string_view /*key*/) {}
    // A key of a map; `key_ok`: it matches the node's key pattern.
    void map_key(Frame&, std::string_view, KeyEntry&, bool /*duplicate*/, bool /*key_ok*/) {}
    void scalar(NodeId, const Scalar&) {}
    // An in-range number of a number list (the fast path): `number.value()` is its double,
    // computed only if the handler asks (a KnownNumber or a PlainDecimal).
    template <typename Number>
    void list_number(Frame&, const Number& /*number*/) {}
    // Whether list_number needs each number's value. False: a run of plain decimals in a list
    // whose range holds any of them is only counted (list_numbers_counted).
    bool keeps_list_numbers() const { return true; }
    // Whether scalar() must see the numbers of every list of numbers. False lets them all take
    // the fast path: they are then only counted, and checked for their kind and range.
    bool reads_number_lists() const { return true; }
    void list_numbers_counted(Frame&, std::uint32_t /*count*/) {}
    bool null_value(NodeId, Span) { return false; }  // true: reported; false: the generic K104
    void end_document() {}                           // the whole file was read as JSON
    // How a missing-key message names this object ("clip `open`"); empty: its label.
    std::string name_of(const Frame&) { return {}; }

  protected:
    WalkerCore& walker_;
};

template <typename Handler>
class Walker : public WalkerCore {
  public:
    template <typename... Args>
    Walker(ChunkedStream& stream, const Grammar& grammar, DiagnosticSink& sink, Args&&... args)
        : WalkerCore(stream, grammar, sink), handler_(*this, std::forward<Args>(args)...) {
        set_number_lists_unread(!handler_.reads_number_lists());
    }

    Handler& handler() { return handler_; }

    // Reads the whole stream; afterwards syntax_ok() says whether it was all JSON.
    void run(ChunkedStream& stream) {
        rapidjson::Reader reader;
        const rapidjson::ParseResult parsed = reader.Parse<kReaderFlags>(stream, *this);
        if (finish(!parsed.IsError(), static_cast<int>(parsed.Code()), parsed.Offset())) {
            handler_.end_document();
        }
    }

    // ---- RapidJSON SAX handler interface ----------------------------------------------------
    bool Null() {
        begin_token();
        const Span span = Span::scalar_token(offset());
        const Slot slot = next_slot(JsonKind::null, span);
        check_too_many(span);
        if (slot.kind == SlotKind::value && !handler_.null_value(slot.node, span)) {
            null_value(slot.node, span);
        }
        end_token();
        return true;
    }
    bool Bool(bool b) {
        begin_token();
        const Span span = Span::scalar_token(offset());
        take_scalar(JsonKind::boolean, b ? "true" : "false", 0, span);
        end_token();
        return true;
    }
    // RapidJSON converts each number itself (kReaderFlags). An integer's value is exact, and so
    // is a short decimal's of moderate size (rounded_once); any other literal is converted again
    // from its bytes, as Gson does (gson_number_value), so every value is Gson's, to the bit.
    bool Uint(unsigned u) { return integer(static_cast<double>(u)); }
    bool Uint64(std::uint64_t u) { return integer(static_cast<double>(u)); }
    bool Int64(std::int64_t i) { return integer(static_cast<double>(i)); }
    // Gson reads an integer that fits in a long as that long: `-0` is +0.0 there too.
    bool Int(int i) { return integer(static_cast<double>(i)); }
    bool Double(double d) {
        if (const LenientToken* token = lenient_token()) [[unlikely]] {
            return lenient_number(*token);
        }
        if (rounded_once(d)) [[likely]] {
            if (fast_number(d)) [[likely]] {
                return true;
            }
            return number_slow(d, number_literal(), Span::scalar_token(offset()));
        }
        const std::string_view text = number_literal();
        const double value = gson_number_value(text);
        if (fast_number(value)) return true;
        return number_slow(value, text, Span::scalar_token(offset()));
    }
    // Only with kParseNumbersAsStringsFlag, which kReaderFlags leaves out.
    bool RawNumber(const char*, unsigned, bool) { return false; }
    bool String(const char* str, unsigned length, bool) {
        std::string_view text(str, length);
        if (const LenientToken* token = lenient_token()) [[unlikely]] {
            text = token->text;
        }
        return string_value(text);
    }
    bool string_value(std::string_view text) {
        begin_token(true);
        const Span span = Span::string_token(offset());
        take_scalar(JsonKind::string, text, 0, span);
        check_utf8(text, span.end);
        end_token();
        return true;
    }
    // RapidJSON's iterative parser calls the bracket events before it consumes the bracket:
    // offset() is the bracket's own offset there.
    bool StartObject() { return start(JsonKind::object); }
    bool StartArray() { return start(JsonKind::array); }
    bool EndObject(unsigned) { return end(); }
    bool EndArray(unsigned) { return end(); }
    bool Key(const char* str, unsigned length, bool) {
        std::string_view key(str, length);
        if (const LenientToken* token = lenient_token()) [[unlikely]] {
            key = token->text;
        }
        begin_token(true);
        if (!frames().empty()) {
            Frame& frame = top();
            if (frame.mode == FrameMode::object) {
                bool duplicate = false;
                if (const Field* field = object_key(frame, key, duplicate)) {
                    handler_.field(frame, *field, duplicate);
                } else {
                    handler_.unknown_field(frame, key);
                }
            } else if (frame.mode == FrameMode::map) {
                take_map_key(frame, key, false);
            }
        }
        check_utf8(key, offset());
        end_token();
        return true;
    }

  private:
    // An integer literal: its text is needed only off the fast path.
    [[gnu::noinline]] bool integer(double value) {
        if (const LenientToken* token = lenient_token()) [[unlikely]] {
            return lenient_number(*token);
        }
        if (fast_number(value)) [[likely]] {
            return true;
        }
        return number_slow(value, number_literal(), Span::scalar_token(offset()));
    }

    // A token the lenient reading patched: a one-byte unquoted string, or a number too big for
    // RapidJSON (Gson: Infinity). Its span is exact: such a number may be longer than the
    // locator looks back.
    [[gnu::noinline]] bool lenient_number(const LenientToken& token) {
        if (token.is_string) return string_value(token.text);
        return number_slow(gson_number_value(token.text), token.text,
                           Span::exact_range(token.begin, token.end));
    }

    // The hot path of a big file: an in-range number in `samples`.
    bool fast_number(double value) {
        if (frames().empty() || slashes_pending()) [[unlikely]] {
            return false;
        }
        Frame& frame = top();
        if (!frame.fast_numbers || frame.count >= frame.fast_limit ||
            !(value >= frame.fast_lowest && value <= frame.fast_highest)) {
            return false;
        }
        ++frame.count;
        handler_.list_number(frame, KnownNumber{value});
        end_token();
        if (frame.fast_runs() && runs_allowed()) number_run(frame);
        return true;
    }

    // The rest of the list after a number on the fast path, read in place: `, <plain decimal>`
    // again and again, while each is in the list's range and ends inside the stream's chunk.
    // The stream is left just after the last number taken, where RapidJSON expects a comma or
    // the `]`, and reads on from there. No '/' is pending (runs_allowed), so there is no
    // comment in the chunk and none is skipped.
    void number_run(Frame& frame) {
        if (only_counted(frame)) {
            number_run<false>(frame);
        } else {
            number_run<true>(frame);
        }
    }
    // A number list read in place at its StartArray, which RapidJSON calls before it consumes
    // the `[` with one Take(): each plain decimal followed by a comma or the `]` is taken, and
    // the stream is left one byte before where RapidJSON is to read on (the first element not
    // taken, or the `]`), so that its Take() lands there. RapidJSON then sees that element as
    // the list's first, or an empty list; the walker has counted what it took.
    void first_numbers(Frame& frame) {
        if (only_counted(frame)) {
            first_numbers<false>(frame);
        } else {
            first_numbers<true>(frame);
        }
    }
    template <bool kValues>
    void first_numbers(Frame& frame) {
        ChunkedStream& in = stream();
        const char* const last = in.window_last();
        const char* next = skip_json_space(in.cursor() + 1, last);  // where RapidJSON reads on
        const char* taken_end = nullptr;
        std::uint32_t count = 0;
        for (;;) {
            PlainDecimal number;
            const char* const end = plain_decimal<kValues>(next, last, number);
            if (end == nullptr) break;
            if constexpr (kValues) {
                if (!in_range(frame, number)) break;
            }
            const char* const after = skip_json_space(end, last);
            if (after > last || (*after != ',' && *after != ']')) break;
            if constexpr (kValues) handler_.list_number(frame, number);
            ++count;
            taken_end = end;
            if (*after == ']') {
                next = after;
                break;
            }
            next = skip_json_space(after + 1, last);
        }
        if (count == 0) return;
        if constexpr (!kValues) handler_.list_numbers_counted(frame, count);
        frame.count += count;
        set_last_token_end(offset() + static_cast<std::size_t>(taken_end - in.cursor()));
        in.skip_to(next - 1);
    }
    // Whether a run in this list needs no number's value: the handler keeps none, and the range
    // is as wide as any plain decimal (a float's, for samples).
    bool only_counted(const Frame& frame) const {
        return !handler_.keeps_list_numbers() && frame.fast_lowest <= -PlainDecimal::kBound &&
               frame.fast_highest >= PlainDecimal::kBound;
    }
    static bool in_range(const Frame& frame, const PlainDecimal& number) {
        const double value = number.value();
        return value >= frame.fast_lowest && value <= frame.fast_highest;
    }

    template <bool kValues>
    void number_run(Frame& frame) {
        ChunkedStream& in = stream();
        const char* const last = in.window_last();
        const char* taken = in.cursor();
        std::uint32_t count = 0;
        for (;;) {
            const char* p = skip_json_space(taken, last);
            if (p > last || *p != ',') break;
            p = skip_json_space(p + 1, last);
            PlainDecimal number;
            const char* const end = plain_decimal<kValues>(p, last, number);
            if (end == nullptr) break;
            if constexpr (kValues) {
                if (!in_range(frame, number)) break;
                handler_.list_number(frame, number);
            }
            ++count;
            taken = end;
        }
        if (count != 0) {
            if constexpr (!kValues) handler_.list_numbers_counted(frame, count);
            frame.count += count;
            in.skip_to(taken);
            end_token();
        }
    }

    [[gnu::noinline]] bool number_slow(double value, std::string_view text, Span span) {
        begin_token();
        if (is_non_finite_literal(text)) {
            const Slot slot = next_slot(JsonKind::number, span);
            check_too_many(span);
            report_non_standard_literal(text, span);
            if (slot.kind == SlotKind::value) {
                deliver(slot.node, JsonKind::number, text, value, span);
            }
        } else {
            take_scalar(JsonKind::number, text, value, span);
        }
        end_token();
        return true;
    }

    // NaN, Infinity or -Infinity: JSON has no such numbers; Gson's lenient reader takes them.
    static bool is_non_finite_literal(std::string_view text) {
        const std::string_view body = text.substr(text.starts_with('-') ? 1 : 0);
        return body.starts_with('N') || body.starts_with('I');
    }

    void take_scalar(JsonKind kind, std::string_view text, double value, Span span) {
        const Slot slot = next_slot(kind, span);
        check_too_many(span);
        if (slot.kind == SlotKind::pair_key) {
            rewrite_pair_key(kind, text, span);
            take_map_key(top(), text, true);
        } else if (slot.kind == SlotKind::value) {
            deliver(slot.node, kind, text, value, span);
        }
    }

    void deliver(NodeId slot, JsonKind kind, std::string_view text, double value, Span span) {
        if (spec(slot).single_as_list) slot = spec(slot).element;
        Scalar s;
        s.kind = kind;
        s.text = text;
        s.number = value;
        s.span = span;
        const bool ok = classify(slot, s);
        Frame* tagged = frames().empty() ? nullptr : &top();
        if (tagged != nullptr && tagged->mode == FrameMode::tagged && tagged->count == 1) {
            select_form(*tagged, s);
        }
        if (ok) handler_.scalar(slot, s);
    }

    void take_map_key(Frame& frame, std::string_view key, bool pair_form) {
        bool duplicate = false;
        KeyEntry& entry = map_key(frame, key, pair_form, duplicate);
        handler_.map_key(frame, key, entry, duplicate, key_matches(frame, key));
    }

    bool start(JsonKind kind) {
        begin_token();
        const std::size_t begin = offset();
        const Slot slot = next_slot(kind, Span::exact_range(begin, begin + 1));
        check_too_many(Span::exact_range(begin, begin + 1));
        bool opened = false;
        if (slot.kind == SlotKind::value) {
            opened = open_container(kind, slot.node, begin);
            if (opened) handler_.open(top());
        } else if (slot.kind == SlotKind::pair_key) {
            // An object or array as a pair's key: Gson's String adapter rejects it.
            wrong_kind(grammar().ignored, kind, Span::exact_range(begin, begin + 1));
            open_container(kind, grammar().ignored, begin);
        }
        after_bracket();
        if (opened && top().fast_runs() && runs_allowed()) first_numbers(top());
        return true;
    }

    // The element after a list's max_items, once, when it arrives (the list is on top).
    void check_too_many(Span span) {
        if (frames().empty()) return;
        Frame& list = top();
        if (list.mode == FrameMode::list && list.count == spec(list.node).max_items + 1 &&
            spec(list.node).max_items != kUnbounded) {
            handler_.too_many(list, span);
        }
    }

    bool end() {
        begin_token();
        check_trailing_comma(offset());
        if (Frame* frame = closing_frame()) {
            if (frame->mode != FrameMode::skip) {
                const NodeSpec& node = spec(frame->node);
                if (frame->mode == FrameMode::object) {
                    std::string name = handler_.name_of(*frame);
                    report_missing_fields(*frame, name.empty() ? node.label : name);
                }
                if (frame->mode == FrameMode::list && frame->count < node.min_items) {
                    handler_.too_few(*frame);
                }
                if (frame->mode != FrameMode::pair_entry) handler_.close(*frame);
            }
            pop_frame();
        }
        after_bracket();
        return true;
    }

    Handler handler_;
};

}  // namespace armlint::json
