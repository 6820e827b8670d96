// One frame of a preview as flat 2D data: every element's visible faces projected, shaded and
// put in drawing order (back to front). Pure.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "armlint/block_model.hpp"
#include "armlint/evaluate.hpp"
#include "render/geometry.hpp"

namespace armlint::render {

using Point2 = std::array<double, 2>;

struct SceneFace {
    Facing facing = Facing::up;
    std::array<Point2, 4> screen;  // the vertices, projected, in vanilla's order
    std::array<Uv, 4> uv;
    double brightness = 1;  // diffuse_light, or 1 for `shade: false`
};

struct SceneElement {
    std::size_t index = 0;         // the model's element index
    bool moved = false;            // Forge gave it a transform in this frame
    std::vector<SceneFace> faces;  // the faces turned to the viewer, any order (a box is convex)
};

struct Bounds {
    double min_x = 0, min_y = 0, max_x = 0, max_y = 0;
    bool empty = true;
    void include(Point2 p);
    void merge(const Bounds& other);
};

struct Scene {
    std::vector<SceneElement> elements;  // every element of the model once, back to front
    Bounds bounds;                       // of the drawn faces
};

// `transforms[i]` is element i's Forge transform (std::nullopt: drawn untransformed; missing
// entries count as std::nullopt). Faces with non-finite vertices are left out.
Scene build_scene(const std::vector<ModelElement>& elements,
                  const std::vector<std::optional<Matrix4>>& transforms, const View& view);

}  // namespace armlint::render
