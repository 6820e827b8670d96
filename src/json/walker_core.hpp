// The kind-independent half of the generic walker: frames, slots, keys, value kinds, nulls,
// bounds, pointers and the syntax between tokens, driven by a Grammar. What the nodes of a kind
// mean is its handler's business (json/walker.hpp); everything here is written once for every
// file kind.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "armlint/grammar.hpp"
#include "armlint/sink.hpp"
#include "armlint/utf8.hpp"
#include "json/chunked_stream.hpp"
#include "json/frame.hpp"
#include "json/key_set.hpp"
#include "json/lenient.hpp"
#include "json/token_start.hpp"

namespace armlint::json {

// A value in a leaf slot, after the checks every kind shares. Filled in place (its text may
// point into its own storage).
struct Scalar {
    JsonKind kind = JsonKind::null;
    std::string_view text;   // a string's content, or a number's literal text where read as text
    double number = 0;       // a number, or a numeric string read with Double.parseDouble
    bool quoted = false;     // a number written as a string (K108 already reported)
    bool in_range = true;    // number: inside the node's range
    int value_index = -1;    // enumeration: the index in the node's values, -1 if none
    bool pattern_ok = true;  // text: matches the node's pattern
    Span span;
    std::string storage;  // backs `text` when it is not in the stream
};

// Where the walker is when a token arrives: the grammar node of the value, or nothing to do.
enum class SlotKind : std::uint8_t {
    value,     // a value of node `node`
    none,      // the walker dealt with it (a skipped value, a pair opened)
    pair_key,  // the key of a [key, value] pair
};
struct Slot {
    SlotKind kind;
    NodeId node;
};

class WalkerCore {
  public:
    WalkerCore(ChunkedStream& stream, const Grammar& grammar, DiagnosticSink& sink);

    // ---- what kind handlers use -----------------------------------------------------------
    const Grammar& grammar() const { return grammar_; }
    const NodeSpec& spec(NodeId node) const { return grammar_.node(node); }
    // The sink's decision on a diagnostic (DiagnosticSink::diag), worded for the kind of file
    // when it is a syntax rule: fill in its pointer and message only when it is kept.
    DiagnosticBuilder diag(RuleId rule, Span span);
    DiagnosticSink& sink() { return sink_; }
    void discard(DiagnosticSink::Mark from, DiagnosticSink::Mark to) {
        sink_.discard_values(from, to);
    }

    std::string value_pointer() const;      // the value at the current slot
    std::string container_pointer() const;  // the innermost open container
    std::string pointer_upto(std::size_t frame_count, bool include_last_key) const;

    std::size_t offset() const { return stream_.Tell(); }
    // One past the bracket of the current StartObject/StartArray/EndObject/EndArray event.
    std::size_t bracket_end() const { return stream_.Tell() + 1; }
    const std::vector<Frame>& frames() const { return frames_; }
    Frame& top() { return frames_.back(); }
    const Frame* parent_of_top() const {
        return frames_.size() >= 2 ? &frames_[frames_.size() - 2] : nullptr;
    }
    KeyEntry& entry_of(const Frame& map_frame) {
        return key_sets_[map_frame.key_set].entry(map_frame.entry);
    }
    KeySet& key_set_of(const Frame& map_frame) { return key_sets_[map_frame.key_set]; }
    bool syntax_ok() const { return syntax_ok_; }
    // False when RapidJSON stopped with bytes left: the rest of the file is not checked.
    bool read_to_end() const { return read_to_end_; }
    // The deepest nesting below the root that rule S008 accepts (--max-depth).
    void set_max_depth(std::size_t depth) { max_depth_ = depth; }
    // Whether number lists are read in place (CheckOptions::number_runs).
    void set_number_runs(bool on) { number_runs_ = on; }
    // Every list of numbers (a model's `from`, `to`, `uv`) takes the fast path: for a handler
    // that reads none of their numbers (not in the tests' reference reading, number_runs off).
    void set_number_lists_unread(bool on) { number_lists_unread_ = on; }
    std::size_t root_begin() const { return root_begin_; }
    // The file is read through the patches of this lenient reading (json/lenient.hpp): the
    // walker reports its forms and takes the texts of its tokens.
    void set_lenient(const LenientReading* reading) { lenient_ = reading; }
    bool root_is_object() const { return root_is_object_; }

