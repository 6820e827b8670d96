// TRSRTransformation.slerp as Clips.SlerpClip uses it: each side's matrix is decomposed into
// translation, left rotation, scale and right rotation (genCheck: toAffine, then svdDecompose's
// five Jacobi sweeps and three QR Givens steps, with the fast inverse square root), the parts
// are interpolated (vecmath Tuple3f.interpolate and Quat4f.interpolate) and multiplied back.
// Every step is in float where Forge's code is, in its order of operations; the decomposition
// is approximate, so a slerp of a matrix with itself gives the matrix back only to a few ulps.
#include <cmath>
#include <cstdint>
#include <numbers>
#include <utility>

#include "java_float.hpp"
#include "matrix_ops.hpp"

namespace armlint::trsr {

namespace {

using vecmath::Quat;
using vecmath::Vector3;
using Matrix3 = std::array<float, 9>;  // row-major: m[row * 3 + column]

constexpr float kEps = 1e-6f;

Matrix3 identity3() {
    return {1, 0, 0, 0, 1, 0, 0, 0, 1};
}

// Matrix3f.mul(a, b): each entry a0*b0 + a1*b1 + a2*b2, left to right.
Matrix3 mul3(const Matrix3& a, const Matrix3& b) {
    Matrix3 r{};
    for (std::size_t row = 0; row < 3; ++row) {
        for (std::size_t col = 0; col < 3; ++col) {
            r[row * 3 + col] =
                a[row * 3] * b[col] + a[row * 3 + 1] * b[3 + col] + a[row * 3 + 2] * b[6 + col];
        }
    }
    return r;
}

Matrix3 transpose3(const Matrix3& m) {
    return {m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]};
}

// Matrix3f.set(Quat4f): the rotation part of Matrix4f.set(Quat4f).
Matrix3 matrix3_of(const Quat& q) {
    const Matrix4 m = vecmath::rotation_matrix(q);
    return {m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]};
}

// Quat4f.mul(q1): this = this * q1, w, x and y computed before z is stored.
Quat mul(const Quat& a, const Quat& b) {
    Quat r;
    r.w = a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z;
    r.x = a.w * b.x + b.w * a.x + a.y * b.z - a.z * b.y;
    r.y = a.w * b.y + b.w * a.y - a.x * b.z + a.z * b.x;
    r.z = a.w * b.z + b.w * a.z + a.x * b.y - a.y * b.x;
    return r;
}

// Quat4f.normalize(): 1/sqrt of the float norm, in double, narrowed once.
Quat normalized(Quat q) {
    float norm = q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;
    if (!(norm > 0.0f)) return Quat{};
    norm = 1.0f / static_cast<float>(std::sqrt(static_cast<double>(norm)));
    return {q.x * norm, q.y * norm, q.z * norm, q.w * norm};
}

// Forge's rsqrt: the 0x5f3759df estimate and one Newton step, (f2 * f) * f.
float rsqrt(float f) {
    const float half = 0.5f * f;
    const auto bits = static_cast<std::uint32_t>(java::float_to_int_bits(f));
    const std::uint32_t shifted = static_cast<std::uint32_t>(static_cast<std::int32_t>(bits) >> 1);
    f = std::bit_cast<float>(0x5f3759dfu - shifted);
    f *= 1.5f - half * f * f;
    return f;
}

// Math.max(float, float): NaN wins, +0 beats -0.
float java_max(float a, float b) {
    if (std::isnan(a)) return a;
    if (std::isnan(b)) return b;
    if (a == 0.0f && b == 0.0f) return std::signbit(a) ? b : a;
    return a >= b ? a : b;
}

struct Givens {
    float sh = 0;
    float ch = 0;
};

Givens approx_givens(float a11, float a12, float a22) {
    static const float g = 3.0f + 2.0f * static_cast<float>(std::sqrt(2.0));
    static const float cs = static_cast<float>(std::cos(std::numbers::pi / 8));
    static const float ss = static_cast<float>(std::sin(std::numbers::pi / 8));
    float ch = 2.0f * (a11 - a22);
    float sh = a12;
    const bool b = g * sh * sh < ch * ch;
    const float w = rsqrt(sh * sh + ch * ch);
    ch = b ? w * ch : cs;
    sh = b ? w * sh : ss;
    return {sh, ch};
}

