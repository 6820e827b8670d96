#include "render/scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace armlint::render {

void Bounds::include(Point2 p) {
    if (empty) {
        min_x = max_x = p[0];
        min_y = max_y = p[1];
        empty = false;
        return;
    }
    min_x = std::min(min_x, p[0]);
    max_x = std::max(max_x, p[0]);
    min_y = std::min(min_y, p[1]);
    max_y = std::max(max_y, p[1]);
}

void Bounds::merge(const Bounds& other) {
    if (other.empty) return;
    include({other.min_x, other.min_y});
    include({other.max_x, other.max_y});
}

namespace {

bool finite(Vec3 p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

// An element's world-space vertices (every corner of every defined face) and its faces.
struct PlacedElement {
    std::vector<Vec3> points;
    std::vector<FaceQuad> quads;
    Vec3 centre;
};

PlacedElement place(const ModelElement& element, const std::optional<Matrix4>& transform) {
    PlacedElement placed;
    for (FaceQuad quad : element_faces(element)) {
        bool ok = true;
        for (Vec3& corner : quad.corners) {
            if (transform) corner = transform_point(*transform, corner);
            ok = ok && finite(corner);
        }
        if (!ok) continue;
        placed.points.insert(placed.points.end(), quad.corners.begin(), quad.corners.end());
        placed.quads.push_back(quad);
    }
    for (const Vec3& p : placed.points)
        placed.centre = placed.centre + p * (1.0 / static_cast<double>(placed.points.size()));
    return placed;
}

// Whether `a` must be drawn before `b` (b hides a), +1; the reverse, -1; unknown, 0. Two convex
// solids that do not intersect have a separating plane among their face normals and the cross
// products of their edges; the one on the viewer's side of it is in front.
int separating_order(const PlacedElement& a, const PlacedElement& b, const View& view) {
    std::vector<Vec3> axes;
    const auto edges = [](const PlacedElement& e) {
        std::vector<Vec3> out;
        for (const FaceQuad& q : e.quads) {
            out.push_back(q.corners[1] - q.corners[0]);
            out.push_back(q.corners[2] - q.corners[1]);
        }
        return out;
    };
    const std::vector<Vec3> edges_a = edges(a), edges_b = edges(b);
    for (const FaceQuad& q : a.quads)
        axes.push_back(quad_normal(q.corners));
    for (const FaceQuad& q : b.quads)
        axes.push_back(quad_normal(q.corners));
    for (std::size_t i = 0; i < std::min<std::size_t>(edges_a.size(), 6); ++i) {
        for (std::size_t j = 0; j < std::min<std::size_t>(edges_b.size(), 6); ++j)
            axes.push_back(normalized(cross(edges_a[i], edges_b[j])));
    }
    for (const Vec3& axis : axes) {
        const double facing = dot(axis, view.toward_viewer);
        if (std::fabs(facing) < 1e-6) continue;  // a plane seen edge-on orders nothing
        double a_min = std::numeric_limits<double>::max(), a_max = -a_min;
        double b_min = a_min, b_max = -a_min;
        for (const Vec3& p : a.points)
            a_min = std::min(a_min, dot(p, axis)), a_max = std::max(a_max, dot(p, axis));
        for (const Vec3& p : b.points)
            b_min = std::min(b_min, dot(p, axis)), b_max = std::max(b_max, dot(p, axis));
        constexpr double kTouch = 1e-9;
        if (a_max <= b_min + kTouch) return facing > 0 ? 1 : -1;  // b is on the axis' side
        if (b_max <= a_min + kTouch) return facing > 0 ? -1 : 1;
    }
    return 0;
}

// Back-to-front order: the separating-plane order for pairs that overlap on screen, and the
// depth of the centres for the rest and for intersecting solids (a painter's fallback).
// Pairwise tests are quadratic, so big models use the depth of the centres alone.
std::vector<std::size_t> draw_order(const std::vector<PlacedElement>& placed, const View& view,
                                    const std::vector<Bounds>& screen) {
    const std::size_t n = placed.size();
    std::vector<std::size_t> order(n);
    for (std::size_t i = 0; i < n; ++i)
        order[i] = i;
    const auto depth = [&](std::size_t i) { return dot(placed[i].centre, view.toward_viewer); };
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return depth(a) < depth(b); });
    if (n > 160) return order;
    std::vector<std::vector<std::size_t>> behind(n);  // behind[b]: those drawn before b
    const auto overlap = [&](std::size_t a, std::size_t b) {
        const Bounds& p = screen[a];
        const Bounds& q = screen[b];
        return !p.empty && !q.empty && p.min_x < q.max_x && q.min_x < p.max_x &&
               p.min_y < q.max_y && q.min_y < p.max_y;
    };
    for (std::size_t a = 0; a < n; ++a) {
        for (std::size_t b = a + 1; b < n; ++b) {
            if (!overlap(a, b)) continue;
            const int o = separating_order(placed[a], placed[b], view);
            if (o > 0) behind[b].push_back(a);
            if (o < 0) behind[a].push_back(b);
        }
    }
    // Kahn's algorithm, taking the farthest ready element first; a cycle (which the centres
    // cannot resolve either) is broken at the farthest element left.
    std::vector<std::size_t> result;
    std::vector<bool> done(n, false);
    while (result.size() < n) {
        std::size_t pick = n, farthest_left = n;
        for (std::size_t candidate : order) {
            if (done[candidate]) continue;
            if (farthest_left == n) farthest_left = candidate;
            const bool ready = std::all_of(behind[candidate].begin(), behind[candidate].end(),
                                           [&](std::size_t k) { return done[k]; });
            if (ready) {
                pick = candidate;
                break;
            }
        }
        if (pick == n) pick = farthest_left;
        done[pick] = true;
        result.push_back(pick);
    }
    return result;
}

