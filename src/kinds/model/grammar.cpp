// The block model grammar, as far as armlint reads it. Facts from Minecraft 1.12.2's ModelBlock
// deserializer as ../shared/asm-behaviour.md §1 describes it: `elements` is a list of objects,
// and a model whose list is missing or empty takes its parent's. The rest (textures, and each
// element's box, rotation and faces, as BlockPart and BlockPartFace read them) is read only for
// pictures: those nodes are not judged, so they add no finding to a model's own.
#include "kinds/model/grammar.hpp"
#include "armlint/block_model.hpp"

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
    {"textures", +textures, optional},
};

constexpr Field kElementFields[] = {
    {"name", +name, optional},   {"from", +from, optional},
    {"to", +to, optional},       {"rotation", +element_rotation, optional},
    {"shade", +shade, optional}, {"faces", +faces, optional},
};

constexpr Field kRotationFields[] = {
    {"origin", +origin, optional},
    {"axis", +axis, optional},
    {"angle", +angle, optional},
    {"rescale", +rescale, optional},
};

// In EnumFacing order: the reader finds a face's facing by its key in kFacingNames.
constexpr Field kFacesFields[] = {
    {kFacingNames[0], +face, optional}, {kFacingNames[1], +face, optional},
    {kFacingNames[2], +face, optional}, {kFacingNames[3], +face, optional},
    {kFacingNames[4], +face, optional}, {kFacingNames[5], +face, optional},
};

constexpr Field kFaceFields[] = {
    {"texture", +face_texture, optional},
    {"uv", +uv, optional},
    {"rotation", +face_rotation, optional},
};

constexpr std::string_view kAxes[] = {"x", "y", "z"};

constexpr NodeSpec kNodes[] = {
    {.node = +root,
     .shape = Shape::object,
     .label = "model",
     .description = "A block or item model: its parent, its elements and its textures.",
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
    {.node = +element,
     .shape = Shape::object,
     .label = "element",
     .description = "One cuboid.",
     .fields = kElementFields},
    {.node = +textures,
     .shape = Shape::map,
     .label = "textures map",
     .description = "The texture variables: a name, and a texture or another `#variable`.",
     .element = +texture_value,
     .judged = false},
    {.node = +texture_value,
     .shape = Shape::text,
     .label = "texture",
     .description = "A texture location, or `#variable`.",
     .judged = false},
    {.node = +name,
     .shape = Shape::text,
     .label = "element name",
     .description = "Blockbench's name of the element; the game ignores it.",
     .judged = false},
    {.node = +from,
     .shape = Shape::list,
     .label = "from corner",
     .description = "The box's lowest corner, [x, y, z] in 1/16 of a block (-16 to 32).",
     .element = +coordinate,
     .judged = false},
    {.node = +to,
     .shape = Shape::list,
     .label = "to corner",
     .description = "The box's highest corner, [x, y, z] in 1/16 of a block (-16 to 32).",
     .element = +coordinate,
     .judged = false},
    {.node = +coordinate,
     .shape = Shape::number,
     .label = "coordinate",
     .description = "In 1/16 of a block.",
     .judged = false},
    {.node = +element_rotation,
     .shape = Shape::object,
     .label = "element rotation",
     .description = "The element's own turn about one axis.",
     .fields = kRotationFields,
     .judged = false},
    {.node = +origin,
     .shape = Shape::list,
     .label = "rotation origin",
     .description = "The point the element turns about, [x, y, z] in 1/16 of a block.",
     .element = +coordinate,
     .judged = false},
    {.node = +axis,
     .shape = Shape::enumeration,
     .label = "rotation axis",
     .description = "The axis the element turns about.",
     .values = kAxes,
     .judged = false},
    {.node = +angle,
     .shape = Shape::number,
     .label = "rotation angle",
     .description = "Degrees: -45, -22.5, 0, 22.5 or 45.",
     .judged = false},
    {.node = +rescale,
     .shape = Shape::boolean,
     .label = "rescale",
     .description = "Whether the turned element is stretched to fill the block again.",
     .judged = false},
    {.node = +shade,
     .shape = Shape::boolean,
     .label = "shade",
     .description = "Whether the element's faces are shaded by their direction.",
     .judged = false},
    {.node = +faces,
     .shape = Shape::object,
     .label = "faces",
     .description = "The faces drawn, by facing.",
     .fields = kFacesFields,
     .judged = false},
    {.node = +face,
     .shape = Shape::object,
     .label = "face",
     .description = "One face: its texture variable, UV and UV rotation.",
     .fields = kFaceFields,
     .judged = false},
    {.node = +face_texture,
     .shape = Shape::text,
     .label = "face texture",
     .description = "The texture variable, `#name`.",
     .judged = false},
    {.node = +uv,
     .shape = Shape::list,
     .label = "face UV",
     .description = "[u1, v1, u2, v2] in 0 to 16; the box's own by default.",
     .element = +uv_coordinate,
     .judged = false},
    {.node = +uv_coordinate,
     .shape = Shape::number,
     .label = "UV coordinate",
     .description = "In 1/16 of the texture.",
     .judged = false},
    {.node = +face_rotation,
     .shape = Shape::number,
     .label = "face rotation",
     .description = "The UV's turn in degrees: 0, 90, 180 or 270.",
     .judged = false},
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
