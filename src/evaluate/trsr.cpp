// TRSRTransformation as ModelBlockAnimation uses it. The identity shortcuts matter for bits:
// compose() hands back the *other* operand when one side equals the identity (float ==, so
// -0 counts), which is how an identity result keeps -0.0 from the negated origin in its
// translation column (forge-behaviour.md, "Identity shortcuts").
#include "matrix_ops.hpp"

namespace armlint::trsr {

namespace {
void set_translation(Matrix4& m, const vecmath::Vector3& translation) {
    m[3] = translation[0];
    m[7] = translation[1];
    m[11] = translation[2];
}
}  // namespace

bool is_identity(const Matrix4& m) {
    return vecmath::equals(m, vecmath::identity());
}

Matrix4 from_components(const vecmath::Vector3& translation, const vecmath::Quat& rotation,
                        const vecmath::Vector3& scale) {
    // TRSRTransformation.mul: start from identity and really multiply (I·R)·S; the
    // translation is then written over the column, so R and S never touch it.
    Matrix4 result = vecmath::multiply(vecmath::identity(), vecmath::rotation_matrix(rotation));
    Matrix4 scaling = vecmath::identity();
    scaling[0] = scale[0];
    scaling[5] = scale[1];
    scaling[10] = scale[2];
    result = vecmath::multiply(result, scaling);
    set_translation(result, translation);
    return result;
}

Matrix4 translation_only(const vecmath::Vector3& translation) {
    Matrix4 result = vecmath::identity();
    set_translation(result, translation);
    return result;
}

Matrix4 compose(const Matrix4& a, const Matrix4& b) {
    if (is_identity(a)) return b;
    if (is_identity(b)) return a;
    return vecmath::multiply(a, b);
}

Matrix4 block_center_to_corner(const Matrix4& m) {
    if (is_identity(m)) return m;
    Matrix4 shift = translation_only({0.5f, 0.5f, 0.5f});
    Matrix4 result = vecmath::multiply(shift, m);  // ret.mul(tmp, ret)
    shift = translation_only({-0.5f, -0.5f, -0.5f});
    return vecmath::multiply(result, shift);  // ret.mul(tmp)
}

}  // namespace armlint::trsr
