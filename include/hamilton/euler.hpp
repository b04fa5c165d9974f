// SPDX-License-Identifier: MIT
// Euler angles (source document sections 3 and 4): all 12 axis sequences in both frames, extraction
// closest to a reference triple, and the named conventions of aerospace, Unity, Unreal and Blender.
// Conventions as in quat.hpp: radians, right-hand rule, p -> q p q^-1, a * b applies b first.
//
// Meaning (the same as scipy's Rotation.from_euler 'xyz' / 'XYZ'). Angles are in sequence order:
//  - extrinsic xyz (a0, a1, a2): about the fixed x by a0, then the fixed y by a1, then the fixed z
//    by a2; q = qz(a2) * qy(a1) * qx(a0).
//  - intrinsic xyz (a0, a1, a2): about x by a0, then the new y by a1, then the newer z by a2;
//    q = qx(a0) * qy(a1) * qz(a2).
//  So extrinsic abc (a0, a1, a2) is the same rotation as intrinsic cba (a2, a1, a0).
// to_euler ranges: a0 and a2 in (-pi, pi]; a1 in [-pi/2, pi/2] for Tait-Bryan orders (three
// different axes) and in [0, pi] for proper Euler orders (first axis = third axis). At gimbal lock
// (a1 within the lock threshold of +-pi/2, resp. of 0 or pi) a1 is snapped to that value, a2 = 0, a0
// carries the whole remaining rotation and the result's gimbal_lock flag is set.
#pragma once

#include <cmath>

#include "detail/config.hpp"
#include "quat.hpp"
#include "vec3.hpp"

namespace hamilton {

/// The axis sequence, in the order the rotations are listed (and applied, for extrinsic).
enum class euler_order { xyz, xzy, yxz, yzx, zxy, zyx, xyx, xzx, yxy, yzy, zxz, zyz };
/// Fixed (extrinsic, "xyz" in scipy) or moving (intrinsic, "XYZ" in scipy) axes.
enum class euler_frame { extrinsic, intrinsic };

/// Three angles in radians, in sequence order: a0 about the order's first axis, a1 the second,
/// a2 the third.
template <class T>
struct euler_angles {
    T a0{0}, a1{0}, a2{0};
    friend constexpr bool operator==(const euler_angles& p, const euler_angles& q) noexcept {
        return detail::equal(p.a0, q.a0) && detail::equal(p.a1, q.a1) && detail::equal(p.a2, q.a2);
    }
    friend constexpr bool operator!=(const euler_angles& p, const euler_angles& q) noexcept { return !(p == q); }
};

/// What to_euler returns: the angles, and whether the middle angle was at gimbal lock.
template <class T>
struct euler_result {
    euler_angles<T> angles;
    bool gimbal_lock{false};
};

/// An order and a frame, so a named convention is one value.
struct euler_convention {
    euler_order order;
    euler_frame frame;
};

/// True for the six proper Euler orders (xyx, xzx, yxy, yzy, zxz, zyz), false for Tait-Bryan.
constexpr bool is_proper_euler(euler_order order) noexcept {
    return static_cast<int>(order) >= static_cast<int>(euler_order::xyx);
}

namespace detail {

// Axis indices 0 = x, 1 = y, 2 = z of an order, in sequence order.
struct euler_axes {
    int first, second, third;
};
constexpr euler_axes axes_of(euler_order order) noexcept {
    constexpr euler_axes table[12] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0},
                                      {0, 1, 0}, {0, 2, 0}, {1, 0, 1}, {1, 2, 1}, {2, 0, 2}, {2, 1, 2}};
    return table[static_cast<int>(order)];
}

template <class T>
constexpr T component(const quat<T>& q, int axis) noexcept {
    return axis == 0 ? q.x : axis == 1 ? q.y : q.z;
}

