#include "render/geometry.hpp"

#include <cmath>
#include <numbers>

namespace armlint::render {

Vec3 operator+(Vec3 a, Vec3 b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
Vec3 operator-(Vec3 a, Vec3 b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
Vec3 operator*(Vec3 a, double s) {
    return {a.x * s, a.y * s, a.z * s};
}
double dot(Vec3 a, Vec3 b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
Vec3 cross(Vec3 a, Vec3 b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Vec3 normalized(Vec3 a) {
    const double length = std::sqrt(dot(a, a));
    return length > 0 ? a * (1 / length) : a;
}

std::array<float, 4> default_uv(const ModelElement& e, Facing facing) {
    const auto& f = e.from;
    const auto& t = e.to;
    switch (facing) {
        case Facing::down:
            return {f[0], 16 - t[2], t[0], 16 - f[2]};
        case Facing::up:
            return {f[0], f[2], t[0], t[2]};
        case Facing::north:
            return {16 - t[0], 16 - t[1], 16 - f[0], 16 - f[1]};
        case Facing::south:
            return {f[0], 16 - t[1], t[0], 16 - f[1]};
        case Facing::west:
            return {f[2], 16 - t[1], t[2], 16 - f[1]};
        case Facing::east:
            return {16 - t[2], 16 - t[1], 16 - f[2], 16 - f[1]};
    }
    return {0, 0, 16, 16};
}

namespace {

// EnumFaceDirection: each vertex as (x, y, z) picks, 0 = the `from` side, 1 = the `to` side.
constexpr std::array<std::array<std::array<int, 3>, 4>, 6> kFaceVertices = {{
    {{{0, 0, 1}, {0, 0, 0}, {1, 0, 0}, {1, 0, 1}}},  // down
    {{{0, 1, 0}, {0, 1, 1}, {1, 1, 1}, {1, 1, 0}}},  // up
    {{{1, 1, 0}, {1, 0, 0}, {0, 0, 0}, {0, 1, 0}}},  // north
    {{{0, 1, 1}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}}},  // south
    {{{0, 1, 0}, {0, 0, 0}, {0, 0, 1}, {0, 1, 1}}},  // west
    {{{1, 1, 1}, {1, 0, 1}, {1, 0, 0}, {1, 1, 0}}},  // east
}};

// BlockFaceUV.getVertexU/V: vertex i takes corner (i + rotation / 90) % 4 of the UV rectangle,
// corners in the order (u1, v1), (u1, v2), (u2, v2), (u2, v1).
Uv vertex_uv(const std::array<float, 4>& uv, int rotation, int vertex) {
    const int corner = (vertex + rotation / 90) % 4;
    const double u = corner == 0 || corner == 1 ? uv[0] : uv[2];
    const double v = corner == 0 || corner == 3 ? uv[1] : uv[3];
    return {u, v};
}

}  // namespace

Vec3 rotate_like_vanilla(Vec3 p, const ElementRotation& rotation) {
    const Vec3 origin{rotation.origin[0] / 16.0, rotation.origin[1] / 16.0,
                      rotation.origin[2] / 16.0};
    const double radians = static_cast<double>(rotation.angle) * std::numbers::pi / 180.0;
    const double c = std::cos(radians), s = std::sin(radians);
    const Vec3 v = p - origin;
    Vec3 r = v;
    Vec3 stretch{1, 1, 1};
    switch (rotation.axis) {
        case 0:
            r = {v.x, v.y * c - v.z * s, v.y * s + v.z * c};
            stretch = {0, 1, 1};
            break;
        case 2:
            r = {v.x * c - v.y * s, v.x * s + v.y * c, v.z};
            stretch = {1, 1, 0};
            break;
        default:
            r = {v.x * c + v.z * s, v.y, -v.x * s + v.z * c};
            stretch = {1, 0, 1};
    }
    if (rotation.rescale) {
        const double degrees = std::numbers::pi / 180.0;
        const double extra = std::fabs(rotation.angle) == 22.5f ? 1 / std::cos(22.5 * degrees) - 1
                                                                : 1 / std::cos(45 * degrees) - 1;
        stretch = stretch * extra + Vec3{1, 1, 1};
    } else {
        stretch = {1, 1, 1};
    }
    return Vec3{r.x * stretch.x, r.y * stretch.y, r.z * stretch.z} + origin;
}

std::vector<FaceQuad> element_faces(const ModelElement& element) {
    std::vector<FaceQuad> faces;
    for (std::size_t f = 0; f < 6; ++f) {
        if (!element.faces[f]) continue;
        const ModelFace& face = *element.faces[f];
        const auto facing = static_cast<Facing>(f);
        const std::array<float, 4> uv = face.uv ? *face.uv : default_uv(element, facing);
        FaceQuad quad;
        quad.facing = facing;
        for (int i = 0; i < 4; ++i) {
            const auto& pick = kFaceVertices[f][static_cast<std::size_t>(i)];
            Vec3 p{(pick[0] ? element.to[0] : element.from[0]) / 16.0,
                   (pick[1] ? element.to[1] : element.from[1]) / 16.0,
                   (pick[2] ? element.to[2] : element.from[2]) / 16.0};
            if (element.rotation) p = rotate_like_vanilla(p, *element.rotation);
            quad.corners[static_cast<std::size_t>(i)] = p;
            quad.uv[static_cast<std::size_t>(i)] = vertex_uv(uv, face.rotation, i);
        }
        faces.push_back(quad);
    }
    return faces;
}

Vec3 transform_point(const Matrix4& m, Vec3 p) {
    const auto row = [&](int r) {
        const auto at = [&](int c) {
            return static_cast<double>(m[static_cast<std::size_t>(r * 4 + c)]);
        };
        return at(0) * p.x + at(1) * p.y + at(2) * p.z + at(3);
    };
    const double w = row(3);
    const Vec3 out{row(0), row(1), row(2)};
    return std::fabs(w - 1) > 1e-5 ? out * (1 / w) : out;
}

Vec3 quad_normal(const std::array<Vec3, 4>& c) {
    return normalized(cross(c[2] - c[1], c[0] - c[1]));
}

double diffuse_light(Vec3 n) {
    return std::min(n.x * n.x * 0.6 + n.y * n.y * ((3 + n.y) / 4) + n.z * n.z * 0.8, 1.0);
}

View make_view(ViewKind kind) {
    switch (kind) {
        case ViewKind::front:
            return {{-1, 0, 0}, {0, 1, 0}, {0, 0, -1}};
        case ViewKind::side:
            return {{0, 0, -1}, {0, 1, 0}, {1, 0, 0}};
        case ViewKind::top:
            return {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}};
        case ViewKind::iso:
            break;
    }
    const double degrees = std::numbers::pi / 180.0;
    const double elevation = 30 * degrees, horizontal = std::cos(elevation) * std::sqrt(0.5);
    const Vec3 toward{-horizontal, std::sin(elevation), -horizontal};
    const Vec3 up = normalized(Vec3{0, 1, 0} - toward * toward.y);
    return {cross(up, toward), up, toward};
}

ScreenPoint project(const View& view, Vec3 point) {
    const Vec3 p = point - Vec3{0.5, 0.5, 0.5};
    return {dot(p, view.right), -dot(p, view.up), dot(p, view.toward_viewer)};
}

}  // namespace armlint::render
