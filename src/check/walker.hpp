// The grammar walker: RapidJSON's SAX handler. It keeps one small frame per open container
// (never more than the grammar's depth: anything below an unknown or wrong value is one
// "skip" frame with a counter), so memory does not grow with nesting or file size.
//
// The armature grammar is not recursive, so each kind of context (the current clip, the current
// variable clip, ...) exists at most once at a time and lives in a fixed member below rather than
// in the frames. The checks for each part of the grammar are in their own files: walker.cpp
// (structure, kinds, keys), joint_checks.cpp, clip_checks.cpp, track_checks.cpp,
// syntax_checks.cpp.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "armlint/armature.hpp"
#include "armlint/check.hpp"
#include "armlint/grammar.hpp"
#include "armlint/sink.hpp"
#include "check/chunked_stream.hpp"

namespace armlint::detail {

enum class JsonKind : std::uint8_t { null, boolean, number, string, object, array };
std::string_view kind_name(JsonKind kind);
// Appends "/token" to an RFC 6901 pointer, escaping '~' and '/'.
void append_pointer_token(std::string& pointer, std::string_view token);

enum class FrameMode : std::uint8_t {
    object,      // a fixed-key object (root, clip, variable clip)
    map,         // an object with free keys
    list,        // an array of the node's element
    pair_list,   // a map written as [[key, value], ...]
    pair_entry,  // one [key, value] of a pair_list
    skip,        // a value Forge does not bind, or one of the wrong kind
};

struct Frame {
    Node node = Node::ignored;
    FrameMode mode = FrameMode::skip;
    std::size_t begin = 0;         // offset of '{' or '['
    std::uint32_t count = 0;       // members or elements so far
    std::uint32_t skip_depth = 0;  // containers open inside a skip frame
    std::size_t key_base = 0;      // where this frame's current key starts in Walker::keys_
    std::size_t key_size = 0;
    bool has_key = false;
    std::size_t key_end = 0;     // offset one past the current key's closing quote
    Node child = Node::ignored;  // node of the value after the current key
    DiagnosticSink::Mark diag_mark;  // the sink's position when the current member started
};

// What the walker remembers about one key of a map or fixed object, for duplicate keys.
struct KeySeen {
    std::size_t key_end = 0;     // the key token (a string ending there)
    DiagnosticSink::Mark diag_begin;  // diagnostics of its value: [diag_begin, diag_end)
    DiagnosticSink::Mark diag_end;
    std::size_t model_index = 0;  // position of the entry in the Armature
};

struct MapContext {
    std::unordered_map<std::string, KeySeen> keys;
    KeySeen* current = nullptr;
    bool current_is_duplicate = false;
    void reset() {
        keys.clear();
        current = nullptr;
        current_is_duplicate = false;
    }
};

struct ObjectContext {
    std::uint32_t present = 0;  // bit per Field index
    KeySeen fields[4];
    int current = -1;
};

struct ClipContext {
    ObjectContext object;
    std::string name;
    std::optional<bool> loop;  // what Forge makes of `loop`
    std::size_t joint_clip_count = 0;
    std::size_t track_count = 0;
    std::size_t event_entries = 0;
    std::vector<float> event_times;  // distinct times (Float.compareTo equality)
    std::vector<std::size_t> event_key_ends;
    std::vector<std::size_t> event_model_index;
    std::vector<const KeySeen*> event_owner;  // the raw key whose value is each event's text
    std::size_t events_begin = 0;
    std::size_t events_end = 0;                            // offset one past the events map
    std::vector<Diagnostic> pending_single_sample_linear;  // reported if the clip does not loop
};

struct TrackListContext {
    std::uint32_t variables = 0;  // bit per Variable
    Span first_span[kVariableCount];
    std::uint32_t first_track[kVariableCount] = {};  // index in the list, for the pointer
};

struct TrackContext {
    ObjectContext object;
    std::optional<Variable> variable;
    Span variable_span;
    std::optional<Interpolation> interpolation;
    std::size_t sample_count = 0;
    Span samples_span;
    std::vector<float> samples;  // when building the Armature
};

struct WeightsContext {
    std::size_t count = 0;
};

// Hashing that lets string_views look up std::string keys without a temporary string.
struct NameHash {
    using is_transparent = void;
    std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
};
template <typename Value>
using NameMap = std::unordered_map<std::string, Value, NameHash, std::equal_to<>>;
using NameSet = std::unordered_set<std::string, NameHash, std::equal_to<>>;

struct RootContext {
    ObjectContext object;
    NameMap<std::size_t> declared_joints;  // name -> key end offset
    struct Reference {
        std::string joint;
        std::size_t key_end;
        std::string clip;     // the pointer is /clips/<clip>/joint_clips/<joint> ...
        std::string pointer;  // ... unless a map on the way is written as pairs: then this
    };
    std::vector<Reference> references;  // joint_clips keys, checked at the end
    NameSet animated_joints;
};

class Walker {
  public:
    Walker(ChunkedStream& stream, const CheckOptions& options);

    // RapidJSON SAX handler interface.
    bool Null();
    bool Bool(bool b);
    bool Int(int i) { return number(static_cast<double>(i), false); }
    bool Uint(unsigned u) { return number(static_cast<double>(u), false); }
    bool Int64(std::int64_t i) { return number(static_cast<double>(i), false); }
    bool Uint64(std::uint64_t u) { return number(static_cast<double>(u), false); }
    bool Double(double d) { return number(d, true); }
    bool RawNumber(const char*, unsigned, bool) { return true; }
    bool String(const char* str, unsigned length, bool copy);
    bool StartObject();
    bool Key(const char* str, unsigned length, bool copy);
    bool EndObject(unsigned member_count);
    bool StartArray();
    bool EndArray(unsigned element_count);

