// SPDX-License-Identifier: MIT
// Rotations (source document sections 10, 12, 13, 14): axis-angle, rotating points, matrices,
// from-to and look-at construction, comparison (angle_between, same_rotation), swing-twist.
// Integrating an angular velocity and random rotations are in interpolation.hpp.
// Conventions as in quat.hpp: radians, right-hand rule, p -> q p q^-1, a * b applies b first,
// q and -q the same rotation.
#pragma once

#include <cmath>
#include <limits>
#include <optional>

#include "detail/config.hpp"
#include "mat3.hpp"
#include "mat4.hpp"
#include "quat.hpp"
#include "vec3.hpp"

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

/// The rotation by angle_rad about axis (section 12: cos(θ/2) + û sin(θ/2)). Any non-zero axis is
/// normalized inside; a zero axis gives the identity. NaN in, NaN out (all four components).
template <class T>
quat<T> from_axis_angle(const vec3<T>& axis, T angle_rad) noexcept {
    if (detail::has_nan(axis) || detail::is_nan(angle_rad)) return detail::nan_quat<T>();
    const vec3<T> u = normalize(axis);
    if (u == vec3<T>{}) return {};
    const T h = angle_rad / T(2);
    return {u * std::sin(h), std::cos(h)};
}

/// q v q^-1 for a unit q, in the fast form t = 2 (u × v), v' = v + w t + u × t (u = vector(q)):
/// 15 multiplies and 15 adds. For a non-unit q it is v + |q|² (q̂ v q̂^-1 - v), neither the rotation
/// nor a scaled rotation; use rotate_sandwich() for the document's formula with any non-zero q.
/// Finite for every |v| <= max / 4 (the intermediate 2 (u × v) is the first to overflow).
template <class T>
constexpr vec3<T> rotate(const quat<T>& unit_q, const vec3<T>& v) noexcept {
    const vec3<T> u{unit_q.x, unit_q.y, unit_q.z};
    const vec3<T> t = T(2) * cross(u, v);
    return v + unit_q.w * t + cross(u, t);
}

/// Section 13 as written: the vector part of q (0, v) q^-1, valid for any non-zero q (not only
/// unit): two Hamilton products and an inverse. A zero q gives NaN.
template <class T>
constexpr vec3<T> rotate_sandwich(const quat<T>& q_any, const vec3<T>& v) noexcept {
    // An exact power-of-two rescaling changes nothing but keeps q^-1 finite for subnormal q.
    const quat<T> q = q_any * detail::square_scale(detail::max_abs(q_any));
    return vector(q * quat<T>::pure(v) * inverse(q));
}

/// Rotates point about center (section 13): center + rotate(q, point - center). unit_q unit.
template <class T>
constexpr vec3<T> rotate_about(const quat<T>& unit_q, const vec3<T>& point, const vec3<T>& center) noexcept {
    return center + rotate(unit_q, point - center);
}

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
    const T nk = length_squared(q * k);
    return {k, (nk == T(0) || is_inf(nk)) ? quiet_nan<T>() : T(2) / nk};
}
}  // namespace detail

/// The rotation matrix of p -> q p q^-1, column-major, so to_mat3(q) * v == rotate(q, v).
/// Built with 2 / |q|², so any non-zero finite q (drift, or any magnitude) gives the rotation of
/// q / |q|; a zero, infinite or NaN quaternion gives an all-NaN matrix.
template <class T>
HAMILTON_DETAIL_INLINE constexpr mat3<T> to_mat3(const quat<T>& q) noexcept {
    // The common case, |q|² within near_unit of 1: no division. Otherwise the scale comes from out
    // of line (one call, two T in registers), and the same 9-sum formula builds the matrix.
    const T n = length_squared(q);
    if (detail::is_near_unit(n)) return detail::scaled_rotation_matrix(q, detail::near_unit_two_over(n));
    const detail::rotation_scale<T> r = detail::to_mat3_scale(q);
    return detail::scaled_rotation_matrix(q * r.k, r.s);
}

/// The 4×4 rigid transform rotating by q (as to_mat3) and then translating by translation.
template <class T>
HAMILTON_DETAIL_INLINE constexpr mat4<T> to_mat4(const quat<T>& q, const vec3<T>& translation = {}) noexcept {
    return mat4<T>(to_mat3(q), translation);
}

/// The rotation by `angle` radians about the unit vector `axis`; what to_axis_angle() returns.
template <class T>
struct axis_angle {
    vec3<T> axis{T(1), T(0), T(0)};
    T angle{0};
};

