// What one file declares and refers to, with spans: the small summary each file's check leaves
// for the cross-file rules (the pack index), so that they never read a file's text again and
// memory grows with the facts, not with file sizes. No samples.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "armlint/diagnostic.hpp"

namespace armlint {

enum class FileKind : std::uint8_t {
    armature,       // assets/<ns>/armatures/**.json
    block_model,    // assets/<ns>/models/**.json
    state_machine,  // an animation state machine (ASM), conventionally assets/<ns>/asms/**.json
};
inline constexpr std::size_t kFileKinds = 3;
std::string_view file_kind_name(FileKind kind);

// Where a file sits, which says how far its folder decides its kind (sniff_kind.hpp).
enum class Placement : std::uint8_t {
    kind_folder,   // below armatures/, asms/ or models/: that kind, unless the content differs
    other_folder,  // below another folder of a pack (blockstates/, lang/, ...): skipped unless
                   // its content is an armature or an ASM
    loose,         // outside any pack: its content says (an armature when it cannot tell)
};

struct ArmatureFacts {
    struct ElementIndex {
        std::int32_t element;  // Integer.parseInt of the key
        Span span;             // the key
        std::string pointer;   // the entry, `/joints/<joint>/<key>`
    };
    struct Joint {
        std::string name;
        Span span;  // the name's key
        std::vector<ElementIndex> elements;
    };
    struct Event {
        std::string text;
        Span span;  // the text
    };
    struct Clip {
        std::string name;
        Span span;  // the name's key
        std::vector<Event> events;
    };
    bool has_clips = false;  // a `clips` key (without one, looking a clip up crashes Forge)
    std::vector<Joint> joints;
    std::vector<Clip> clips;
};

struct ModelFacts {
    std::optional<std::string> parent;  // the `parent` string
    Span parent_span;
    // `elements`: absent, or an array; Forge uses its own only when it is non-empty.
    bool has_elements = false;
    std::size_t element_count = 0;
    Span elements_span;  // the `elements` key
    // Why the elements cannot be counted (not JSON, `elements` not an array of objects, ...);
    // empty when they can. `problem_span` points at the cause.
    std::string problem;
    Span problem_span;
    bool problem_reported = false;  // the problem is a diagnostic of the model itself
};

struct StateMachineFacts {
    // A `<location>@<clip>` clip string (resolved across the pack).
    struct ModelClip {
        std::string location;  // as written, before the last '@'
        std::string clip;      // after it
        Span span;             // the string
        std::string pointer;
        std::vector<std::string> states;  // the usable states whose clip trees can fire its events
        // The parameters the mod's code supplies (not in `parameters`) that decide whether and
        // when its events fire: the time values between a state's root and it.
        std::vector<std::string> code_parameters;
    };
    std::vector<ModelClip> model_clips;
    // The event of a `["trigger_positive", clip, time, event]` clip.
    struct TriggerEvent {
        std::string text;
        Span span;  // the event value
        std::string pointer;
        std::size_t clip_offset = 0;               // where the trigger_positive clip begins
        std::vector<std::string> states;           // the usable states whose clip trees can fire it
        std::vector<std::string> code_parameters;  // as for ModelClip, its own time included
    };
    std::vector<TriggerEvent> trigger_events;
    std::vector<std::string> states;  // the usable states: listed in `states`, with a clip
    std::vector<std::pair<std::string, std::string>> transitions;  // every from -> to edge
};

// One file's facts: those of its kind (one alternative per kind of the registry,
// src/kinds/registry.hpp), and whether it was read at all.
struct FileFacts {
    FileKind kind = FileKind::armature;
    bool syntax_ok = false;   // the whole file was read as JSON
    bool read_to_end = true;  // false: a syntax error armlint cannot read past
    std::variant<ArmatureFacts, ModelFacts, StateMachineFacts> of;  // the kind's facts

    // The facts of one kind. A file of another kind declares none of them: it reads as the
    // empty facts (a file under models/ that is an armature has no elements to count).
    const ArmatureFacts& armature() const { return get<ArmatureFacts>(); }
    const ModelFacts& model() const { return get<ModelFacts>(); }
    const StateMachineFacts& state_machine() const { return get<StateMachineFacts>(); }

  private:
    template <typename Facts>
    const Facts& get() const {
        static const Facts none;
        const Facts* facts = std::get_if<Facts>(&of);
        return facts != nullptr ? *facts : none;
    }
};

}  // namespace armlint
