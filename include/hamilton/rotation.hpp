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
#include <type_traits>

#include "detail/fp.hpp"
#include "detail/traits.hpp"
#include "functions.hpp"
#include "mat3.hpp"
#include "mat4.hpp"
#include "quat.hpp"
#include "vec3.hpp"
#include "detail/rotate_terms.hpp"
#include "detail/rotation_impl.hpp"

namespace hamilton {

/// The rotation by angle_rad about axis (section 12: cos(θ/2) + û sin(θ/2)). Any non-zero axis is
/// normalized inside; a zero axis gives the identity. NaN in, NaN out (all four components).
/// angle_rad may be any arithmetic type (converted to T).
template <class T, class S, detail::if_arithmetic<S> = 0>
quat<T> from_axis_angle(const vec3<T>& axis, S angle_rad) noexcept {
    const T theta = static_cast<T>(angle_rad);
    if (detail::has_nan(axis) || detail::is_nan(theta)) return detail::nan_quat<T>();
    const vec3<T> u = normalize(axis);
    if (u == vec3<T>{}) return {};
    const T h = detail::trig_angle(theta / T(2));
    return {u * std::sin(h), std::cos(h)};
}

/// q v q^-1 for a unit q, in the fast form t = 2 (u × v), v' = v + w t + u × t (u = vector_part(q)):
/// 15 multiplies and 15 adds; where the target announces FMA, explicit fused multiply-adds in one
/// fixed order (detail/rotate_terms.hpp), so every copy, rotate(-q, v) included, gives the same bits
/// (constant evaluation rounds every product). The rotate contract (shared by every rotate and rotate_about here and
/// in batch.hpp): unit_q must be unit (|‖q‖² - 1| <= 64 ε_float for every T, HAMILTON_ASSERT-checked;
/// NaN passes).
/// For a non-unit q it would be v + |q|² (q̂ v q̂^-1 - v), neither the rotation nor a scaled
/// rotation; rotate_sandwich() is the form for any non-zero q.
/// Finite for every |v| <= max / 4 (the intermediate 2 (u × v) is the first to overflow).
template <class T>
constexpr vec3<T> rotate(const quat<T>& unit_q, const vec3<T>& v) noexcept {
    HAMILTON_ASSERT(detail::is_unit_quat(unit_q));
#if HAMILTON_DETAIL_FMA
    if constexpr (detail::rotate_fused_for<T>) {
        if (!__builtin_is_constant_evaluated()) {
            vec3<T> r;
            detail::rotate_terms_fused<T>(unit_q.x, unit_q.y, unit_q.z, unit_q.w, v.x, v.y, v.z, r.x, r.y, r.z);
            return r;
        }
    }
#endif
    // detail::rotate_terms_rounded's operations (the same bits, test_batch), in vec3 form: clang -O2
    // packs it with fewer moves and shuffles (1 Ki float loop: 2.50 ns against 2.68).
    const vec3<T> u{unit_q.x, unit_q.y, unit_q.z};
    const vec3<T> t = T(2) * cross(u, v);
    return v + unit_q.w * t + cross(u, t);
}

/// Section 13 as written: the vector part of q (0, v) q^-1, valid for any non-zero q (not only
/// unit): two Hamilton products and an inverse. A zero q gives NaN.
template <class T>
constexpr vec3<T> rotate_sandwich(const quat<T>& q_any, const vec3<T>& v) noexcept {
    // An exact power-of-two rescaling changes nothing but keeps q^-1 finite for subnormal q.
    const quat<T> q = detail::scaled(q_any, detail::square_scale(detail::max_abs(q_any)));
    return vector_part(q * quat<T>::pure(v) * inverse(q));
}

/// Rotates point about center (section 13): center + rotate(unit_q, point - center). The argument
/// order (q, center, point) is the batch form's rotate_about(q, center, in, out, n) (0.1.0 took
/// (q, point, center)). unit_q as rotate().
template <class T>
constexpr vec3<T> rotate_about(const quat<T>& unit_q, const vec3<T>& center, const vec3<T>& point) noexcept {
    return center + rotate(unit_q, point - center);
}

/// The rotation matrix of p -> q p q^-1, column-major, so to_mat3(q) * v == rotate(q, v).
/// Built with 2 / |q|², so any non-zero finite q (drift, or any magnitude) gives the rotation of
/// q / |q|; a zero, infinite or NaN quaternion gives an all-NaN matrix.
template <class T>
HAMILTON_DETAIL_INLINE constexpr mat3<T> to_mat3(const quat<T>& q) noexcept {
    // The common case, |q|² within near_unit of 1: no division; in vector lanes where they pay.
#if HAMILTON_DETAIL_MAT3_LANES
    if constexpr (detail::mat3_lanes_for<T>) {
        if (!__builtin_is_constant_evaluated()) return detail::to_mat3_lanes(q);
    } else if constexpr (detail::mat3_pairs_for<T>) {
        if (!__builtin_is_constant_evaluated()) return detail::to_mat3_pairs(q);
    }
#endif
    return detail::to_mat3_scalar(q);
}

/// The 4×4 rigid transform rotating by q (as to_mat3) and then translating by translation.
template <class T>
HAMILTON_DETAIL_INLINE constexpr mat4<T> to_mat4(const quat<T>& q, const vec3<T>& translation = {}) noexcept {
#if HAMILTON_DETAIL_MAT3_LANES
    if constexpr (detail::mat3_lanes_for<T>) {
        if (!__builtin_is_constant_evaluated()) return detail::to_mat4_lanes(q, translation);
    } else if constexpr (detail::mat3_pairs_for<T>) {
        if (!__builtin_is_constant_evaluated()) return detail::to_mat4_pairs(q, translation);
    }
#endif
    return mat4<T>(to_mat3(q), translation);  // to_mat3's bits, in every build
}

/// The rotation by `angle` radians about the unit vector `axis`; what to_axis_angle() returns.
template <class T>
struct axis_angle {
    /// The unit rotation axis.
    vec3<T> axis{T(1), T(0), T(0)};
    /// The angle in radians.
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
    const quat<T> qs = detail::scaled(q, detail::square_scale(detail::max_abs(q)));
    // q and -q are the same rotation: use the one with w >= 0, so θ/2 = atan2(s, w) is in [0, π/2].
    const bool flip = qs.w < T(0);
    const vec3<T> v = flip ? -vector_part(qs) : vector_part(qs);
    const T w = flip ? -qs.w : qs.w;
    const T s = length(v);
    if (detail::is_zero(s)) return {};
    // atan2 and not acos(w) or asin(s): acos(w) has an absolute error of sqrt(ε) near w = 1 (a 1e-7 rad
    // rotation in float has w == 1 exactly), asin(s) loses digits near s = 1; atan2 of the two is
    // accurate to a few ulps at every angle, and needs no |q| = 1.
    return {normalize(v), T(2) * std::atan2(s, w)};
}

/// The unit quaternion (w >= 0) of the rotation matrix m, or nothing when m is not a rotation:
/// det(m) <= 0 (a reflection or a singular matrix), a zero column, or a non-finite entry.
/// Unless every |column|² is within sqrt(ε) / 4 of 1 (a rotation matrix to rounding), each column
/// is normalized first, so the linear part of a model matrix with positive scale,
/// m = R * diag(sx, sy, sz), gives R's rotation; a slightly non-orthonormal m (drift) gives a unit
/// quaternion within O(drift) of the right rotation. Shepperd's largest-component method: accurate
/// at every angle, half turns included.
template <class T>
HAMILTON_DETAIL_INLINE std::optional<quat<T>> try_from_mat3(const mat3<T>& m) noexcept {
    // The common case, a rotation matrix to rounding with det(m) > 0, is one test; everything else
    // (a reflection, drift or scale, a zero or non-finite column) is decided out of line.
    if (detail::rotation_to_rounding(m)) return detail::shepperd(m);
    return detail::try_from_mat3_cold(m);
}

/// try_from_mat3(m), or a NaN quaternion where that gives nothing (a reflection, a singular or a
/// non-finite m): a reflection is reported, never silently turned into a rotation.
template <class T>
HAMILTON_DETAIL_INLINE quat<T> from_mat3(const mat3<T>& m) noexcept {
#if defined(__clang__)
    if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) return detail::from_mat3_joined(m);
#endif
    if (detail::rotation_to_rounding(m)) return detail::shepperd(m);
    return detail::from_mat3_cold(m);
}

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
    // An infinite, huge or tiny up is normalized first, so it keeps its direction (its cross product
    // would overflow to inf or underflow to 0); any other up is used as given, which rounds once less.
    const T mu = detail::max_abs(up.x, up.y, up.z);
    const bool rescale = mu > detail::square_range<T>::limit || mu < T(1) / detail::square_range<T>::limit;
    const vec3<T> u = rescale ? normalize(up) : up;
    const vec3<T> r = detail::cross_rounded(f, u);  // right for minus_z, left for plus_z (times |u|)
    const T lr = length(r);
    if (!detail::greater(lr, std::numeric_limits<T>::epsilon() * length(u))) {  // also a zero up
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
    HAMILTON_ASSERT(detail::is_unit_quat(unit_a) && detail::is_unit_quat(unit_b));
    const quat<T> b = dot(unit_a, unit_b) < T(0) ? -unit_b : unit_b;
    return T(4) * std::atan2(length(unit_a - b), length(unit_a + b));
}