// The rotation by angle about coordinate axis 0, 1 or 2: cos(angle/2) + sin(angle/2) e_axis.
template <class T>
quat<T> axis_rotation(int axis, T angle) noexcept {
    const T s = std::sin(angle / T(2)), c = std::cos(angle / T(2));
    return {axis == 0 ? s : T(0), axis == 1 ? s : T(0), axis == 2 ? s : T(0), c};
}

// x reduced by one 2 pi into (-pi, pi]; x must lie in (-3 pi, 3 pi].
template <class T>
T wrap_pi(T x) noexcept {
    if (x > pi<T>) return x - T(2) * pi<T>;
    if (x <= -pi<T>) return x + T(2) * pi<T>;
    return x;
}

// Gimbal-lock threshold tau: lock when sin(d/2) <= tau, d the middle angle's distance to its
// singular value (0 or pi for proper orders, -+pi/2 for Tait-Bryan), i.e. d <~ 2 tau.
// Why 4 eps. Near lock the outer angles are individually ill-conditioned (error ~ eps / sin(d/2))
// but every triple returned still rebuilds q to a few ulps, so the threshold is not needed for
// correctness of the rotation; it decides when the outer angles are pure rounding noise and are
// replaced by the canonical pair (a2 = 0). The quantity tested, sin(d/2) = S / |q|, carries an
// absolute rounding error of at most about 1 eps when q comes from from_euler at an exact lock
// (including the rounding of pi/2 itself; measured 0.37 eps in float and 1.0 eps in double over
// 960,000 random locked inputs of all 24 conventions), so 4 eps always detects an exact lock.
// Snapping costs at most sin(d/2) <= tau = 4 eps relative in the quaternion (the discarded
// component), so from_euler of a locked result is still within a few ulps of q.
// float: d < 9.5e-7 rad; double: d < 1.8e-15 rad.
template <class T>
inline constexpr T euler_lock_threshold = T(4) * std::numeric_limits<T>::epsilon();

// The product-form decomposition q = q_a(t1) q_b(t2) q_c(t3) (intrinsic a-b-c) by the direct method
// of Bernardes and Viollet (2022), derived for our product order. With e the axis not in {a, b}
// and eps = +1 when (a, b, e) is a cyclic permutation of (x, y, z), -1 otherwise:
//  proper (c == a): q = c2 cos(p) + c2 sin(p) e_a + s2 cos(m) e_b + eps s2 sin(m) e_e,
//    ci = cos(ti/2), si = sin(ti/2), p = (t1 + t3)/2, m = (t1 - t3)/2. So with A = w, B = q_a,
//    C = q_b, D = eps q_e: t2 = 2 atan2(|(C, D)|, |(A, B)|), p = atan2(B, A), m = atan2(D, C).
//  Tait-Bryan (e == c): q_c(t) = q_b(pi/2) q_a(-eps t) q_b(-pi/2), so q q_b(pi/2) =
//    q_a(t1) q_b(t2 + pi/2) q_a(-eps t3) is proper; q (1 + e_b) has w - q_b, q_a - eps q_c,
//    q_b + w, q_c + eps q_a, giving A = w - q_b, B = q_a - eps q_c, C = w + q_b, D = q_a + eps q_c.
// Every step is atan2 of exact-sign arguments (no acos/asin), so the middle angle is accurate to
// a few ulps of pi everywhere, lock included, and any quaternion magnitude works (the scale cancels).
// At lock the free combination is written into t3 (zero_first) or t1; the constraint the two outer
// angles then satisfy is t1 + lock_sign t3 = const (mod 2 pi).
template <class T>
struct euler_core {
    T t1, t2, t3;
    bool lock;
    T lock_sign;
};

