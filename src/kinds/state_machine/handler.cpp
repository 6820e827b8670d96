// The ASM handler's dispatch: which node a value is in says what it is.
#include "kinds/state_machine/handler.hpp"

#include <fmt/format.h>

#include "armlint/utf8.hpp"

namespace armlint::machine {

namespace {
bool is_tagged(NodeId node) {
    return node_of(node) == Node::clip || node_of(node) == Node::time_value;
}
}  // namespace

Handler::Handler(json::WalkerCore& walker, HandlerOptions options)
    : json::KindHandler(walker), options_(options) {}

void Handler::open(json::Frame& frame) {
    if (node_of(frame.node) == Node::states) states_seen_ = true;
    if (node_of(frame.node) == Node::clips) clips_seen_ = true;
    if (!is_tagged(frame.node)) return;
    Pending p;
    p.is_clip = node_of(frame.node) == Node::clip;
    p.clip.offset = p.value.offset = frame.begin;
    pending_.push_back(std::move(p));
}

void Handler::close(const json::Frame& frame) {
    if (!is_tagged(frame.node) || pending_.empty()) return;
    Pending p = std::move(pending_.back());
    pending_.pop_back();
    check_arity(frame, p);
    if (p.is_clip) {
        attach_clip(std::move(p.clip));
    } else {
        attach_time(std::move(p.value));
    }
}

void Handler::map_key(json::Frame& frame, std::string_view key, json::KeyEntry&, bool duplicate,
                      bool) {
    Named named{valid_utf8(key), Span::string_token(walker_.offset()), walker_.value_pointer()};
    switch (node_of(frame.node)) {
        case Node::parameters:
            in_parameters_ = true;
            parameter_key_ = named.name;
            if (!duplicate) parameter_names_.push_back(std::move(named));
            break;
        case Node::clips:
            in_parameters_ = false;
            clip_key_ = named.name;
            if (!duplicate) clip_names_.push_back(std::move(named));
            break;
        case Node::transitions:
            from_key_ = named.name;
            if (!duplicate) from_names_.push_back(std::move(named));
            break;
        default:
            break;
    }
}

void Handler::scalar(NodeId slot, const json::Scalar& value) {
    switch (node_of(slot)) {
        case Node::clip_head:
            head(true, value);
            break;
        case Node::time_head:
            head(false, value);
            break;
        case Node::clip:
            if (value.kind == json::JsonKind::number) {
                if (auto d = walker_.diag(RuleId::invalid_clip, value.span))
                    d.at(walker_.value_pointer()).says("a clip cannot be a number");
                break;
            }
            attach_clip(clip_from_string(value));
            break;
        case Node::time_value:
            attach_time(time_from_scalar(value));
            break;
        case Node::event:
            if (value.kind == json::JsonKind::boolean) {
                if (auto d = walker_.diag(RuleId::wrong_kind, value.span))
                    d.at(walker_.value_pointer())
                        .says("expected a string for the trigger event, found a boolean");
            } else if (!pending_.empty()) {
                pending_.back().clip.event = valid_utf8(value.text);
                facts_.trigger_events.push_back({pending_.back().clip.event,
                                                 value.span,
                                                 walker_.value_pointer(),
                                                 pending_.back().clip.offset,
                                                 {},
                                                 {}});
            }
            break;
        case Node::state:
            machine_.states.push_back(valid_utf8(value.text));
            state_names_.push_back({machine_.states.back(), value.span, walker_.value_pointer()});
            break;
        case Node::target:
            // Gson's transition reader takes a string or an array; a lone number or boolean
            // fails the load (inside an array, it is read as its text).
            if (value.kind != json::JsonKind::string &&
                node_of(walker_.top().node) == Node::transitions) {
                if (auto d = walker_.diag(RuleId::wrong_kind, value.span))
                    d.at(walker_.value_pointer())
                        .says("expected a state name or an array of them, found {}",
                              json::kind_name(value.kind));
                break;
            }
            machine_.transitions.emplace_back(from_key_, valid_utf8(value.text));
            targets_.push_back({machine_.transitions.back().second, value.span,
                                walker_.value_pointer(), from_key_});
            break;
        case Node::start_state:
            machine_.start_state = valid_utf8(value.text);
            start_ = Named{machine_.start_state, value.span, walker_.value_pointer()};
            break;
        default:
            break;
    }
}

bool Handler::null_value(NodeId, Span) {
    return false;  // the generic K104, with the node's note
}

void Handler::end_document() {
    if (!walker_.root_is_object()) return;
    check_states();
    check_transitions();
    check_clip_references();
    check_parameter_references();
    check_cycles();
    check_identity_names();
    collect_event_sources();
}

}  // namespace armlint::machine
