// Preview geometry against hand-computed corners: vanilla's own element rotation, a Forge scale
// from the evaluator, the cameras, culling and shading (FaceBakery, LightUtil.diffuseLight).
#include <gtest/gtest.h>

#include <cmath>

#include "armlint/evaluate.hpp"
#include "render/geometry.hpp"
#include "render/scene.hpp"

namespace armlint::render {
namespace {

constexpr double kEps = 1e-5;

void expect_near(Vec3 actual, Vec3 expected) {
    EXPECT_NEAR(actual.x, expected.x, kEps);
    EXPECT_NEAR(actual.y, expected.y, kEps);
    EXPECT_NEAR(actual.z, expected.z, kEps);
}

void expect_screen(ScreenPoint p, double x, double y) {
    EXPECT_NEAR(p.x, x, kEps);
    EXPECT_NEAR(p.y, y, kEps);
}

ModelElement cube(std::array<float, 3> from, std::array<float, 3> to) {
    ModelElement e;
    e.from = from;
    e.to = to;
    for (auto& face : e.faces)
        face = ModelFace{"all", std::nullopt, 0};
    return e;
}

FaceQuad face_of(const std::vector<FaceQuad>& faces, Facing facing) {
    for (const FaceQuad& f : faces) {
        if (f.facing == facing) return f;
    }
    throw std::runtime_error("no such face");
}

// An 8x8x8 box in the middle of the block, turned 45° about y around the block centre. Its up
// face's first vertex (west, north) is (4, 8, 4)/16: relative to the origin (-0.25, 0, -0.25);
// a right-handed turn about y gives x' = x cos + z sin = -0.35355, z' = -x sin + z cos = 0.
TEST(PreviewGeometry, VanillaRotationTurnsAboutTheOrigin) {
    ModelElement e = cube({4, 0, 4}, {12, 8, 12});
    e.rotation = ElementRotation{{8, 8, 8}, 1, 45, false};
    const FaceQuad up = face_of(element_faces(e), Facing::up);
    expect_near(up.corners[0], {0.5 - std::sqrt(0.125), 0.5, 0.5});
    // The second vertex (west, south) goes to the south corner of the diamond.
    expect_near(up.corners[1], {0.5, 0.5, 0.5 + std::sqrt(0.125)});
    // From the top (x right, north up) the diamond's corners are left and bottom of the centre.
    const View top = make_view(ViewKind::top);
    expect_screen(project(top, up.corners[0]), -std::sqrt(0.125), 0);
    expect_screen(project(top, up.corners[1]), 0, std::sqrt(0.125));
    // From the north, x runs right to left.
    expect_screen(project(make_view(ViewKind::front), up.corners[0]), std::sqrt(0.125), 0);
}

// rescale stretches the other two axes by 1/cos 45° = sqrt 2: the corner lands on x = 0.
TEST(PreviewGeometry, VanillaRescaleStretchesTheOtherAxes) {
    ModelElement e = cube({4, 0, 4}, {12, 8, 12});
    e.rotation = ElementRotation{{8, 8, 8}, 1, 45, true};
    const FaceQuad up = face_of(element_faces(e), Facing::up);
    expect_near(up.corners[0], {0, 0.5, 0.5});
    // 22.5° uses 1/cos 22.5°; y (the axis) is never stretched.
    e.rotation = ElementRotation{{8, 0, 8}, 1, 22.5f, true};
    const FaceQuad up2 = face_of(element_faces(e), Facing::up);
    const double a = 22.5 * M_PI / 180, k = 1 / std::cos(a);
    const double x = -0.25 * std::cos(a) - 0.25 * std::sin(a);
    expect_near(up2.corners[0],
                {0.5 + x * k, 0.5, 0.5 + (0.25 * std::sin(a) - 0.25 * std::cos(a)) * k});
}

// The evaluator's matrix for scale_y 2 with origin_y 0 scales about the block's floor:
// T(0.5)·T(p)·S·T(-p)·T(-0.5) with p = (0, -0.5, 0). A half-height slab becomes a full block.
TEST(PreviewGeometry, ForgeScaleFromTheEvaluatorMovesCorners) {
    Armature armature;
    armature.joints.push_back({"j", {{0, {1.0f}}}});
    Clip clip{"grow", true, {}, {}};
    clip.joint_clips.push_back({"j",
                                {{Variable::scale_y, Interpolation::linear, {2}},
                                 {Variable::origin_y, Interpolation::nearest, {0}}}});
    armature.clips.push_back(clip);
    const auto m = element_transform(armature, armature.clips[0], 0, 0.0f);
    ASSERT_TRUE(m.has_value()) << m.error().message();
    ASSERT_TRUE(m->has_value());
    const ModelElement slab = cube({0, 0, 0}, {16, 8, 16});
    const FaceQuad north = face_of(element_faces(slab), Facing::north);
    // Vertex 0 of the north face is (east, up, north) = (1, 0.5, 0).
    expect_near(north.corners[0], {1, 0.5, 0});
    const Vec3 moved = transform_point(**m, north.corners[0]);
    expect_near(moved, {1, 1, 0});
    expect_near(transform_point(**m, north.corners[1]), {1, 0, 0});  // the floor stays
    // From the north: relative to the centre (0.5, 0.5, -0.5); right is -x, up is y.
    const ScreenPoint front = project(make_view(ViewKind::front), moved);
    expect_screen(front, -0.5, -0.5);
    EXPECT_NEAR(front.depth, 0.5, kEps);
    // Iso (from the north-west, 30° up): right = (-1, 0, 1)/sqrt 2,
    // up = (sin30·cos45... ) = (0.35355, 0.86603, 0.35355).
    expect_screen(project(make_view(ViewKind::iso), moved), -std::sqrt(0.5), -0.4330127);
}

TEST(PreviewGeometry, DefaultUvFollowsTheBox) {
    const ModelElement e = cube({2, 3, 4}, {10, 11, 12});
    EXPECT_EQ(default_uv(e, Facing::up), (std::array<float, 4>{2, 4, 10, 12}));
    EXPECT_EQ(default_uv(e, Facing::north), (std::array<float, 4>{6, 5, 14, 13}));
    EXPECT_EQ(default_uv(e, Facing::east), (std::array<float, 4>{4, 5, 12, 13}));
    // Vertex 0 of the north face (east, up) takes (u1, v1); a 90° face rotation moves it on.
    ModelElement r = e;
    r.faces[2] = ModelFace{"all", std::array<float, 4>{0, 0, 16, 8}, 90};
    const FaceQuad north = face_of(element_faces(r), Facing::north);
    EXPECT_EQ(north.uv[0], (Uv{0, 8}));
    EXPECT_EQ(north.uv[1], (Uv{16, 8}));
    EXPECT_EQ(north.uv[3], (Uv{0, 0}));
}

TEST(PreviewGeometry, ShadingMatchesVanillaOnTheAxes) {
    EXPECT_DOUBLE_EQ(diffuse_light({0, 1, 0}), 1.0);
    EXPECT_DOUBLE_EQ(diffuse_light({0, -1, 0}), 0.5);
    EXPECT_NEAR(diffuse_light({0, 0, -1}), 0.8, 1e-12);
    EXPECT_NEAR(diffuse_light({1, 0, 0}), 0.6, 1e-12);
    const ModelElement e = cube({0, 0, 0}, {16, 16, 16});
    const auto faces = element_faces(e);
    expect_near(quad_normal(face_of(faces, Facing::up).corners), {0, 1, 0});
    expect_near(quad_normal(face_of(faces, Facing::west).corners), {-1, 0, 0});
}

TEST(PreviewScene, ShowsOnlyTheFacesTurnedToTheViewer) {
    const std::vector<ModelElement> model{cube({0, 0, 0}, {16, 16, 16})};
    const Scene front = build_scene(model, {}, make_view(ViewKind::front));
    ASSERT_EQ(front.elements.size(), 1u);
    ASSERT_EQ(front.elements[0].faces.size(), 1u);
    EXPECT_EQ(front.elements[0].faces[0].facing, Facing::north);
    EXPECT_NEAR(front.elements[0].faces[0].brightness, 0.8, 1e-9);
    const Scene iso = build_scene(model, {}, make_view(ViewKind::iso));
    std::vector<Facing> seen;
    for (const SceneFace& f : iso.elements[0].faces)
        seen.push_back(f.facing);
    EXPECT_EQ(seen, (std::vector<Facing>{Facing::up, Facing::north, Facing::west}));
}

// A mirrored element turns its quads' winding, and GL then shows its inside, as in the game.
TEST(PreviewScene, AMirroredElementShowsItsInside) {
    const std::vector<ModelElement> model{cube({0, 0, 0}, {16, 16, 16})};
    Matrix4 mirror = identity_matrix();
    mirror[10] = -1;  // z -> -z
    mirror[11] = 1;   // then back into the block
    const Scene front = build_scene(model, {mirror}, make_view(ViewKind::front));
    // The north quad now lies at the back (z = 1) and, its winding turned, faces the viewer:
    // from the north one looks into the box at its far wall.
    ASSERT_EQ(front.elements[0].faces.size(), 1u);
    EXPECT_EQ(front.elements[0].faces[0].facing, Facing::north);
    // From above one sees the box's floor from inside instead of its top.
    const Scene top = build_scene(model, {mirror}, make_view(ViewKind::top));
    ASSERT_EQ(top.elements[0].faces.size(), 1u);
    EXPECT_EQ(top.elements[0].faces[0].facing, Facing::down);
    Matrix4 plain = identity_matrix();
    plain[11] = 0.5;  // a move without a mirror keeps the outside
    EXPECT_EQ(build_scene(model, {plain}, make_view(ViewKind::top)).elements[0].faces[0].facing,
              Facing::up);
    EXPECT_TRUE(front.elements[0].moved);
}

TEST(PreviewScene, NearerElementsAreDrawnLater) {
    // From the north, the box at z 0..4 is in front of the one at z 8..16 and overlaps it.
    const std::vector<ModelElement> model{cube({4, 4, 0}, {12, 12, 4}),
                                          cube({0, 0, 8}, {16, 16, 16})};
    const Scene front = build_scene(model, {}, make_view(ViewKind::front));
    ASSERT_EQ(front.elements.size(), 2u);
    EXPECT_EQ(front.elements[0].index, 1u);
    EXPECT_EQ(front.elements[1].index, 0u);
    // A small box on the far corner of a wide plate, seen from the north-west above: its centre
    // is farther than the plate's, so sorting by centres would paint the plate over it; the
    // plane y = 1 between them puts the box in front.
    const std::vector<ModelElement> plate{cube({-16, 0, -16}, {32, 1, 32}),
                                          cube({12, 1, 12}, {16, 5, 16})};
    const Scene iso = build_scene(plate, {}, make_view(ViewKind::iso));
    EXPECT_EQ(iso.elements.back().index, 1u);
}

TEST(PreviewScene, NonFiniteTransformsDrawNothingButKeepTheElement) {
    const std::vector<ModelElement> model{cube({0, 0, 0}, {16, 16, 16})};
    Matrix4 bad = identity_matrix();
    bad[3] = std::nanf("");
    const Scene scene = build_scene(model, {bad}, make_view(ViewKind::iso));
    ASSERT_EQ(scene.elements.size(), 1u);
    EXPECT_TRUE(scene.elements[0].faces.empty());
}

}  // namespace
}  // namespace armlint::render
