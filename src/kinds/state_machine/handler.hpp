// What the nodes of an animation state machine file mean: the ASM kind's handler for the
// generic walker. Clips and time values nest, so the handler keeps a stack of the tagged arrays
// being read and builds each one's StateMachine node when it closes. The rules on one value are
// in values.cpp (forms and arities), the rules on the whole file in references.cpp.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "armlint/facts.hpp"
#include "armlint/state_machine.hpp"
#include "json/walker.hpp"
#include "kinds/state_machine/grammar.hpp"

namespace armlint::machine {

struct HandlerOptions {
    bool asm_parameters_declared = false;
    const std::vector<std::string>* asm_parameters = nullptr;
};

class Handler : public json::KindHandler {
  public:
    Handler(json::WalkerCore& walker, HandlerOptions options);

    // ---- the walker's hooks -----------------------------------------------------------------
    void open(json::Frame& frame);
    void close(const json::Frame& frame);
    void map_key(json::Frame& frame, std::string_view key, json::KeyEntry& entry, bool duplicate,
                 bool key_ok);
    void scalar(NodeId slot, const json::Scalar& value);
    bool null_value(NodeId slot, Span span);
    void end_document();

    // ---- results ----------------------------------------------------------------------------
    // The machine as Forge binds it (meaningful when the file has no errors).
    StateMachine take_machine() { return std::move(machine_); }
    StateMachineFacts take_facts() { return std::move(facts_); }

  private:
    // A reference with the place it is written, for the whole-file rules.
    struct Reference {
        std::string name;
        Span span;
        std::string pointer;
        std::string owner;  // the clip or parameter whose value holds it
    };
    struct Named {
        std::string name;
        Span span;
        std::string pointer;
    };
    // A tagged array being read: the clip or time value it becomes.
    struct Pending {
        bool is_clip = true;
        ClipNode clip;
        TimeValue value;
    };

    // values.cpp
    ClipNode clip_from_string(const json::Scalar& value);
    TimeValue time_from_scalar(const json::Scalar& value);
    void head(bool is_clip, const json::Scalar& value);
    void check_arity(const json::Frame& frame, Pending& pending);
    void attach_clip(ClipNode&& clip);
    void attach_time(TimeValue&& value);

    // references.cpp
    void check_states();
    void check_transitions();
    void check_clip_references();
    void check_parameter_references();
    void check_cycles();
    void check_identity_names();

    // event_sources.cpp
    void collect_event_sources();

    HandlerOptions options_;
    StateMachine machine_;
    StateMachineFacts facts_;
    std::vector<Pending> pending_;
    std::string clip_key_, parameter_key_, from_key_;  // the current key of each map
    Span from_span_;
    std::string from_pointer_;
    std::vector<Named> clip_names_, parameter_names_, state_names_, from_names_;
    std::vector<Reference> targets_;  // owner: the state the transition starts from
    std::vector<Reference> clip_refs_, parameter_refs_;
    std::optional<Named> start_;
    bool states_seen_ = false;    // a `states` array was read
    bool clips_seen_ = false;     // a `clips` object was read
    bool in_parameters_ = false;  // the last map key read was one of `parameters`
};

}  // namespace armlint::machine
