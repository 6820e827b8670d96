// How vanilla follows a block model's `parent` (ModelBlock.getElements, resolveTextureName): from
// the model up, one parent at a time, until a model ends the chain (it names no parent, or the
// caller has what it needs from it), or a parent is `builtin/` code, is in none of the packs,
// cannot be read, or is a model already on the chain (a cycle, which vanilla fails to load). The
// one walk that the pack rules (model_rules.cpp, over the pack index's facts) and the pictures
// (render/model_resolve.cpp, over files) share; they differ in how a parent is found and read.
#pragma once

#include <optional>
#include <set>
#include <string>

#include "pack/resource_location.hpp"

namespace armlint::pack {

enum class ChainEnd { done, builtin, outside, cycle, unreadable };

// `walk` supplies, for a model `Node` (a value a std::set can hold):
//   bool read(const Node&)   reads the model; false when it cannot be read
//   bool done(const Node&)   the chain ends at this model (no parent, or enough is known)
//   std::string parent(const Node&)   the `parent` it names (asked only when not done)
//   std::optional<Node> find(const Node& child, const std::string& parent)   the parent's model,
//                            nothing when no pack has it
// `last` is where the walk ended: the model read last, or the model met again (cycle).
template <typename Node, typename Walk>
ChainEnd follow_parent_chain(const Node& model, Walk& walk, Node& last) {
    std::set<Node> seen{model};
    for (last = model;;) {
        if (!walk.read(last)) return ChainEnd::unreadable;
        if (walk.done(last)) return ChainEnd::done;
        const std::string parent = walk.parent(last);
        if (is_builtin(parse_resource_location(parent))) return ChainEnd::builtin;
        std::optional<Node> found = walk.find(last, parent);
        if (!found) return ChainEnd::outside;
        last = *found;
        if (!seen.insert(last).second) return ChainEnd::cycle;
    }
}

}  // namespace armlint::pack
