// What armlint reads of a block model (`assets/<ns>/models/**.json`): its `parent` and how many
// `elements` it has, which the cross-file rules need, and for pictures the elements' geometry and
// the `textures` (the table is in src/kinds/model/grammar.cpp). Models are not linted; a model
// that cannot be read is reported where an armature needs it.
#pragma once

#include "armlint/grammar.hpp"

namespace armlint::model {

enum class Node : NodeId {
    root,      // the top-level object
    parent,    // "parent": the model it inherits from
    elements,  // "elements": [ element, ... ]
    element,   // one cuboid
    // Read only for pictures (not judged: a model's findings are what the pack needs of it).
    textures,          // "textures": { variable: texture_value }
    texture_value,     // a texture location or `#variable`
    name,              // an element's "name" (Blockbench's)
    from,              // an element's "from": [x, y, z]
    to,                // an element's "to": [x, y, z]
    coordinate,        // one number of from, to or origin
    element_rotation,  // an element's "rotation": { origin, axis, angle, rescale }
    origin,            // "origin": [x, y, z]
    axis,              // "axis": "x", "y" or "z"
    angle,             // "angle": degrees
    rescale,           // "rescale": true or false
    shade,             // an element's "shade": true or false
    faces,             // an element's "faces": { facing: face }
    face,              // one face: { texture, uv, rotation }
    face_texture,      // "#variable"
    uv,                // "uv": [u1, v1, u2, v2]
    uv_coordinate,     // one number of uv
    face_rotation,     // "rotation": 0, 90, 180 or 270
    ignored,           // everything else
};

constexpr NodeId id(Node node) {
    return static_cast<NodeId>(node);
}
constexpr Node node_of(NodeId id) {
    return static_cast<Node>(id);
}

const Grammar& grammar();

}  // namespace armlint::model