/// True when unit a and unit b are the same rotation to within tolerance_rad: angle_between(a, b)
/// <= tolerance_rad. q and -q compare equal; a NaN component compares unequal to everything.
template <class T, class S, detail::if_arithmetic<S> = 0>
bool same_rotation(const quat<T>& unit_a, const quat<T>& unit_b, S tolerance_rad) noexcept {
    const T angle = angle_between(unit_a, unit_b), tol = static_cast<T>(tolerance_rad);
    // NaN read from the bits: under -ffinite-math-only NaN <= x may come out true.
    return !detail::is_nan(angle) && !detail::is_nan(tol) && angle <= tol;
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
    const quat<T> twist = try_normalize(quat<T>{dot(vector_part(q), a) * a, q.w}).value_or(quat<T>{});
    return {q * conjugate(twist), twist};
}

/// The representative of q's rotation with w >= 0: q when w > 0, -q when w < 0; when w is ±0, the
/// sign that makes the first nonzero of x, y, z positive. Zero components keep their sign bits as
/// negation leaves them, so canonical(q) and canonical(-q) are bitwise identical for every q
/// without NaN (w = -0 counts as w >= 0). The zero quaternion is returned as given; a NaN component
/// gives a NaN quaternion.
template <class T>
constexpr quat<T> canonical(const quat<T>& q) noexcept {
    if (detail::has_nan(q)) return detail::nan_quat<T>();
    if (q.w > T(0)) return q;
    if (q.w < T(0)) return -q;
    const T first = !detail::is_zero(q.x) ? q.x : !detail::is_zero(q.y) ? q.y : q.z;
    return first < T(0) ? -q : q;
}