  protected:
    // ---- structure, for Walker<Handler> (walker_core.cpp) ----------------------------------
    void begin_token(bool is_string = false) {
        if (lenient_ != nullptr) [[unlikely]] {
            report_lenient_forms(stream_.Tell());
        }
        if (stream_.has_pending_slashes()) scan_comments(stream_.Tell(), is_string);
    }
    // The token of the lenient reading that ends where the current event's token ends.
    const LenientToken* lenient_token() {
        if (lenient_ == nullptr) [[likely]] {
            return nullptr;
        }
        return lenient_token_at(stream_.Tell());
    }
    void end_token() { last_token_end_ = stream_.Tell(); }
    void set_last_token_end(std::size_t end) { last_token_end_ = end; }
    // Whether a run of numbers may be read in place here: not in a lenient reading (its patched
    // tokens are found by offset), nor with a '/' pending (a comment may be in the chunk).
    bool runs_allowed() const {
        return number_runs_ && lenient_ == nullptr && !stream_.has_pending_slashes();
    }
    ChunkedStream& stream() { return stream_; }
    // The literal of the number RapidJSON has just read, found back from where it ended as the
    // locator finds a token (json/token_start.hpp), never before the last token's end: in the
    // stream's chunk, or copied out of the chunks and the source.
    std::string_view number_literal() {
        const std::size_t end = stream_.Tell();
        const std::size_t begin =
            scalar_token_start(end, last_token_end_,
                               [this](std::size_t at, char& c) { return stream_.byte_at(at, c); });
        if (const char* bytes = stream_.bytes_in_active(begin, end)) return {bytes, end - begin};
        number_bytes_.clear();
        char c = 0;
        for (std::size_t at = begin; at < end && stream_.byte_at(at, c); ++at)
            number_bytes_ += c;
        return number_bytes_;
    }
    // Whether RapidJSON's value of the decimal it has just read is the correctly rounded one,
    // Gson's Double.parseDouble. RapidJSON computes s * 10^p (or s / 10^-p) from the literal's
    // digits s and its power of ten p, and rounds that once when s < 2^53 and |p| <= 22, where
    // both are exact doubles. A decimal literal of at most 16 bytes has a point or an exponent,
    // so at most 15 digits: s < 10^15. Then |p| > 22 would make its size at least 10^23 or
    // below 10^15 * 10^-23 = 10^-8: a value between those (or zero) had |p| <= 22.
    bool rounded_once(double value) const {
        const double size = value < 0 ? -value : value;
        return stream_.Tell() - last_token_end_ <= 16 &&
               (size == 0 || (size >= 1e-8 && size < 1e23));
    }
    bool slashes_pending() const { return stream_.has_pending_slashes(); }
    void after_bracket() { last_token_end_ = bracket_end(); }
    Slot next_slot(JsonKind kind, Span span);
    // Opens the container of a value at `slot`; false when it is skipped (unread or wrong kind).
    bool open_container(JsonKind kind, NodeId slot, std::size_t begin);
    // The frame an EndObject/EndArray closes, or nullptr when it only closes a skipped value.
    Frame* closing_frame();
    void pop_frame();
    void report_missing_fields(const Frame& frame, std::string_view name);
    // A key of a fixed object: its field (nullptr when unknown) and whether it is a duplicate.
    const Field* object_key(Frame& frame, std::string_view key, bool& duplicate);
    // A key of a map (or of a pair): its entry in the map's key set and whether it is new.
    KeyEntry& map_key(Frame& frame, std::string_view key, bool pair_form, bool& duplicate);
    bool key_matches(const Frame& frame, std::string_view key) const;
    // The first element of a tagged array arrived: the form it picks (frame.field, -1: none).
    void select_form(Frame& frame, const Scalar& head);
    // The checks every kind shares for a value in a leaf slot; false when nothing is left to do.
    bool classify(NodeId slot, Scalar& scalar);
    void null_value(NodeId slot, Span span);
    void wrong_kind(NodeId slot, JsonKind kind, Span span);
    void report_non_standard_literal(std::string_view literal, Span span);
    // After the parse (syntax.cpp): BOM, RapidJSON's error, trailing bytes. True when the whole
    // document was read as JSON.
    bool finish(bool parse_ok, int error_code, std::size_t error_offset);
    void check_trailing_comma(std::size_t close_offset);
    // A string's bytes: reported (K-rule invalid-utf8) unless they are UTF-8. ASCII, which
    // keys and enumeration values nearly always are, is seen here, without a call.
    void check_utf8(std::string_view text, std::size_t end) {
        if (!is_ascii(text)) [[unlikely]]
            check_non_ascii(text, end);
    }
    void check_non_ascii(std::string_view text, std::size_t end);
    // A pair's key, for the K106 fix (pair_rewrite.cpp).
    void rewrite_pair_key(JsonKind kind, std::string_view text, Span span);

