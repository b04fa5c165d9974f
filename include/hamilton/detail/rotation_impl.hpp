// SPDX-License-Identifier: MIT
// Internal: the machinery behind rotation.hpp: the rotation matrix of a scaled q, Shepperd's method and the guarded from-matrix path, any_perpendicular.
// The public header includes it first; it declares the class templates it works on, and its
// templates reach the public functions by argument-dependent lookup.
#pragma once

#include <cmath>
#include <optional>

#include "fp.hpp"
#include "quat_impl.hpp"

namespace hamilton {

template <class T>
struct vec3;
template <class T>
struct quat;
template <class T>
struct mat3;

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
// The rotation matrix of q with s = 2 / |q|² given (NaN s gives an all-NaN matrix).
template <class T>
constexpr mat3<T> rotation_matrix(const quat<T>& q, T s) noexcept {
    const T xx = q.x * q.x * s, yy = q.y * q.y * s, zz = q.z * q.z * s;
    const T xy = q.x * q.y * s, xz = q.x * q.z * s, yz = q.y * q.z * s;
    const T wx = q.w * q.x * s, wy = q.w * q.y * s, wz = q.w * q.z * s;
    return {vec3<T>{T(1) - (yy + zz), xy + wz, xz - wy},   // column 0: image of x
            vec3<T>{xy - wz, T(1) - (xx + zz), yz + wx},   // column 1: image of y
            vec3<T>{xz + wy, yz - wx, T(1) - (xx + yy)}};  // column 2: image of z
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
template <class T>
quat<T> shepperd(const mat3<T>& m) noexcept {
    const T m00 = m(0, 0), m11 = m(1, 1), m22 = m(2, 2);
    const T tw = T(1) + m00 + m11 + m22;
    const T tx = T(1) + m00 - m11 - m22;
    const T ty = T(1) - m00 + m11 - m22;
    const T tz = T(1) - m00 - m11 + m22;
    quat<T> q;
    if (tw >= tx && tw >= ty && tw >= tz)
        q = {m(2, 1) - m(1, 2), m(0, 2) - m(2, 0), m(1, 0) - m(0, 1), tw};
    else if (tx >= ty && tx >= tz)
        q = {tx, m(0, 1) + m(1, 0), m(0, 2) + m(2, 0), m(2, 1) - m(1, 2)};
    else if (ty >= tz)
        q = {m(0, 1) + m(1, 0), ty, m(1, 2) + m(2, 1), m(0, 2) - m(2, 0)};
    else
        q = {m(0, 2) + m(2, 0), m(1, 2) + m(2, 1), tz, m(1, 0) - m(0, 1)};
    q = normalize(q);
    return q.w < T(0) ? -q : q;
}

// try_from_mat3 where a column's |c|² is out of squares_in_range: a zero, non-finite or extreme
// column. A separate function, so the common-case fast path stays small.
template <class T>
std::optional<quat<T>> try_from_mat3_guarded(const mat3<T>& m) noexcept {
    for (T e : m.data)
        if (is_nan(e) || is_inf(e)) return std::nullopt;
    const vec3<T> c0 = normalize(m.column(0)), c1 = normalize(m.column(1)), c2 = normalize(m.column(2));
    const mat3<T> n{c0, c1, c2};
    if (!(determinant(n) > T(0))) return std::nullopt;  // also catches a zero column
    return shepperd(n);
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
