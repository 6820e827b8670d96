// The block model grammar, as far as armlint reads it. Facts from Minecraft 1.12.2's ModelBlock
// deserializer as ../shared/asm-behaviour.md §1 describes it: `elements` is a list of objects,
// and a model whose list is missing or empty takes its parent's.
#include "armlint/model_grammar.hpp"

namespace armlint::model {

namespace {

using enum Node;
using enum Presence;

constexpr NodeId operator+(Node n) {
    return id(n);
}

constexpr Field kRootFields[] = {
    {"parent", +parent, optional},
    {"elements", +elements, optional},
};

constexpr NodeSpec kNodes[] = {
    {.node = +root,
     .shape = Shape::object,
     .label = "model",
     .description = "A block or item model: its parent and its elements.",
     .fields = kRootFields},
    {.node = +parent,
     .shape = Shape::text,
     .label = "parent",
     .description = "The model this one inherits its elements and textures from."},
    {.node = +elements,
     .shape = Shape::list,
     .label = "elements list",
     .description = "The cuboids of the model; an armature's element indices count them.",
     .element = +element},
    {.node = +element, .shape = Shape::object, .label = "element", .description = "One cuboid."},
    {.node = +ignored,
     .shape = Shape::any,
     .label = "unread value",
     .description = "A value armlint does not read."},
};
static_assert(std::size(kNodes) == id(ignored) + 1, "every Node needs exactly one table entry");
static_assert(in_node_order(kNodes), "the table is indexed by Node");

constexpr Grammar kGrammar = {
    .kind = "block model",
    .nodes = kNodes,
    .root = +root,
    .ignored = +ignored,
    .null_note = "Minecraft cannot read the model, and Forge draws the missing model instead.",
};

}  // namespace

const Grammar& grammar() {
    return kGrammar;
}

}  // namespace armlint::model