  private:
    void push(NodeId node, FrameMode mode, std::size_t begin);
    void check_depth();
    void set_key(Frame& frame, std::string_view key);
    void close_member(Frame& frame, bool by_key = false);
    std::optional<double> float_from_string(std::string_view text, Span span);
    void report_unknown_key(const Frame& frame, std::string_view key, Span span);
    void report_duplicate_key(const NodeSpec& spec, std::string_view key, Span span,
                              const KeyEntry& earlier);
    // syntax.cpp
    void scan_comments(std::size_t token_end, bool is_string);
    std::size_t find_string_begin(std::size_t string_end) const;
    std::optional<Span> comment_run(std::size_t slash) const;
    Edit trailing_comment_deletion(std::size_t slash) const;
    void report_parse_error(int error_code, std::size_t offset);
    bool report_huge_number(Span span);
    void stop_reading(Diagnostic& d);
    // walker_report.cpp: the syntax rules' words for the kind of file being read.
    std::string_view rejected_at_load() const;
    void word_for_kind(Diagnostic& d) const;
    std::string null_element_note() const;
    std::string member_separator(const Frame& frame) const;
    // lenient reading (syntax.cpp)
    void report_lenient_forms(std::size_t upto);
    const LenientToken* lenient_token_at(std::size_t end);
    bool is_hash_comment(std::size_t slash) const;

    // pair_rewrite.cpp: the object form of each open map written as pairs, built as its pairs
    // arrive and attached to its K106 diagnostic when it closes.
    struct PairRewrite {
        std::size_t diagnostic = SIZE_MAX;  // its place in the sink, when kept
        std::vector<Edit> edits;
        bool possible = true;
    };
    // `kept`: the K106 diagnostic of the map is the last one the sink kept.
    void start_pair_rewrite(bool kept, std::size_t open_bracket);
    void rewrite_pair_open(std::size_t open_bracket);
    void rewrite_pair_separator();
    void rewrite_pair_close(const Frame& frame, std::size_t close_bracket);
    void pair_rewrite_impossible() {
        if (!pair_rewrites_.empty()) pair_rewrites_.back().possible = false;
    }
    std::vector<PairRewrite> pair_rewrites_;

    ChunkedStream& stream_;
    const Grammar& grammar_;
    DiagnosticSink& sink_;
    std::vector<Frame> frames_;
    std::string keys_;                   // the current key of every open object, back to back
    std::vector<KeyEntry> field_slots_;  // one per field of every open fixed object
    std::vector<KeySet> key_sets_;       // one per open map, reused
    std::uint32_t open_maps_ = 0;
    // Where the last token ended: the lower bound of the gap a comment or a trailing comma is in,
    // and where a missing comma is reported. Every token updates it, the fast path for numbers
    // too: whether a number takes the fast path depends on the '/' bytes loaded so far, so on the
    // chunk size, and the diagnostics must not.
    std::size_t last_token_end_ = 0;
    std::string number_bytes_;            // a number literal that is not in the stream's chunk
    std::size_t comment_gap_ = SIZE_MAX;  // token end before the last reported comment
    std::size_t max_depth_ = kDefaultMaxDepth;
    bool number_runs_ = true;
    bool number_lists_unread_ = false;
    bool nesting_reported_ = false;
    bool root_is_object_ = false;
    bool syntax_ok_ = false;
    bool read_to_end_ = true;
    std::size_t root_begin_ = 0;
    const LenientReading* lenient_ = nullptr;
    std::size_t next_form_ = 0;
    std::size_t next_lenient_token_ = 0;
};

}  // namespace armlint::json