template <class T>
euler_core<T> decompose(const quat<T>& q, int a, int b, int c, bool zero_first) noexcept {
    const bool proper = a == c;
    const int e = proper ? 3 - a - b : c;
    const T eps = ((b - a + 3) % 3 == 1) ? T(1) : T(-1);  // (a, b, e) cyclic
    const T w = q.w, qa = component(q, a), qb = component(q, b), qe = component(q, e);
    T A, B, C, D;
    if (proper) {
        A = w; B = qa; C = qb; D = eps * qe;
    } else {
        A = w - qb; B = qa - eps * qe; C = w + qb; D = qa + eps * qe;
    }
    const T hi = std::hypot(A, B), lo = std::hypot(C, D), n = std::hypot(hi, lo);
    if (!(n > T(0)) || is_inf(n)) {  // zero, infinite or NaN quaternion: no rotation to decompose
        const T nan = quiet_nan<T>();
        return {nan, nan, nan, false, T(1)};
    }
    T t2 = T(2) * std::atan2(lo, hi);
    const T half_sum = std::atan2(B, A), half_diff = std::atan2(D, C);
    const T tau = euler_lock_threshold<T>;
    T t1, t3p, sign = T(1);
    bool lock = true;
    if (lo <= tau * n) {  // t2 = 0: only t1 + t3p = 2 half_sum is determined
        t2 = T(0);
        t1 = zero_first ? T(0) : T(2) * half_sum;
        t3p = zero_first ? T(2) * half_sum : T(0);
        sign = T(1);
    } else if (hi <= tau * n) {  // t2 = pi: only t1 - t3p = 2 half_diff is determined
        t2 = pi<T>;
        t1 = zero_first ? T(0) : T(2) * half_diff;
        t3p = zero_first ? T(-2) * half_diff : T(0);
        sign = T(-1);
    } else {
        lock = false;
        t1 = half_sum + half_diff;
        t3p = half_sum - half_diff;
    }
    T t3 = t3p;
    if (!proper) {
        t2 -= pi<T> / T(2);
        t3 = -eps * t3p;
        sign = -eps * sign;
    }
    return {wrap_pi(t1), t2, wrap_pi(t3), lock, sign};
}

// The core call for an order and frame, and the mapping of its result to sequence order.
template <class T>
euler_core<T> decompose(const quat<T>& q_any, euler_order order, euler_frame frame) noexcept {
    // An exact power-of-two rescaling: the sums w ± q_b of a q near the top of the range overflow.
    const quat<T> q = q_any * square_scale(max_abs(q_any));
    const euler_axes ax = axes_of(order);
    if (frame == euler_frame::intrinsic) return decompose(q, ax.first, ax.second, ax.third, false);
    euler_core<T> r = decompose(q, ax.third, ax.second, ax.first, true);
    const T t = r.t1;
    r.t1 = r.t3;
    r.t3 = t;
    return r;  // now t1 = a0, t3 = a2; the constraint a0 + sign a2 is symmetric in the swap
}

// x + 2 pi k for the integer k that brings it nearest to reference.
template <class T>
T nearest_turn(T x, T reference) noexcept {
    const T two_pi = T(2) * pi<T>;
    return x + two_pi * std::round((reference - x) / two_pi);
}

}  // namespace detail

/// The rotation of angles (radians, sequence order) for the order and frame: intrinsic abc is
/// q_a(a0) q_b(a1) q_c(a2), extrinsic abc is q_c(a2) q_b(a1) q_a(a0). Any angles, not only the
/// to_euler ranges. Unit result (to rounding).
template <class T>
quat<T> from_euler(const euler_angles<T>& angles, euler_order order, euler_frame frame) noexcept {
    const detail::euler_axes ax = detail::axes_of(order);
    const quat<T> q0 = detail::axis_rotation(ax.first, angles.a0);
    const quat<T> q1 = detail::axis_rotation(ax.second, angles.a1);
    const quat<T> q2 = detail::axis_rotation(ax.third, angles.a2);
    return frame == euler_frame::intrinsic ? q0 * (q1 * q2) : q2 * (q1 * q0);
}
/// from_euler for a named convention.
template <class T>
quat<T> from_euler(const euler_angles<T>& angles, euler_convention convention) noexcept {
    return from_euler(angles, convention.order, convention.frame);
}

