// SPDX-License-Identifier: MIT
// Internal: the machinery behind rotation.hpp: the rotation matrix of a near-unit or rescaled q, Shepperd's method and the
// scaled and guarded from-matrix paths, any_perpendicular.
// (fwd.hpp: how it meets the public header.)
#pragma once

#include <cmath>
#include <limits>
#include <optional>

#include "fp.hpp"
#include "fwd.hpp"
#include "quat_impl.hpp"

namespace hamilton {

namespace detail {
template <class T>
constexpr bool has_nan(const vec3<T>& v) noexcept {
    return is_nan(v.x) || is_nan(v.y) || is_nan(v.z);
}
template <class T>
constexpr vec3<T> nan_vec3() noexcept {
    return {quiet_nan<T>(), quiet_nan<T>(), quiet_nan<T>()};
}
}  // namespace detail

namespace detail {
// |d| <= near_unit<T> (a power of two, at most sqrt(ε) / 4) is what "|q|² = 1 + d is unit to
// rounding" means for the fast paths: then 2 / |q|² = 2 (2 - |q|²) (1 + O(d²)), a relative error
// below ε / 16, and a column of a rotation matrix of length 1 + O(d) needs no normalizing for
// from_mat3's bounds.
template <class T>
inline constexpr T near_unit = pow2<T>(-((std::numeric_limits<T>::digits + 4) / 2));
template <class T>
constexpr bool is_near_unit(T n) noexcept {  // both compares evaluated: no branch; NaN gives false
    return static_cast<bool>(static_cast<unsigned>(n - T(1) <= near_unit<T>) &
                             static_cast<unsigned>(n - T(1) >= -near_unit<T>));
}

// The rotation matrix of q with s = 2 / |q|² given: the 9 products scaled once, as the 9 sums they
// form (GLM's count plus 9 scalings). NaN s gives an all-NaN matrix.
template <class T>
constexpr mat3<T> scaled_rotation_matrix(const quat<T>& q, T s) noexcept {
    const T xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
    const T xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z;
    const T wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
    return {vec3<T>{T(1) - s * (yy + zz), s * (xy + wz), s * (xz - wy)},   // column 0: image of x
            vec3<T>{s * (xy - wz), T(1) - s * (xx + zz), s * (yz + wx)},   // column 1: image of y
            vec3<T>{s * (xz + wy), s * (yz - wx), T(1) - s * (xx + yy)}};  // column 2: image of z
}

// The rotation matrix of q with s = 2 / |q|² given, each product scaled (the cold path's formula,
// whose rounding the accuracy bounds of far-from-unit q were measured with). NaN s: all NaN.
template <class T>
constexpr mat3<T> rotation_matrix(const quat<T>& q, T s) noexcept {
    const T xx = q.x * q.x * s, yy = q.y * q.y * s, zz = q.z * q.z * s;
    const T xy = q.x * q.y * s, xz = q.x * q.z * s, yz = q.y * q.z * s;
    const T wx = q.w * q.x * s, wy = q.w * q.y * s, wz = q.w * q.z * s;
    return {vec3<T>{T(1) - (yy + zz), xy + wz, xz - wy},   // column 0: image of x
            vec3<T>{xy - wz, T(1) - (xx + zz), yz + wx},   // column 1: image of y
            vec3<T>{xz + wy, yz - wx, T(1) - (xx + yy)}};  // column 2: image of z
}

// For |q|² = n = 1 + d with |d| <= near_unit: s = 2 / n as 2 (2 - n) (2 - n is exact, Sterbenz), no
// division.
template <class T>
constexpr T near_unit_two_over(T n) noexcept {
    return T(2) * (T(2) - n);
}

// to_mat3's scale for a q with |q|² not near 1: an exact power-of-two factor k that keeps |k q|² in
// range for every finite q, and s = 2 / |k q|² (NaN for a zero, infinite or NaN q). Two T, so both
// come back in registers and the matrix is built once, in the caller.
template <class T>
struct rotation_scale {
    T k, s;
};
template <class T>
HAMILTON_DETAIL_COLD constexpr rotation_scale<T> to_mat3_scale(const quat<T>& q) noexcept {
    const T n = length_squared(q);
    if (squares_in_range(n)) return {T(1), T(2) / n};
    const T k = square_scale(max_abs(q));
    const T nk = length_squared(scaled(q, k));
    return {k, (is_zero(nk) || is_inf(nk)) ? quiet_nan<T>() : T(2) / nk};
}
}  // namespace detail

namespace detail {
// Shepperd's method for a matrix whose columns are orthonormal (up to drift): of 4w², 4x², 4y², 4z²
// (each 1 ± the diagonal entries), take the largest, t >= 1, and the other three components from
// off-diagonal sums or differences, with no cancellation at any angle. The trace-only formula
// w = sqrt(1 + trace) / 2 divides by w -> 0 near a half turn instead. With t = 4c² for the chosen
// component c, the textbook form c = sqrt(t) / 2, others = sum / (4c) is (t, sums) / (4c), so it is
// (t, sums) normalized: one sqrt and the normalize's divisions, no separate sqrt(t) and 1 / (4c).
// Returns a unit quaternion with w >= 0.
// No branch at all: which candidate wins, and whether the result is negated, vary from matrix to
// matrix, and a mispredicted branch costs more than the arithmetic below (GLM's quat_cast, a
// four-way branch, goes from 3-4 ns to 12-17 ns a matrix once its inputs no longer repeat).
template <class T>
HAMILTON_DETAIL_INLINE quat<T> shepperd(const mat3<T>& m) noexcept {
    const T m00 = m(0, 0), m11 = m(1, 1), m22 = m(2, 2);
    const T tw = T(1) + m00 + m11 + m22;
    const T tx = T(1) + m00 - m11 - m22;
    const T ty = T(1) - m00 + m11 - m22;
    const T tz = T(1) - m00 - m11 + m22;
    const T s01 = m(0, 1) + m(1, 0), s02 = m(0, 2) + m(2, 0), s12 = m(1, 2) + m(2, 1);
    const T d21 = m(2, 1) - m(1, 2), d02 = m(0, 2) - m(2, 0), d10 = m(1, 0) - m(0, 1);
    // The largest of tw, tx, ty, tz (the first on ties) as four weights, exactly one of them 1 and
    // the others 0, and the candidate as their weighted sum: every entry is finite here, so the
    // products by 0 and 1 are exact and the sum is the chosen candidate (up to the sign of a zero).
    const auto ge = [](T a, T b) { return static_cast<unsigned>(a >= b); };  // 0 or 1, no short circuit
    const unsigned pw = ge(tw, tx) & ge(tw, ty) & ge(tw, tz);
    const unsigned px = (pw ^ 1u) & ge(tx, ty) & ge(tx, tz);
    const unsigned py = (pw ^ 1u) & (px ^ 1u) & ge(ty, tz);
    const unsigned pz = (pw | px | py) ^ 1u;
    const T fw = static_cast<T>(static_cast<int>(pw)), fx = static_cast<T>(static_cast<int>(px));
    const T fy = static_cast<T>(static_cast<int>(py)), fz = static_cast<T>(static_cast<int>(pz));
    const quat<T> c{fw * d21 + fx * tx + fy * s01 + fz * s02, fw * d02 + fx * s01 + fy * ty + fz * s12,
                    fw * d10 + fx * s02 + fy * s12 + fz * tz, fw * tw + fx * d21 + fy * d02 + fz * d10};
    // c / |c| with w >= 0: the divisor takes the sign of c.w (a select, or 1 - 2 (c.w < 0), becomes a
    // branch with g++). The four t sum to 4, so the chosen t >= 1 and 1 <= |c|² <= 64: in range, and
    // this is normalize(c) without its guard, negated where c.w < 0.
    const T len = std::copysign(std::sqrt(length_squared(c)), c.w);
    return {c.x / len, c.y / len, c.z / len, c.w / len};
}

// try_from_mat3 where a column's |c|² is out of squares_in_range: a zero, non-finite or extreme
// column. A separate function, so the common-case fast path stays small.
template <class T>
std::optional<quat<T>> try_from_mat3_guarded(const mat3<T>& m) noexcept {
    for (T e : m.data)
        if (is_nan(e) || is_inf(e)) return std::nullopt;
    const vec3<T> c0 = normalize(m.column(0)), c1 = normalize(m.column(1)), c2 = normalize(m.column(2));
    const mat3<T> n{c0, c1, c2};
    if (!greater(determinant(n), T(0))) return std::nullopt;  // also catches a zero column
    return shepperd(n);
}

// try_from_mat3 for any other m: each column normalized first (scaled model matrices, drift), with
// the range guard of try_from_mat3_guarded for zero, non-finite or extreme columns.
template <class T>
HAMILTON_DETAIL_COLD std::optional<quat<T>> try_from_mat3_scaled(const mat3<T>& m) noexcept {
    const vec3<T> a0 = m.column(0), a1 = m.column(1), a2 = m.column(2);
    const T n0 = length_squared(a0), n1 = length_squared(a1), n2 = length_squared(a2);
    if (squares_in_range(n0) && squares_in_range(n1) && squares_in_range(n2)) {
        const mat3<T> u{a0 / std::sqrt(n0), a1 / std::sqrt(n1), a2 / std::sqrt(n2)};
        if (!greater(determinant(u), T(0))) return std::nullopt;
        return shepperd(u);
    }
    return try_from_mat3_guarded(m);
}
}  // namespace detail

namespace detail {
// A unit vector perpendicular to the unit vector u: u × e, normalized, where e is the coordinate
// axis least aligned with u (the first of x, y, z on ties), so |u × e| >= sqrt(2/3).
template <class T>
vec3<T> any_perpendicular(const vec3<T>& u) noexcept {
    const T ax = abs(u.x), ay = abs(u.y), az = abs(u.z);
    if (ax <= ay && ax <= az) return normalize(vec3<T>{T(0), u.z, -u.y});  // u × x
    if (ay <= az) return normalize(vec3<T>{-u.z, T(0), u.x});             // u × y
    return normalize(vec3<T>{u.y, -u.x, T(0)});                             // u × z
}
}  // namespace detail

}  // namespace hamilton