Givens qr_givens(float a1, float a2) {
    const float p = static_cast<float>(std::sqrt(static_cast<double>(a1 * a1 + a2 * a2)));
    float sh = p > kEps ? a2 : 0.0f;
    float ch = std::fabs(a1) + java_max(p, kEps);
    if (a1 < 0) std::swap(sh, ch);
    const float w = rsqrt(ch * ch + sh * sh);
    ch *= w;
    sh *= w;
    return {sh, ch};
}

// One rotation of stepJacobi on the symmetric m, in the plane (i, j): a quaternion about the
// third axis k (Forge negates the y one), applied as m = tᵀ·(m·t).
// The quaternion of a Givens rotation about axis k (Forge negates y), and its component along k.
Quat givens_quat(const Givens& p, std::size_t k, float& axis) {
    Quat qt;
    if (k == 2) {
        qt = {0, 0, p.sh, p.ch};
        axis = qt.z;
    } else if (k == 1) {
        qt = {0, -p.sh, 0, p.ch};
        axis = qt.y;
    } else {
        qt = {p.sh, 0, 0, p.ch};
        axis = qt.x;
    }
    return qt;
}

// The rotation matrix of `qt` in the (i, j) plane about k. Forge writes its off-diagonal term
// with the sign `below` for m[j][i] about z and x (the opposite about y, for its negated y).
Matrix3 givens_matrix(const Quat& qt, float axis, std::size_t i, std::size_t j, std::size_t k,
                      float below) {
    Matrix3 t = identity3();
    t[i * 3 + i] = qt.w * qt.w - axis * axis;
    t[j * 3 + j] = t[i * 3 + i];
    t[j * 3 + i] = k == 1 ? -below * 2.0f * axis * qt.w : below * 2.0f * axis * qt.w;
    t[i * 3 + j] = -t[j * 3 + i];
    t[k * 3 + k] = qt.w * qt.w + axis * axis;
    return t;
}

void jacobi_rotation(Matrix3& m, Quat& ret, std::size_t i, std::size_t j, std::size_t k) {
    const float off_ij = m[i * 3 + j], off_ji = m[j * 3 + i];
    if (!(off_ij * off_ij + off_ji * off_ji > kEps)) return;
    const Givens p = approx_givens(m[i * 3 + i], 0.5f * (off_ij + off_ji), m[j * 3 + j]);
    float axis = 0;  // the quaternion's component along k
    const Quat qt = givens_quat(p, k, axis);
    ret = mul(ret, qt);
    // Forge writes m10 = 2zw and m21 = 2xw, but m20 = -2yw for its negated y.
    Matrix3 t = givens_matrix(qt, axis, i, j, k, 1.0f);
    m = mul3(m, t);
    t = transpose3(t);
    m = mul3(t, m);
}

Quat step_jacobi(Matrix3& m) {
    Quat ret{0, 0, 0, 1};
    jacobi_rotation(m, ret, 0, 1, 2);
    jacobi_rotation(m, ret, 0, 2, 1);
    jacobi_rotation(m, ret, 1, 2, 0);
    return ret;
}

// One QR Givens step of svdDecompose: zeroes b[j][i] against b[i][i], about axis k.
void qr_rotation(Matrix3& b, Quat& u, float& ul, std::size_t i, std::size_t j, std::size_t k) {
    const Givens p = qr_givens(b[i * 3 + i], b[j * 3 + i]);
    float axis = 0;
    const Quat qt = givens_quat(p, k, axis);
    u = mul(u, qt);
    // m10 = -2zw, m20 = 2yw (y negated), m21 = -2xw.
    const Matrix3 t = givens_matrix(qt, axis, i, j, k, -1.0f);
    ul *= t[k * 3 + k];
    b = mul3(t, b);
}

}  // namespace