/// The angles of q (any non-zero magnitude; q and -q give the same angles) in the ranges of the
/// header comment, with a2 = 0 and gimbal_lock set at lock. from_euler(to_euler(q).angles) is the
/// rotation q everywhere. A zero, infinite or NaN q gives NaN angles and gimbal_lock false.
template <class T>
euler_result<T> to_euler(const quat<T>& q, euler_order order, euler_frame frame) noexcept {
    const detail::euler_core<T> r = detail::decompose(q, order, frame);
    return {{r.t1, r.t2, r.t3}, r.lock};
}
/// to_euler for a named convention.
template <class T>
euler_result<T> to_euler(const quat<T>& q, euler_convention convention) noexcept {
    return to_euler(q, convention.order, convention.frame);
}

/// Of all triples that rebuild q (both branches, every 2 pi shift of each angle, and at gimbal lock
/// the whole one-parameter family), the one nearest reference in Euclidean distance; angles are not
/// range-reduced. Feeding back the previous frame's answer makes an editor's angles continuous:
/// they never jump by 2 pi or flip to the other branch. gimbal_lock as in to_euler. A NaN in
/// reference gives to_euler(q, order, frame).
template <class T>
euler_result<T> to_euler_closest(const quat<T>& q, euler_order order, euler_frame frame,
                                 const euler_angles<T>& reference) noexcept {
    using detail::nearest_turn;
    if (detail::is_nan(reference.a0) || detail::is_nan(reference.a1) || detail::is_nan(reference.a2))
        return to_euler(q, order, frame);  // no triple is nearest to NaN
    const detail::euler_core<T> r = detail::decompose(q, order, frame);
    if (r.lock) {
        // a1 is fixed; a0 + s a2 = k (mod 2 pi) with s = lock_sign, k = r.t1 (r.t3 is 0). The nearest
        // point of the nearest line a0 + s a2 = k + 2 pi n is the reference moved by e/2 along (1, s).
        const T e = nearest_turn(r.t1, reference.a0 + r.lock_sign * reference.a2) -
                    (reference.a0 + r.lock_sign * reference.a2);
        return {{reference.a0 + e / T(2), nearest_turn(r.t2, reference.a1),
                 reference.a2 + r.lock_sign * e / T(2)},
                true};
    }
    // The other branch: (a0 + pi, -a1, a2 + pi) for proper orders, (a0 + pi, pi - a1, a2 + pi) for
    // Tait-Bryan (both are rotations by pi about the middle axis in disguise).
    const euler_angles<T> b1{r.t1, r.t2, r.t3};
    const euler_angles<T> b2{r.t1 + detail::pi<T>, is_proper_euler(order) ? -r.t2 : detail::pi<T> - r.t2, r.t3 + detail::pi<T>};
    const auto shifted = [&](const euler_angles<T>& b) {
        return euler_angles<T>{nearest_turn(b.a0, reference.a0), nearest_turn(b.a1, reference.a1),
                               nearest_turn(b.a2, reference.a2)};
    };
    const auto distance2 = [&](const euler_angles<T>& b) {
        const T d0 = b.a0 - reference.a0, d1 = b.a1 - reference.a1, d2 = b.a2 - reference.a2;
        return d0 * d0 + d1 * d1 + d2 * d2;
    };
    const euler_angles<T> c1 = shifted(b1), c2 = shifted(b2);
    return {distance2(c2) < distance2(c1) ? c2 : c1, false};
}
/// to_euler_closest for a named convention.
template <class T>
euler_result<T> to_euler_closest(const quat<T>& q, euler_convention convention,
                                 const euler_angles<T>& reference) noexcept {
    return to_euler_closest(q, convention.order, convention.frame, reference);
}