SceneElement project_element(std::size_t index, const ModelElement& element,
                             const PlacedElement& placed, bool moved, const View& view) {
    SceneElement out;
    out.index = index;
    out.moved = moved;
    for (const FaceQuad& quad : placed.quads) {
        const Vec3 normal = quad_normal(quad.corners);
        // GL culls a quad whose vertices turn clockwise on screen: the same as a normal (from
        // the vertex order, so mirrored elements show their inside as in the game) that
        // points away from the viewer.
        if (dot(normal, view.toward_viewer) <= 1e-9) continue;
        SceneFace face;
        face.facing = quad.facing;
        face.uv = quad.uv;
        face.brightness = element.shade ? diffuse_light(normal) : 1.0;
        for (std::size_t i = 0; i < 4; ++i) {
            const ScreenPoint p = project(view, quad.corners[i]);
            face.screen[i] = {p.x, p.y};
        }
        out.faces.push_back(face);
    }
    return out;
}

}  // namespace

Scene build_scene(const std::vector<ModelElement>& elements,
                  const std::vector<std::optional<Matrix4>>& transforms, const View& view) {
    std::vector<PlacedElement> placed;
    std::vector<Bounds> screen(elements.size());
    for (std::size_t i = 0; i < elements.size(); ++i) {
        placed.push_back(place(elements[i], i < transforms.size() ? transforms[i] : std::nullopt));
        for (const Vec3& p : placed.back().points) {
            const ScreenPoint s = project(view, p);
            screen[i].include({s.x, s.y});
        }
    }
    Scene scene;
    for (std::size_t i : draw_order(placed, view, screen)) {
        const bool moved = i < transforms.size() && transforms[i].has_value();
        scene.elements.push_back(project_element(i, elements[i], placed[i], moved, view));
        for (const SceneFace& face : scene.elements.back().faces) {
            for (const Point2& p : face.screen)
                scene.bounds.include(p);
        }
    }
    return scene;
}

}  // namespace armlint::render