/// The rotation by |v| radians about v / |v| (right-hand rule): (sin(|v|/2) v / |v|, cos(|v|/2)),
/// the exponential map of rotations (scipy's from_rotvec). Any length; |v| > π wraps around.
/// The zero vector gives the identity exactly; tiny |v| keeps full relative precision in x, y, z
/// (no 0/0: sin(θ/2)/θ by its series below 2^(-digits/4)). NaN or infinite in, NaN out.
template <class T>
quat<T> from_rotation_vector(const vec3<T>& rotation_vector) noexcept {
    const vec3<T>& v = rotation_vector;
    if (detail::has_nan(v) || detail::is_inf(detail::max_abs(v.x, v.y, v.z))) return detail::nan_quat<T>();
    const T theta = length(v);
    const T h = theta / T(2);
    // sin(θ/2)/θ = sinc(θ/2)/2 below θ = 1 (series near 0). Above, v̂ sin(θ/2) with v̂ = normalize(v):
    // sin(θ/2) / θ would be subnormal for a huge θ (and 0 under fast math's flush-to-zero).
    if (theta < T(1)) return {v * (detail::sinc(h) / T(2)), std::cos(h)};
    const T a = detail::trig_angle(h);
    return {normalize(v) * std::sin(a), std::cos(a)};
}

/// The rotation vector angle · axis of q with the angle in [0, π] (the logarithm map; scipy's
/// as_rotvec): 2 atan2(|(x, y, z)|, w) (x, y, z) / |(x, y, z)| of canonical(q), so q and -q give
/// bitwise the same vector and a half turn (w = 0) points along canonical's positive first
/// component. Any non-zero q (the scale cancels; an exact power-of-two rescaling keeps huge and
/// tiny q accurate). Full relative precision for tiny angles: atan2(s, w) / s is 1 / w to rounding
/// below s / w < 2^(-digits/2), so no acos, no 0/0 and no subnormal atan2. A q with zero vector
/// part (identity, zero quaternion) gives the zero vector; infinite components give the rotation of
/// their direction (as try_normalize), e.g. (inf, 0, 0, 1) the half turn (π, 0, 0). NaN in, NaN out.
template <class T>
vec3<T> to_rotation_vector(const quat<T>& q) noexcept {
    if (detail::has_nan(q)) return detail::nan_vec3<T>();
    const quat<T> c = canonical(detail::is_inf(detail::max_abs(q)) ? *try_normalize(q) : q);
    const quat<T> qs = detail::scaled(c, detail::square_scale(detail::max_abs(c)));
    const vec3<T> v{qs.x, qs.y, qs.z};
    const T s = length(v);
    if (detail::is_zero(s)) return {};
    // atan2(s, w) / s = (1 - (s/w)² / 3 + ...) / w: the correction is below ε once s/w < 2^(-digits/2).
    const T k = s < qs.w * detail::pow2<T>(-std::numeric_limits<T>::digits / 2) ? T(2) / qs.w
                                                                                 : T(2) * std::atan2(s, qs.w) / s;
    return v * k;
}

}  // namespace hamilton
