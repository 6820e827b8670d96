// vecmath 1.5.2 (Matrix4f, Quat4f) and TRSRTransformation operations, in the exact order of
// operations Forge 1.12.2 uses (internal to src/evaluate).
#pragma once

#include <array>
#include <optional>
#include <string_view>

#include "armlint/evaluate.hpp"

namespace armlint::vecmath {

using Vector3 = std::array<float, 3>;

struct Quat {
    float x = 0;
    float y = 0;
    float z = 0;
    float w = 0;
};

Matrix4 zero();      // new Matrix4f()
Matrix4 identity();  // setIdentity()

// a.mul(b) / m.mul(a, b): each entry a0*b0 + a1*b1 + a2*b2 + a3*b3 summed left to right.
Matrix4 multiply(const Matrix4& a, const Matrix4& b);

// Matrix4f.equals: every entry compared with float ==, so -0 equals +0 and NaN equals nothing.
bool equals(const Matrix4& a, const Matrix4& b);

void scale_entries(Matrix4& m, float factor);    // mul(float)
void add_entries(Matrix4& m, const Matrix4& b);  // add(Matrix4f)

// Quat4f.set(AxisAngle4f): |axis| < 1e-6 gives the all-zero quaternion.
Quat quat_from_axis_angle(const Vector3& axis, float angle_radians);

// Matrix4f.set(Quat4f): rotation part from the (unnormalised) quaternion, no translation.
Matrix4 rotation_matrix(const Quat& q);

}  // namespace armlint::vecmath

namespace armlint::trsr {

bool is_identity(const Matrix4& m);

// new TRSRTransformation(translation, leftRot, scale, null): I·R·S, then setTranslation.
Matrix4 from_components(const vecmath::Vector3& translation, const vecmath::Quat& rotation,
                        const vecmath::Vector3& scale);

// new TRSRTransformation(translation, null, null, null): identity with a translation column.
Matrix4 translation_only(const vecmath::Vector3& translation);

// a.compose(b): returns the other operand untouched when one is exactly the identity.
Matrix4 compose(const Matrix4& a, const Matrix4& b);

// TRSRTransformation.blockCenterToCorner: T(0.5)·M·T(-0.5) unless M is exactly the identity.
Matrix4 block_center_to_corner(const Matrix4& m);

// A TRSRTransformation's parts: M = T(translation)·L·S·R (trsr_slerp.cpp).
struct Components {
    vecmath::Vector3 translation{};
    vecmath::Quat left{0, 0, 0, 1};
    vecmath::Vector3 scale{1, 1, 1};
    vecmath::Quat right{0, 0, 0, 1};
};

// genCheck() on a transformation made from a matrix: toAffine, then svdDecompose.
Components decompose(const Matrix4& matrix);

// new TRSRTransformation(translation, leftRot, scale, rightRot).getMatrix().
Matrix4 from_all_components(const Components& components);

// The parts of a.slerp(b, progress): translations and scales lerped, rotations slerped.
Components slerp(const Components& from, const Components& to, float progress);

// A TRSRTransformation object: its matrix, and its parts when it was built from them (Forge's
// `full`); otherwise a slerp decomposes the matrix.
struct Transformation {
    Matrix4 matrix{};
    std::optional<Components> components;

    Components parts() const { return components ? *components : decompose(matrix); }
};

// MBJointClip.apply(t) as the object Forge returns (transform.cpp): the identity pose with no
// pivot passes every compose() and blockCenterToCorner() shortcut, so Forge returns the
// transformation built from its parts (a rotation without an axis is the all-zero quaternion);
// every other pose is a new matrix.
Transformation pose_transformation(const JointPose& pose);

// MBClip.apply(joint).apply(t) as that object; a joint the clip does not animate is Forge's
// static identity (decomposed from its matrix).
EvalResult<Transformation> clip_joint_transformation(const Clip& clip, std::string_view joint,
                                                     float t);

}  // namespace armlint::trsr