    // After the parse: the RapidJSON error (if any) and the whole-document checks.
    void finish(bool parse_ok, int error_code, std::size_t error_offset);
    CheckResult take_result();

  private:
    friend struct WalkerAccess;

    // --- walker.cpp: structure ---
    bool number(double value, bool is_double);
    void begin_token(bool is_string = false) {
        if (stream_.has_pending_slashes()) scan_comments(stream_.Tell(), is_string);
    }
    void end_token() { last_token_end_ = stream_.Tell(); }
    // One past the bracket of the current StartObject/StartArray/EndObject/EndArray event.
    std::size_t bracket_end() const { return stream_.Tell() + 1; }
    std::optional<Node> next_slot(JsonKind kind, Span span, std::string_view text = {});
    std::optional<Node> pair_slot(Frame& frame, JsonKind kind, Span span, std::string_view text);
    void start_value(JsonKind kind);
    void start_container(JsonKind kind, Node slot, std::size_t begin);
    void push(Node node, FrameMode mode, std::size_t begin);
    void push_skip(std::size_t begin);
    void end_container();
    void end_node(const Frame& frame);
    void check_depth();
    void on_object_key(Frame& frame, std::string_view key);
    void on_map_key(Frame& frame, std::string_view key, bool pair_form);
    void set_key(Frame& frame, std::string_view key);
    void close_member(Frame& frame);
    void on_scalar(Node slot, JsonKind kind, std::string_view text, double number, Span span);
    void wrong_kind(Node slot, JsonKind kind, Span span);
    void null_value(Node slot, Span span);
    void start_map(Node node);
    void start_list(Node node);
    std::optional<double> float_from_string(std::string_view text, Span span);

    // --- walker_report.cpp: diagnostics ---
    void report_missing_fields(const Frame& frame, const ObjectContext& object);
    Diagnostic* report(RuleId rule, Span span, std::string pointer, std::string message);
    std::string value_pointer() const;      // the value at the current slot
    std::string container_pointer() const;  // the innermost open container
    std::string pointer_upto(std::size_t frame_count, bool include_last_key) const;
    void discard_range(DiagnosticSink::Mark begin, DiagnosticSink::Mark end);
    void report_unknown_key(const NodeSpec& spec, std::string_view key, Span span);
    void report_duplicate_key(std::string_view key, Span span, std::size_t first_key_end,
                              bool in_map);
    std::string scalar_text_before(std::size_t end) const;
    MapContext& map_context(Node node);
    ObjectContext* object_context(Node node);

    // --- syntax_checks.cpp ---
    void scan_comments(std::size_t token_end, bool is_string);
    void check_trailing_comma(std::size_t close_offset);
    void check_utf8(std::string_view text, std::size_t end);
    void report_parse_error(int error_code, std::size_t offset);
    bool report_huge_number(Span span);

    // --- joint_checks.cpp ---
    void on_joint_name(std::string_view name, KeySeen& seen, bool duplicate);
    void on_element_index(std::string_view key, KeySeen& seen, bool duplicate);
    void start_weights();
    void on_weight(double value, Span span, bool quoted);
    void end_weights(const Frame& frame);
    void end_joint(const Frame& frame);

    // --- clip_checks.cpp ---
    void on_clip_name(std::string_view name, KeySeen& seen, bool duplicate);
    void start_clip();
    void on_loop(JsonKind kind, std::string_view text, Span span);
    void end_clip(const Frame& frame);
    void start_events();
    void on_event_time(std::string_view key, KeySeen& seen, bool duplicate);
    void on_event_text(JsonKind kind, std::string_view text, Span span);
    void end_events(const Frame& frame);

    // --- track_checks.cpp ---
    void on_joint_clip_name(std::string_view name, KeySeen& seen, bool duplicate);
    void start_track();
    void on_enum_value(Node slot, JsonKind kind, std::string_view text, Span span);
    void start_samples();
    void on_sample(double value, Span span, bool quoted);
    void end_samples(const Frame& frame);
    void end_track();
    void end_track_list();
    std::string track_pointer(std::uint32_t index) const;

    // --- syntax_checks.cpp: the document as a whole ---
    void end_document();
    std::size_t find_string_begin(std::size_t string_end) const;

    Diagnostic make_diagnostic(RuleId rule, Span span, std::string pointer,
                               std::string message) const;
    Diagnostic* push_diagnostic(Diagnostic&& diagnostic);

    ChunkedStream& stream_;
    const CheckOptions& options_;
    std::vector<Frame> frames_;
    std::string keys_;  // the current key of every open object, back to back
    std::size_t last_token_end_ = 0;
    std::size_t comment_gap_ = SIZE_MAX;  // token end before the last reported comment
    bool nesting_reported_ = false;
    bool root_is_object_ = false;
    int asm_keys_ = 0;  // top-level keys that only animation state machines have
    std::size_t root_begin_ = 0;
    std::size_t root_end_ = 0;

    RootContext root_;
    MapContext maps_[5];  // joint_map, joint, clip_map, joint_clip_map, event_map
    std::unordered_map<std::int32_t, std::size_t> element_indices_;  // of the current joint
    WeightsContext weights_;
    ClipContext clip_;
    TrackListContext track_list_;
    TrackContext track_;

    DiagnosticSink sink_;
    CheckResult result_;
    bool syntax_ok_ = false;

    // The Armature being built (CheckOptions::build_armature), and where its current parts are.
    Armature model_;
    Joint* current_joint_ = nullptr;
    JointElement* current_element_ = nullptr;
    Clip* current_clip_ = nullptr;
    JointClip* current_joint_clip_ = nullptr;
    std::size_t current_event_ = SIZE_MAX;
    std::string current_joint_clip_name_;
};

}  // namespace armlint::detail