/// The axis and angle of q (section 14, with the divisor corrected to |(x, y, z)|): angle =
/// 2 atan2(|(x, y, z)|, w) in [0, π], axis = (x, y, z) / |(x, y, z)|, both taken from -q when w < 0
/// so the angle never exceeds π. Any non-zero q (the scale cancels). A q with zero vector part
/// (the identity, any real q, and the zero quaternion) gives angle 0 and axis +x. NaN in, NaN out.
template <class T>
axis_angle<T> to_axis_angle(const quat<T>& q) noexcept {
    if (detail::has_nan(q)) return {detail::nan_vec3<T>(), detail::quiet_nan<T>()};
    // An exact power-of-two rescaling, so |(x, y, z)| cannot overflow for a q near the top of the range.
    const quat<T> qs = q * detail::square_scale(detail::max_abs(q));
    // q and -q are the same rotation: use the one with w >= 0, so θ/2 = atan2(s, w) is in [0, π/2].
    const bool flip = qs.w < T(0);
    const vec3<T> v = flip ? -vector(qs) : vector(qs);
    const T w = flip ? -qs.w : qs.w;
    const T s = length(v);
    if (s == T(0)) return {};
    // atan2 and not acos(w) or asin(s): acos(w) has an absolute error of sqrt(ε) near w = 1 (a 1e-7 rad
    // rotation in float has w == 1 exactly), asin(s) loses digits near s = 1; atan2 of the two is
    // accurate to a few ulps at every angle, and needs no |q| = 1.
    return {normalize(v), T(2) * std::atan2(s, w)};
}

