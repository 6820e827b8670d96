// THE grammar table. Facts from ../shared/spec/armature-files.txt (with the scale_x/y/z typo
// fixed) and ../shared/forge-behaviour.md.
#include "armlint/grammar.hpp"

#include "armlint/armature.hpp"

namespace armlint {

namespace {

using enum Node;
using enum Presence;

constexpr Field kRootFields[] = {
    {"joints", joint_map, required},
    {"clips", clip_map, required},
    {"$schema", schema_ref, optional},
};
constexpr Field kClipFields[] = {
    {"loop", loop, expected},
    {"joint_clips", joint_clip_map, required},
    {"events", event_map, required},
};
constexpr Field kTrackFields[] = {
    {"variable", variable, required},
    {"type", type, required},
    {"interpolation", interpolation, required},
    {"samples", samples, required},
};
constexpr std::string_view kTypeValues[] = {"uniform"};

constexpr NodeSpec kNodes[] = {
    {root, Shape::object, "armature", "An armature file: joints and clips.", kRootFields},
    {schema_ref, Shape::text, "$schema",
     "The JSON Schema editors use for this file; Forge ignores it."},
    {joint_map,
     Shape::map,
     "joints map",
     "The joints: joint name -> the model elements it moves.",
     {},
     joint,
     KeyKind::joint_name},
    {joint,
     Shape::map,
     "joint",
     "Model element index (0-based, as a string) -> weight array.",
     {},
     weights,
     KeyKind::element_index},
    {weights,
     Shape::list,
     "weight array",
     "Exactly one weight (0-1): how much the joint contributes to the element.",
     {},
     weight},
    {weight, Shape::number, "weight", "How much this joint contributes to the element (0-1)."},
    {clip_map,
     Shape::map,
     "clips map",
     "The clips: clip name -> clip.",
     {},
     clip,
     KeyKind::clip_name},
    {clip, Shape::object, "clip", "A clip: whether it loops, what it animates, its events.",
     kClipFields},
    {loop, Shape::boolean, "loop",
     "Whether the clip wraps around past 1 (true) or clamps (false)."},
    {joint_clip_map,
     Shape::map,
     "joint_clips map",
     "Joint name -> the list of variable clips animating that joint.",
     {},
     track_list,
     KeyKind::joint_name},
    {track_list, Shape::list, "variable clip list", "The variable clips of one joint.", {}, track},
    {track, Shape::object, "variable clip", "One animated variable of a joint.", kTrackFields},
    {variable,
     Shape::enumeration,
     "variable",
     "The variable this clip animates.",
     {},
     ignored,
     KeyKind::none,
     kVariableNames},
    {type,
     Shape::enumeration,
     "type",
     "Ignored by Forge, but must be \"uniform\".",
     {},
     ignored,
     KeyKind::none,
     kTypeValues},
    {interpolation,
     Shape::enumeration,
     "interpolation",
     "How samples become a continuous value: linear or nearest.",
     {},
     ignored,
     KeyKind::none,
     kInterpolationNames},
    {samples,
     Shape::list,
     "samples",
     "The keyframe values, evenly spaced over the clip.",
     {},
     sample},
    {sample, Shape::number, "sample", "A keyframe value."},
    {event_map,
     Shape::map,
     "events map",
     "Event time (a number as a string) -> event text.",
     {},
     event_text,
     KeyKind::event_time},
    {event_text, Shape::text, "event text", "The text of the event, handed to the state machine."},
    {ignored, Shape::any, "unknown value", "A value Forge never reads."},
};

static_assert(std::size(kNodes) == kNodeCount, "every Node needs exactly one table entry");

}  // namespace

const NodeSpec& node_spec(Node node) {
    return kNodes[static_cast<std::size_t>(node)];
}

std::span<const NodeSpec> all_node_specs() {
    return kNodes;
}

const Field* find_field(Node object, std::string_view key) {
    for (const Field& f : node_spec(object).fields) {
        if (f.key == key) return &f;
    }
    return nullptr;
}

}  // namespace armlint
