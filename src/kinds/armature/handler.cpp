// The armature handler's dispatch: which check each grammar node's events go to.
#include "kinds/armature/handler.hpp"

#include <fmt/format.h>

#include "armlint/utf8.hpp"

namespace armlint::armature {

Handler::Handler(json::WalkerCore& walker, bool build_armature, ForgeTarget forge)
    : json::KindHandler(walker), build_(build_armature), forge_(forge) {}

bool Handler::root_has(Node field_value) const {
    if (!walker_.root_is_object()) return false;
    const auto& frames = walker_.frames();
    const std::uint32_t present = frames.empty() ? root_fields_ : frames.front().present;
    const int index = grammar().field_index(id(Node::root), id(field_value));
    return index >= 0 && (present >> index) & 1u;
}

void Handler::open(json::Frame& frame) {
    switch (node_of(frame.node)) {
        case Node::joint_map:
            declared_joints_.clear();
            facts_.joints.clear();
            if (build_) model_.joints.clear();
            break;
        case Node::joint:
            element_indices_.clear();
            index_fixes_.clear();
            indices_collide_ = false;
            break;
        case Node::weights:
            start_weights();
            break;
        case Node::clip_map:
            facts_.has_clips = true;
            facts_.clips.clear();
            if (build_) model_.clips.clear();
            break;
        case Node::clip:
            start_clip();
            break;
        case Node::joint_clip_map:
            if (current_clip_) current_clip_->joint_clips.clear();
            break;
        case Node::track_list:
            track_list_ = TrackListState{};
            break;
        case Node::track:
            start_track();
            break;
        case Node::samples:
            start_samples(frame);
            break;
        case Node::event_map:
            start_events(frame);
            break;
        default:
            break;
    }
}

void Handler::close(const json::Frame& frame) {
    switch (node_of(frame.node)) {
        case Node::root:
            root_fields_ = frame.present;
            break;
        case Node::joint:
            end_joint(frame);
            break;
        case Node::weights:
            end_weights(frame);
            break;
        case Node::event_map:
            end_events();
            break;
        case Node::clip:
            end_clip(frame);
            break;
        case Node::track_list:
            end_track_list();
            break;
        case Node::track:
            end_track();
            break;
        case Node::samples:
            end_samples(frame);
            break;
        default:
            break;
    }
}

void Handler::too_few(const json::Frame& frame) {
    const Span span = Span::exact_range(frame.begin, walker_.bracket_end());
    if (node_of(frame.node) == Node::weights) {
        if (auto d = walker_.diag(RuleId::empty_weights, span))
            d.at(walker_.container_pointer()).says("the weight array is empty");
    } else if (node_of(frame.node) == Node::samples) {
        if (auto d = walker_.diag(RuleId::empty_samples, span))
            d.at(walker_.container_pointer()).says("`samples` is empty");
    }
}

// Reported when the array closes (end_weights), where the fix knows where it ends.
void Handler::too_many(const json::Frame& frame, Span span) {
    if (node_of(frame.node) != Node::weights) return;
    extra_weight_ = span;
    extra_weight_pointer_ = walker_.value_pointer();
}

void Handler::unknown_field(json::Frame& frame, std::string_view key) {
    if (node_of(frame.node) != Node::root) return;
    for (std::string_view k : kAsmRootKeys) {
        if (k == key) ++asm_keys_;
    }
}

void Handler::map_key(json::Frame& frame, std::string_view key, json::KeyEntry& entry,
                      bool duplicate, bool key_ok) {
    switch (node_of(frame.node)) {
        case Node::joint_map:
            on_joint_name(key, entry, duplicate);
            break;
        case Node::joint:
            on_element_index(key, entry, duplicate, key_ok);
            break;
        case Node::clip_map:
            on_clip_name(key, entry, duplicate);
            break;
        case Node::joint_clip_map:
            on_joint_clip_name(key, entry, duplicate);
            break;
        case Node::event_map:
            on_event_time(frame, key, entry, duplicate, key_ok);
            break;
        default:
            break;
    }
}

void Handler::scalar(NodeId slot, const json::Scalar& value) {
    switch (node_of(slot)) {
        case Node::weight:
            on_weight(value);
            break;
        case Node::sample:
            on_sample(value);
            break;
        case Node::loop:
            on_loop(value);
            break;
        case Node::variable:
        case Node::type:
        case Node::interpolation:
            on_enum_value(slot, value);
            break;
        case Node::event_text:
            on_event_text(value);
            break;
        default:
            break;
    }
}

// The nulls whose meaning is not "Forge cannot bind it" (K104).
bool Handler::null_value(NodeId slot, Span span) {
    if (node_of(slot) == Node::loop) {
        clip_.loop = false;
        if (auto d = walker_.diag(RuleId::missing_loop, span)) {
            d.at(walker_.value_pointer()).says("`loop` is null");
            d->note = "Forge treats a null `loop` as false: the clip does not loop.";
            d->fix = fix::one_edit(Applicability::safe, Edit::replace(span, "false"));
        }
        return true;
    }
    if (node_of(slot) == Node::type) {
        if (auto d = walker_.diag(RuleId::type_not_uniform, span)) {
            d.at(walker_.value_pointer()).says("`type` is null");
            d->fix = fix::one_edit(Applicability::safe,
                                   Edit::replace(span, std::string(spec(Node::type).default_json)));
        }
        return true;
    }
    return false;
}

std::string Handler::name_of(const json::Frame& frame) {
    if (node_of(frame.node) != Node::clip) return {};
    return fmt::format("clip `{}`", shown(clip_.name));
}

}  // namespace armlint::armature
