// vecmath 1.5.2's Matrix4f / Quat4f arithmetic, entry for entry. Full multiplications are
// never shortcut: 0 * NaN and 0 * Infinity are what spread a non-finite sample over the whole
// matrix (forge-behaviour.md, "Non-finite samples"), and the sums decide signed zeros.
#include <cmath>

#include "matrix_ops.hpp"

namespace armlint::vecmath {

Matrix4 zero() {
    return Matrix4{};
}

Matrix4 identity() {
    Matrix4 m{};
    m[0] = m[5] = m[10] = m[15] = 1.0f;
    return m;
}

Matrix4 multiply(const Matrix4& a, const Matrix4& b) {
    Matrix4 result{};
    for (int row = 0; row < 4; ++row) {
        for (int column = 0; column < 4; ++column) {
            const float* a_row = &a[static_cast<std::size_t>(row * 4)];
            // Left to right, one rounding per operation, exactly as Matrix4f.mul writes it.
            float sum = a_row[0] * b[static_cast<std::size_t>(column)];
            sum = sum + a_row[1] * b[static_cast<std::size_t>(4 + column)];
            sum = sum + a_row[2] * b[static_cast<std::size_t>(8 + column)];
            sum = sum + a_row[3] * b[static_cast<std::size_t>(12 + column)];
            result[static_cast<std::size_t>(row * 4 + column)] = sum;
        }
    }
    return result;
}

bool equals(const Matrix4& a, const Matrix4& b) {
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (!(a[i] == b[i])) return false;
    }
    return true;
}

void scale_entries(Matrix4& m, float factor) {
    for (float& entry : m)
        entry *= factor;
}

void add_entries(Matrix4& m, const Matrix4& b) {
    for (std::size_t i = 0; i < m.size(); ++i)
        m[i] += b[i];
}

Quat quat_from_axis_angle(const Vector3& axis, float angle_radians) {
    // The squared length is summed in float, only the square root is taken in double, and
    // the comparison with EPS = 1e-6 happens in double.
    float squared = axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2];
    float length = static_cast<float>(std::sqrt(static_cast<double>(squared)));
    if (static_cast<double>(length) < 1e-6) return Quat{};  // the angle is silently dropped
    float inverse_length = 1.0f / length;
    double half_angle = static_cast<double>(angle_radians) / 2.0;
    float sin_half = static_cast<float>(std::sin(half_angle));
    Quat q;
    q.w = static_cast<float>(std::cos(half_angle));
    q.x = axis[0] * inverse_length * sin_half;
    q.y = axis[1] * inverse_length * sin_half;
    q.z = axis[2] * inverse_length * sin_half;
    return q;
}

Matrix4 rotation_matrix(const Quat& q) {
    Matrix4 m{};
    m[0] = 1.0f - 2.0f * q.y * q.y - 2.0f * q.z * q.z;
    m[4] = 2.0f * (q.x * q.y + q.w * q.z);
    m[8] = 2.0f * (q.x * q.z - q.w * q.y);

    m[1] = 2.0f * (q.x * q.y - q.w * q.z);
    m[5] = 1.0f - 2.0f * q.x * q.x - 2.0f * q.z * q.z;
    m[9] = 2.0f * (q.y * q.z + q.w * q.x);

    m[2] = 2.0f * (q.x * q.z + q.w * q.y);
    m[6] = 2.0f * (q.y * q.z - q.w * q.x);
    m[10] = 1.0f - 2.0f * q.x * q.x - 2.0f * q.y * q.y;

    m[15] = 1.0f;
    return m;
}

}  // namespace armlint::vecmath
