// What the nodes of an armature file mean: the armature kind's handler for the generic walker.
// The grammar is not recursive, so each kind of context (the current clip, the current variable
// clip, ...) exists at most once at a time and lives in a fixed member below. The checks for
// each part of the grammar are in their own files: joints.cpp, clips.cpp, events.cpp,
// tracks.cpp, document.cpp (whole-file rules), handler.cpp (dispatch).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "armlint/armature.hpp"
#include "armlint/armature_grammar.hpp"
#include "armlint/facts.hpp"
#include "fix/make_fix.hpp"
#include "json/walker.hpp"

namespace armlint::armature {

// Hashing that lets string_views look up std::string keys without a temporary string.
struct NameHash {
    using is_transparent = void;
    std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
};
template <typename Value>
using NameMap = std::unordered_map<std::string, Value, NameHash, std::equal_to<>>;
using NameSet = std::unordered_set<std::string, NameHash, std::equal_to<>>;

class Handler : public json::KindHandler {
  public:
    Handler(json::WalkerCore& walker, bool build_armature, ForgeTarget forge);

    // ---- the walker's hooks (handler.cpp) ---------------------------------------------------
    void open(json::Frame& frame);
    void close(const json::Frame& frame);
    void too_few(const json::Frame& frame);
    void too_many(const json::Frame& frame, Span span);
    void unknown_field(json::Frame& frame, std::string_view key);
    void map_key(json::Frame& frame, std::string_view key, json::KeyEntry& entry, bool duplicate,
                 bool key_ok);
    void scalar(NodeId slot, const json::Scalar& value);
    // A sample inside float range: counted, and kept when building (out of line, so that the
    // walker's fast path makes no call).
    template <typename Number>
    void list_number(json::Frame&, const Number& sample) {
        ++track_.sample_count;
        if (build_) [[unlikely]]
            keep_sample(sample.value());
    }
    bool keeps_list_numbers() const { return build_; }
    void list_numbers_counted(json::Frame&, std::uint32_t count) { track_.sample_count += count; }
    bool null_value(NodeId slot, Span span);
    std::string name_of(const json::Frame& frame);
    void end_document();

    // ---- results ----------------------------------------------------------------------------
    // An animation state machine kept under armatures/: its findings as an armature mean
    // nothing (rule S011).
    bool is_state_machine() const { return state_machine_; }
    Armature take_model() { return std::move(model_); }
    ArmatureFacts take_facts() { return std::move(facts_); }

  private:
    struct Reference {  // a joint_clips key, checked against `joints` at the end
        std::string joint;
        std::size_t key_end;
        std::string clip;     // the pointer is /clips/<clip>/joint_clips/<joint> ...
        std::string pointer;  // ... unless a map on the way is written as pairs: then this
    };
    struct SingleSampleTrack {  // a linear track with one sample
        Span samples_span;
        std::string pointer;  // of its `samples`
        std::optional<Variable> variable;
        std::string joint;
    };
    struct ClipState {
        std::string name;
        std::optional<bool> loop;  // what Forge makes of `loop`
        std::size_t track_count = 0;
        std::size_t event_entries = 0;
        std::vector<float> event_times;  // distinct times (Float.compareTo equality)
        std::vector<std::size_t> event_key_ends;
        std::vector<std::string> event_pointers;
        std::vector<std::size_t> event_model_index;
        std::vector<std::uint32_t> event_owner;  // the raw key whose value is each event's text
        std::size_t events_begin = 0;
        // Reported if the clip does not loop, which `loop` may say after the tracks.
        std::vector<SingleSampleTrack> single_sample_linear;
    };
    struct TrackListState {
        std::uint32_t variables = 0;  // bit per Variable
        Span first_span[kVariableCount];
        std::uint32_t first_track[kVariableCount] = {};  // index in the list, for the pointer
        bool animated = false;                           // its joint is in animated_joints_
    };
    struct TrackState {
        std::optional<Variable> variable;
        Span variable_span;
        std::optional<Interpolation> interpolation;
        std::size_t sample_count = 0;
        Span samples_span;
        std::vector<float> samples;  // when building the Armature
    };

    bool root_has(Node field_value) const;

    // joints.cpp
    void on_joint_name(std::string_view name, json::KeyEntry& entry, bool duplicate);
    void on_element_index(std::string_view key, json::KeyEntry& entry, bool duplicate, bool plain);
    void start_weights();
    void on_weight(const json::Scalar& value);
    void end_weights(const json::Frame& frame);
    void end_joint(const json::Frame& frame);
    // clips.cpp
    void on_clip_name(std::string_view name, json::KeyEntry& entry, bool duplicate);
    void start_clip();
    void on_loop(const json::Scalar& value);
    void end_clip(const json::Frame& frame);
    // events.cpp
    void check_reachable_events();
    void start_events(const json::Frame& frame);
    void on_event_time(const json::Frame& map, std::string_view key, json::KeyEntry& entry,
                       bool duplicate, bool plain);
    void on_event_text(const json::Scalar& value);
    void end_events();
    // tracks.cpp
    void on_joint_clip_name(std::string_view name, json::KeyEntry& entry, bool duplicate);
    void start_track();
    void on_enum_value(NodeId slot, const json::Scalar& value);
    void start_samples(const json::Frame& frame);
    void on_sample(const json::Scalar& value);
    [[gnu::noinline]] void keep_sample(double sample);
    void end_samples(const json::Frame& frame);
    void end_track();
    void end_track_list();
    std::string track_pointer(std::uint32_t index) const;
    // document.cpp
    void check_references();
    void check_unused_joints();

    const bool build_;
    const ForgeTarget forge_;
    std::uint32_t root_fields_ = 0;  // which root fields the file has, once the root closed
    bool state_machine_ = false;
    int asm_keys_ = 0;  // top-level keys that only animation state machines have

    NameMap<std::size_t> declared_joints_;  // name -> key end offset
    std::vector<Reference> references_;
    NameSet animated_joints_;
    std::unordered_map<std::int32_t, std::size_t> element_indices_;  // of the current joint
    // Fixes that hold only if no later key contradicts them, kept by their diagnostic's place in
    // the sink and dropped when the container closes if one does: index keys rewritten to a
    // plain index (unless two keys of the joint name one element), event times rewritten or
    // deleted (unless the events share a float or a raw key repeats).
    std::vector<std::size_t> index_fixes_;
    bool indices_collide_ = false;
    std::vector<std::pair<std::size_t, float>> time_fixes_;
    std::vector<std::size_t> duplicate_time_fixes_;
    bool event_key_repeated_ = false;
    std::vector<float> raw_event_times_;  // every raw key's time, collapsed or not
    std::size_t weight_count_ = 0;
    std::size_t first_weight_end_ = 0;
    std::optional<Span> extra_weight_;  // the first weight after weights[0], and its pointer
    std::string extra_weight_pointer_;
    ClipState clip_;
    TrackListState track_list_;
    TrackState track_;

    // The facts are always built; the Armature only when build_. Their joints, clips and events
    // are added together, so one index names an entry of both.
    ArmatureFacts facts_;
    std::size_t current_joint_index_ = SIZE_MAX;
    std::size_t current_clip_index_ = SIZE_MAX;
    Armature model_;
    Joint* current_joint_ = nullptr;
    JointElement* current_element_ = nullptr;
    Clip* current_clip_ = nullptr;
    JointClip* current_joint_clip_ = nullptr;
    std::size_t current_event_ = SIZE_MAX;
    std::string current_joint_clip_name_;
};

}  // namespace armlint::armature
