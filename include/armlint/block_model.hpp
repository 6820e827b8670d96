// What pictures draw of a block or item model (`armlint preview`, `sample --elements`): its
// elements (boxes, their own rotation, faces with texture variable, UV and UV rotation) and its
// texture variables. The model kind's walker reads them when CheckOptions::build_model_geometry
// asks (src/kinds/model/geometry.cpp); its `parent` is in ModelFacts.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace armlint {

// Vanilla's EnumFacing order.
enum class Facing : std::uint8_t { down, up, north, south, west, east };
inline constexpr std::array<std::string_view, 6> kFacingNames = {"down",  "up",   "north",
                                                                 "south", "west", "east"};

struct ModelFace {
    std::string texture;  // the texture variable without '#' (vanilla adds the '#' itself)
    std::optional<std::array<float, 4>> uv;  // u1, v1, u2, v2 in 0..16; default from the box
    int rotation = 0;                        // 0, 90, 180 or 270
};

// BlockPartRotation: origin in model units (0..16), one axis, angle in degrees.
struct ElementRotation {
    std::array<float, 3> origin{8, 8, 8};
    int axis = 1;  // 0 x, 1 y, 2 z
    float angle = 0;
    bool rescale = false;
};

struct ModelElement {
    std::string name;                    // Blockbench's "name", when present
    std::array<float, 3> from{0, 0, 0};  // model units: 16 = one block
    std::array<float, 3> to{16, 16, 16};
    std::optional<ElementRotation> rotation;
    std::array<std::optional<ModelFace>, 6> faces;  // by Facing
    bool shade = true;
};

struct ModelGeometry {
    std::vector<ModelElement> elements;  // empty when the key is missing or `[]`
    std::vector<std::pair<std::string, std::string>> textures;  // file order
    std::vector<std::string> problems;  // what vanilla would reject, for a warning
};

}  // namespace armlint