namespace detail {
// Shepperd's method for a matrix whose columns are orthonormal (up to drift): of 4w², 4x², 4y², 4z²
// (each 1 ± the diagonal entries), take the largest, t >= 1, and the other three components from
// off-diagonal sums or differences, with no cancellation at any angle. The trace-only formula
// w = sqrt(1 + trace) / 2 divides by w -> 0 near a half turn instead. With t = 4c² for the chosen
// component c, the textbook form c = sqrt(t) / 2, others = sum / (4c) is (t, sums) / (4c), so it is
// (t, sums) normalized: one sqrt and the normalize's divisions, no separate sqrt(t) and 1 / (4c).
// Returns a unit quaternion with w >= 0.
template <class T>
HAMILTON_DETAIL_INLINE quat<T> shepperd(const mat3<T>& m) noexcept {
    const T m00 = m(0, 0), m11 = m(1, 1), m22 = m(2, 2);
    const T tw = T(1) + m00 + m11 + m22;
    const T tx = T(1) + m00 - m11 - m22;
    const T ty = T(1) - m00 + m11 - m22;
    const T tz = T(1) - m00 - m11 + m22;
    const T s01 = m(0, 1) + m(1, 0), s02 = m(0, 2) + m(2, 0), s12 = m(1, 2) + m(2, 1);
    const T d21 = m(2, 1) - m(1, 2), d02 = m(0, 2) - m(2, 0), d10 = m(1, 0) - m(0, 1);
    // The largest of tw, tx, ty, tz (the first on ties), chosen by selects, not branches: which one
    // wins varies from matrix to matrix, and a mispredicted branch costs more than the four candidates.
    const auto ge = [](T a, T b) { return static_cast<unsigned>(a >= b); };  // 0 or 1, no short circuit
    const bool pw = (ge(tw, tx) & ge(tw, ty) & ge(tw, tz)) != 0;
    const bool px = (static_cast<unsigned>(!pw) & ge(tx, ty) & ge(tx, tz)) != 0;
    const bool py = (static_cast<unsigned>(!pw) & static_cast<unsigned>(!px) & ge(ty, tz)) != 0;
    const quat<T> c{pw ? d21 : px ? tx : py ? s01 : s02, pw ? d02 : px ? s01 : py ? ty : s12,
                    pw ? d10 : px ? s02 : py ? s12 : tz, pw ? tw : px ? d21 : py ? d02 : d10};
    const quat<T> q = normalize(c);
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

// try_from_mat3 for any other m: each column normalized first (scaled model matrices, drift), with
// the range guard of try_from_mat3_guarded for zero, non-finite or extreme columns.
template <class T>
HAMILTON_DETAIL_COLD std::optional<quat<T>> try_from_mat3_scaled(const mat3<T>& m) noexcept {
    const vec3<T> a0 = m.column(0), a1 = m.column(1), a2 = m.column(2);
    const T n0 = length_squared(a0), n1 = length_squared(a1), n2 = length_squared(a2);
    if (squares_in_range(n0) && squares_in_range(n1) && squares_in_range(n2)) {
        const mat3<T> u{a0 / std::sqrt(n0), a1 / std::sqrt(n1), a2 / std::sqrt(n2)};
        if (!(determinant(u) > T(0))) return std::nullopt;
        return shepperd(u);
    }
    return try_from_mat3_guarded(m);
}
}  // namespace detail

/// The unit quaternion (w >= 0) of the rotation matrix m, or nothing when m is not a rotation:
/// det(m) <= 0 (a reflection or a singular matrix), a zero column, or a non-finite entry.
/// Unless every |column|² is within sqrt(ε) / 4 of 1 (a rotation matrix to rounding), each column
/// is normalized first, so the linear part of a model matrix with positive scale,
/// m = R * diag(sx, sy, sz), gives R's rotation; a slightly non-orthonormal m (drift) gives a unit
/// quaternion within O(drift) of the right rotation. Shepperd's largest-component method: accurate
/// at every angle, half turns included.
template <class T>
HAMILTON_DETAIL_INLINE std::optional<quat<T>> try_from_mat3(const mat3<T>& m) noexcept {
    // The common case, a rotation matrix to rounding: every |column|² = 1 + d with |d| <= near_unit
    // (so every entry is finite). Shepperd's final normalization removes any common scale, and the
    // rest of d moves the result by O(d): a few ε for a rotation rounded to T (within the accuracy
    // bounds), O(drift) for drift, as documented. The reflection and singularity check stays.
    const T n0 = length_squared(m.column(0)), n1 = length_squared(m.column(1)), n2 = length_squared(m.column(2));
    if (static_cast<unsigned>(detail::is_near_unit(n0)) & static_cast<unsigned>(detail::is_near_unit(n1)) &
        static_cast<unsigned>(detail::is_near_unit(n2))) {
        if (!(determinant(m) > T(0))) return std::nullopt;
        return detail::shepperd(m);
    }
    return detail::try_from_mat3_scaled(m);
}

/// try_from_mat3(m), or a NaN quaternion where that gives nothing (a reflection, a singular or a
/// non-finite m): a reflection is reported, never silently turned into a rotation.
template <class T>
HAMILTON_DETAIL_INLINE quat<T> from_mat3(const mat3<T>& m) noexcept {
    const std::optional<quat<T>> q = try_from_mat3(m);
    return q ? *q : detail::nan_quat<T>();
}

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

/// The shortest-arc rotation taking the direction of u to the direction of v: angle
/// atan2(|u × v|, u · v) about u × v. Any non-zero lengths (both are normalized). Antiparallel
/// inputs (|û × v̂| at rounding level) give the half turn about detail::any_perpendicular(û): u × e,
/// e the coordinate axis least aligned with u. A zero u or v gives the identity; NaN in, NaN out.
/// rotate(from_to(u, v), û) == v̂ to a few ulps at every angle in float, near-parallel and
/// near-antiparallel included.
template <class T>
quat<T> from_to(const vec3<T>& u, const vec3<T>& v) noexcept {
    if (detail::has_nan(u) || detail::has_nan(v)) return detail::nan_quat<T>();
    const vec3<T> a = normalize(u), b = normalize(v);
    if (a == vec3<T>{} || b == vec3<T>{}) return {};
    const T d = dot(a, b);
    const vec3<T> c = detail::cross_rounded(a, b);
    // Up to 90 degrees: (1 + a·b, a × b) / norm is the half-way rotation; 1 + a·b >= 1, no cancellation.
    if (d >= T(0)) return normalize(quat<T>{c, T(1) + d});
    // Beyond 90 degrees 1 + a·b cancels, and the computed a × b drifts off perpendicular to a by
    // rounding relative to |a × b| (so a would land up to ε/|a × b| off b). Instead: a half turn
    // about p (a × b made exactly perpendicular to a: it takes a to -a to rounding), then the short
    // arc from -a to b, computed as above without cancellation. The product is the rotation by the
    // same angle about p, so it is still the shortest arc.
    vec3<T> p = c - dot(c, a) * a;
    const T lp = length(p);
    p = lp > std::numeric_limits<T>::epsilon() ? p / lp : detail::any_perpendicular(a);
    const quat<T> half_turn = quat<T>::pure(p);
    const quat<T> rest{-c, T(1) - d};  // from_to(-a, b) before normalizing: 1 + (-a)·b, (-a) × b
    return normalize(rest * half_turn);
}

/// Which local axis look_rotation() turns onto `forward`. Both keep +Y toward `up`.
enum class look_axis {
    /// Local -Z looks along forward, +X = forward × up is right: the right-handed camera of OpenGL,
    /// glTF and GLM's quatLookAtRH.
    minus_z,
    /// Local +Z looks along forward, +X = up × forward is right: the left-handed convention of Unity's
    /// Quaternion.LookRotation, DirectX and GLM's quatLookAtLH.
    plus_z,
};

/// The rotation turning local `axis` (-Z or +Z) onto forward and local +Y onto up's component
/// perpendicular to forward. Any non-zero lengths. When forward is parallel to up (or up is zero) the
/// roll is undefined: the result is from_to(local forward axis, forward). A zero forward gives the
/// identity; NaN in, NaN out. Always a unit quaternion with w >= 0.
template <class T>
quat<T> look_rotation(const vec3<T>& forward, const vec3<T>& up, look_axis axis) noexcept {
    if (detail::has_nan(forward) || detail::has_nan(up)) return detail::nan_quat<T>();
    const vec3<T> f = normalize(forward);
    if (f == vec3<T>{}) return {};
    const vec3<T> r = detail::cross_rounded(f, up);  // right for minus_z, left for plus_z (times |up|)
    const T lr = length(r);
    if (!(lr > std::numeric_limits<T>::epsilon() * length(up))) {  // also a zero up
        const vec3<T> local_forward{T(0), T(0), axis == look_axis::minus_z ? T(-1) : T(1)};
        const quat<T> q = from_to(local_forward, f);
        return q.w < T(0) ? -q : q;
    }
    const vec3<T> right = r / lr;
    const vec3<T> true_up = detail::cross_rounded(right, f);  // unit: right and f are unit and perpendicular
    if (axis == look_axis::minus_z) return detail::shepperd(mat3<T>{right, true_up, -f});
    return detail::shepperd(mat3<T>{-right, true_up, f});
}

/// The angle in [0, π] of the rotation that takes unit a to unit b (of b a^-1, equally a^-1 b),
/// treating q and -q as the same rotation: 4 atan2(|a - b'|, |a + b'|) with b' = ±b nearest a.
/// a - b' is exact to rounding when a ≈ b' (Sterbenz), so tiny angles keep full relative precision
/// for exactly unit inputs, where 2 acos(|a · b|) returns 0 below about sqrt(ε); inputs normalized
/// in T are unit only to about an ulp, which limits any method to about ε absolute (measured:
/// 0.3 ε rad in float, docs/accuracy.md). NaN in, NaN out.
template <class T>
T angle_between(const quat<T>& unit_a, const quat<T>& unit_b) noexcept {
    const quat<T> b = dot(unit_a, unit_b) < T(0) ? -unit_b : unit_b;
    return T(4) * std::atan2(length(unit_a - b), length(unit_a + b));
}

/// True when unit a and unit b are the same rotation to within tolerance_rad: angle_between(a, b)
/// <= tolerance_rad. q and -q compare equal; a NaN component compares unequal to everything.
template <class T>
bool same_rotation(const quat<T>& unit_a, const quat<T>& unit_b, T tolerance_rad) noexcept {
    return angle_between(unit_a, unit_b) <= tolerance_rad;
}

/// The two factors of swing_twist().
template <class T>
struct swing_twist_parts {
    quat<T> swing;  ///< about an axis perpendicular to the twist axis; applied second
    quat<T> twist;  ///< about the twist axis; applied first
};

/// Splits q into q == swing * twist (twist acts first): twist is the rotation about axis, swing a
/// rotation about an axis perpendicular to it, so swing is the shortest arc from axis to
/// rotate(q, axis) (its w >= 0). twist = normalize(w, projection of q's vector part on the axis);
/// swing = q * conjugate(twist), so the product holds to rounding for any q (a non-unit q's length
/// goes to swing). Any non-zero axis (normalized inside). When the twist is undefined (q is a half
/// turn about an axis perpendicular to axis) or the axis is zero, twist is exactly quat{} and swing
/// is q. NaN in, NaN out.
template <class T>
swing_twist_parts<T> swing_twist(const quat<T>& q, const vec3<T>& axis) noexcept {
    if (detail::has_nan(q) || detail::has_nan(axis)) return {detail::nan_quat<T>(), detail::nan_quat<T>()};
    const vec3<T> a = normalize(axis);
    if (a == vec3<T>{}) return {q, quat<T>{}};
    const quat<T> twist = try_normalize(quat<T>{dot(vector(q), a) * a, q.w}).value_or(quat<T>{});
    return {q * conjugate(twist), twist};
}

}  // namespace hamilton
