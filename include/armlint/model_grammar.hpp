// What armlint reads of a block model (`assets/<ns>/models/**.json`): only what the cross-file
// rules need, its `parent` and how many `elements` it has (the table is in
// src/kinds/model/grammar.cpp). Models are not linted; a model that cannot be read is reported
// where an armature needs it.
#pragma once

#include "armlint/grammar.hpp"

namespace armlint::model {

enum class Node : NodeId {
    root,      // the top-level object
    parent,    // "parent": the model it inherits from
    elements,  // "elements": [ element, ... ]
    element,   // one cuboid (its keys are not read)
    ignored,   // everything else
};

constexpr NodeId id(Node node) {
    return static_cast<NodeId>(node);
}
constexpr Node node_of(NodeId id) {
    return static_cast<Node>(id);
}

const Grammar& grammar();

}  // namespace armlint::model