Components decompose(const Matrix4& matrix) {
    // toAffine: divide by m33 (1 for every joint transform), split linear and translation.
    Matrix4 m = matrix;
    vecmath::scale_entries(m, 1.0f / m[15]);
    Components out;
    out.translation = {m[3], m[7], m[11]};
    const Matrix3 linear = {m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]};
    // svdDecompose: V from five Jacobi sweeps on Mᵀ·M, then U by QR Givens steps on M·V.
    Matrix3 b = mul3(transpose3(linear), linear);
    Quat v{0, 0, 0, 1};
    for (int i = 0; i < 5; ++i)
        v = mul(v, step_jacobi(b));
    v = normalized(v);
    b = mul3(linear, matrix3_of(v));
    Quat u{0, 0, 0, 1};
    float ul = 1.0f;
    qr_rotation(b, u, ul, 0, 1, 2);
    qr_rotation(b, u, ul, 0, 2, 1);
    qr_rotation(b, u, ul, 1, 2, 0);
    ul = 1.0f / ul;
    const float root = static_cast<float>(std::sqrt(static_cast<double>(ul)));
    u = {u.x * root, u.y * root, u.z * root, u.w * root};  // Tuple4f.scale
    out.left = u;
    out.scale = {b[0] * ul, b[4] * ul, b[8] * ul};
    out.right = v;
    return out;
}

Matrix4 from_all_components(const Components& c) {
    // TRSRTransformation.mul: I·L, ·S, ·R, then the translation column is written over.
    Matrix4 result = vecmath::multiply(vecmath::identity(), vecmath::rotation_matrix(c.left));
    Matrix4 scaling = vecmath::identity();
    scaling[0] = c.scale[0];
    scaling[5] = c.scale[1];
    scaling[10] = c.scale[2];
    result = vecmath::multiply(result, scaling);
    result = vecmath::multiply(result, vecmath::rotation_matrix(c.right));
    result[3] = c.translation[0];
    result[7] = c.translation[1];
    result[11] = c.translation[2];
    return result;
}

namespace {

// Tuple3f.interpolate(t1, t2, alpha): (1 - alpha) * a + alpha * b, in float.
Vector3 lerp(const Vector3& a, const Vector3& b, float alpha) {
    Vector3 r{};
    for (std::size_t i = 0; i < 3; ++i)
        r[i] = (1.0f - alpha) * a[i] + alpha * b[i];
    return r;
}

// Quat4f.interpolate(q1, q2, alpha): the dot product in float, the weights in double.
Quat interpolate(Quat q1, const Quat& q2, float alpha) {
    double dot = static_cast<double>(q2.x * q1.x + q2.y * q1.y + q2.z * q1.z + q2.w * q1.w);
    if (dot < 0) {
        q1 = {-q1.x, -q1.y, -q1.z, -q1.w};
        dot = -dot;
    }
    double s1 = 0, s2 = 0;
    const double a = static_cast<double>(alpha);
    if ((1.0 - dot) > 0.000001) {
        const double om = std::acos(dot);
        const double sinom = std::sin(om);
        s1 = std::sin((1.0 - a) * om) / sinom;
        s2 = std::sin(a * om) / sinom;
    } else {
        s1 = 1.0 - a;
        s2 = a;
    }
    auto mix = [&](float x1, float x2) {
        return static_cast<float>(s1 * static_cast<double>(x1) + s2 * static_cast<double>(x2));
    };
    return {mix(q1.x, q2.x), mix(q1.y, q2.y), mix(q1.z, q2.z), mix(q1.w, q2.w)};
}

}  // namespace

Components slerp(const Components& from, const Components& to, float progress) {
    Components out;
    out.translation = lerp(from.translation, to.translation, progress);
    out.left = interpolate(from.left, to.left, progress);
    out.scale = lerp(from.scale, to.scale, progress);
    out.right = interpolate(from.right, to.right, progress);
    return out;
}

}  // namespace armlint::trsr
