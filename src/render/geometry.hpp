// The geometry of a preview: an element's faces as vanilla bakes them (FaceBakery), moved by
// Forge's element transform, and an orthographic camera. Block units throughout: the model's
// 0..16 is the block's 0..1, the space the armature's matrices work in. Pure functions.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "armlint/block_model.hpp"
#include "armlint/evaluate.hpp"

namespace armlint::render {

struct Vec3 {
    double x = 0, y = 0, z = 0;
};
Vec3 operator+(Vec3 a, Vec3 b);
Vec3 operator-(Vec3 a, Vec3 b);
Vec3 operator*(Vec3 a, double s);
double dot(Vec3 a, Vec3 b);
Vec3 cross(Vec3 a, Vec3 b);
Vec3 normalized(Vec3 a);  // the zero vector stays zero

using Uv = std::array<double, 2>;

// One face of an element: vanilla's four vertices in EnumFaceDirection order, each with the UV
// (0..16) that BlockFaceUV gives it.
struct FaceQuad {
    Facing facing = Facing::up;
    std::array<Vec3, 4> corners;
    std::array<Uv, 4> uv;
};

// BlockPart.getFaceUvs: the UV a face gets when it gives none.
std::array<float, 4> default_uv(const ModelElement& element, Facing facing);

// The element's faces that it defines, in block units, after its own vanilla `rotation`.
std::vector<FaceQuad> element_faces(const ModelElement& element);

// FaceBakery.rotatePart: rotate about the origin, then stretch the two other axes when
// `rescale` is set (1/cos 22.5° for ±22.5, 1/cos 45° for every other angle, even 0, as vanilla
// does).
Vec3 rotate_like_vanilla(Vec3 block_point, const ElementRotation& rotation);

// ForgeHooksClient.transform: the vertex as a column (x, y, z, 1) times the matrix, divided by w
// when w is not 1.
Vec3 transform_point(const Matrix4& matrix, Vec3 point);

// FaceBakery.getFacingFromVertexData's normal: (v2 - v1) x (v0 - v1), normalised.
Vec3 quad_normal(const std::array<Vec3, 4>& corners);

// Forge's LightUtil.diffuseLight: 1.0 up, 0.5 down, 0.8 north/south, 0.6 east/west, smooth in
// between for rotated faces.
double diffuse_light(Vec3 unit_normal);

enum class ViewKind : std::uint8_t { iso, front, side, top };
inline constexpr std::array<std::string_view, 4> kViewNames = {"iso", "front", "side", "top"};

// An orthographic camera: right x up = toward_viewer.
struct View {
    Vec3 right, up, toward_viewer;
};
// iso: from the north-west, 30° above (the inventory's angle); front: from the north (the face a
// block model shows by default); side: from the east; top: from above, north up.
View make_view(ViewKind kind);

// Screen position (x right, y down, in blocks from the block centre) and depth (larger is
// nearer the viewer).
struct ScreenPoint {
    double x = 0, y = 0, depth = 0;
};
ScreenPoint project(const View& view, Vec3 point);

}  // namespace armlint::render