// ---------------------------------------------------------------------------------------------
// Named conventions. Engines that are left-handed (Unity, Unreal) store the same four numbers
// (x, y, z, w), compose with the same Hamilton product and rotate vectors with the same formula
// (the same matrix entries as to_mat3), each on the engine's own axis labels. The functions below
// reproduce the engine's quaternion numbers exactly, read on the engine's axes; they do not change
// the coordinate system (frames.hpp does). In a left-handed frame those same numbers turn
// clockwise as seen from the tip of the axis, which is why the engines describe positive angles
// as clockwise; the numbers, the products and to_mat3 are unaffected.
// ---------------------------------------------------------------------------------------------

namespace conventions {
/// Aerospace yaw, pitch, roll (section 4): intrinsic z-y'-x'', angles (yaw, pitch, roll).
inline constexpr euler_convention aerospace_yaw_pitch_roll{euler_order::zyx, euler_frame::intrinsic};
/// Blender's default "XYZ Euler" rotation mode: extrinsic xyz, radians, angles (x, y, z).
/// (Blender's other modes, "XZY" ... "ZYX", are extrinsic in the named order too.)
inline constexpr euler_convention blender_xyz{euler_order::xyz, euler_frame::extrinsic};
/// Unity's order as a plain convention: extrinsic z, x, y, angles (z, x, y), radians. The degree
/// functions from_unity_euler_deg / to_unity_euler_deg take Unity's (x, y, z) argument order.
inline constexpr euler_convention unity_zxy{euler_order::zxy, euler_frame::extrinsic};
}  // namespace conventions

/// Aerospace attitude in radians: yaw about z, then pitch about the new y, then roll about the
/// newest x (intrinsic z-y'-x'').
template <class T>
struct yaw_pitch_roll {
    T yaw{0}, pitch{0}, roll{0};
};

/// qz(yaw) qy(pitch) qx(roll).
template <class T>
quat<T> from_yaw_pitch_roll(const yaw_pitch_roll<T>& a) noexcept {
    return from_euler(euler_angles<T>{a.yaw, a.pitch, a.roll}, conventions::aerospace_yaw_pitch_roll);
}
/// yaw, roll in (-pi, pi], pitch in [-pi/2, pi/2]; at lock (pitch -+pi/2) roll = 0 and yaw carries
/// the rotation (to_euler(q, conventions::aerospace_yaw_pitch_roll) also reports the lock).
template <class T>
yaw_pitch_roll<T> to_yaw_pitch_roll(const quat<T>& q) noexcept {
    const euler_result<T> r = to_euler(q, conventions::aerospace_yaw_pitch_roll);
    return {r.angles.a0, r.angles.a1, r.angles.a2};
}

namespace detail {
template <class T>
T deg_to_rad(T degrees) noexcept {  // fmod first (exact), so large angles keep their precision
    return std::fmod(degrees, T(360)) * (detail::pi<T> / T(180));
}
// radians (with |radians| <= limit_deg in exact arithmetic) to degrees, clamped to [-limit_deg,
// limit_deg]: the rounded product pi<T> * (180 / pi<T>) may exceed 180 by an ulp.
template <class T>
T rad_to_deg(T radians, T limit_deg) noexcept {
    if (is_nan(radians)) return radians;  // before the comparisons: -ffinite-math-only
    const T d = radians * (T(180) / detail::pi<T>);
    return d > limit_deg ? limit_deg : d < -limit_deg ? -limit_deg : d;
}
}  // namespace detail

/// Unity's Quaternion.Euler(x, y, z), degrees: z about z, then x about x, then y about y, all
/// about fixed axes, i.e. qy(y) qx(x) qz(z) in Unity's (left-handed) axes with the same numbers.
template <class T>
quat<T> from_unity_euler_deg(const vec3<T>& euler_deg) noexcept {
    using detail::deg_to_rad;
    return from_euler(euler_angles<T>{deg_to_rad(euler_deg.y), deg_to_rad(euler_deg.x), deg_to_rad(euler_deg.z)},
                      euler_order::yxz, euler_frame::intrinsic);
}
/// Unity's Quaternion.eulerAngles: (x, y, z) degrees, each in [0, 360), so x lies in [0, 90] or
/// [270, 360). from_unity_euler_deg of the result is q. At gimbal lock (x = 90 or 270) z = 0 and y
/// carries the rotation (our choice; Unity does not document its own).
template <class T>
vec3<T> to_unity_euler_deg(const quat<T>& q) noexcept {
    // Intrinsic y-x'-z'' is extrinsic z, x, y; its lock convention zeroes z.
    const euler_result<T> r = to_euler(q, euler_order::yxz, euler_frame::intrinsic);
    const auto positive = [](T radians) {
        T d = detail::rad_to_deg(radians, T(180));
        if (detail::is_nan(d)) return d;
        if (d < T(0)) d += T(360);
        return d >= T(360) ? T(0) : d;  // -tiny + 360 may round to 360
    };
    return {positive(r.angles.a1), positive(r.angles.a0), positive(r.angles.a2)};
}

/// Unreal Engine's FRotator: pitch about y, yaw about z, roll about x, in degrees, in FRotator's
/// constructor order (Pitch, Yaw, Roll).
template <class T>
struct unreal_rotator {
    T pitch{0}, yaw{0}, roll{0};
};

/// FRotator::Quaternion(): qz(yaw) qy(-pitch) qx(-roll) in Unreal's axes with the same numbers
/// (Unreal negates pitch and roll so that positive pitch is nose up and positive roll is
/// right wing down in its left-handed, z-up frame); extrinsic xyz of (-roll, -pitch, yaw).
template <class T>
quat<T> from_unreal_rotator(const unreal_rotator<T>& r) noexcept {
    using detail::deg_to_rad;
    return from_euler(euler_angles<T>{deg_to_rad(r.yaw), -deg_to_rad(r.pitch), -deg_to_rad(r.roll)},
                      euler_order::zyx, euler_frame::intrinsic);
}
/// FQuat::Rotator(): pitch in [-90, 90], yaw and roll in (-180, 180]; from_unreal_rotator of the
/// result is q. At gimbal lock (pitch -+90) roll = 0 and yaw carries the rotation (Unreal keeps the
/// yaw of the forward vector and puts the rest into roll instead; both rebuild q).
template <class T>
unreal_rotator<T> to_unreal_rotator(const quat<T>& q) noexcept {
    const euler_result<T> r = to_euler(q, euler_order::zyx, euler_frame::intrinsic);
    using detail::rad_to_deg;
    // roll = -a2 lies in [-pi, pi); its one value outside (-pi, pi], -pi, is the same as pi.
    const T roll = detail::equal(r.angles.a2, detail::pi<T>) ? detail::pi<T> : -r.angles.a2;
    return {rad_to_deg(-r.angles.a1, T(90)), rad_to_deg(r.angles.a0, T(180)), rad_to_deg(roll, T(180))};
}

/// Blender's XYZ Euler (radians, x y z): qz(z) qy(y) qx(x), extrinsic xyz.
template <class T>
quat<T> from_blender_euler(const vec3<T>& xyz_rad) noexcept {
    return from_euler(euler_angles<T>{xyz_rad.x, xyz_rad.y, xyz_rad.z}, conventions::blender_xyz);
}
/// The XYZ Euler angles of q in the to_euler ranges (Blender's own quat_to_eul may return the other
/// branch, whichever has the smaller sum of magnitudes; both rebuild q).
template <class T>
vec3<T> to_blender_euler(const quat<T>& q) noexcept {
    const euler_result<T> r = to_euler(q, conventions::blender_xyz);
    return {r.angles.a0, r.angles.a1, r.angles.a2};
}

}  // namespace hamilton
