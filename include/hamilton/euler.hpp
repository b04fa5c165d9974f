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

#include "detail/fp.hpp"
#include "quat.hpp"
#include "vec3.hpp"
#include "detail/euler_impl.hpp"

namespace hamilton {

/// The axis sequence, in the order the rotations are listed (and applied, for extrinsic).
enum class euler_order { xyz, xzy, yxz, yzx, zxy, zyx, xyx, xzx, yxy, yzy, zxz, zyz };
/// Fixed (extrinsic, "xyz" in scipy) or moving (intrinsic, "XYZ" in scipy) axes.
enum class euler_frame { extrinsic, intrinsic };

/// Three angles in radians, in sequence order: a0 about the order's first axis, a1 the second,
/// a2 the third.
template <class T>
struct euler_angles {
    /// The three angles, in sequence order.
    /// @{
    T a0{0}, a1{0}, a2{0};
    /// @}
    /// Exact comparison of the three angles.
    /// @{
    friend constexpr bool operator==(const euler_angles& p, const euler_angles& q) noexcept {
        return detail::equal(p.a0, q.a0) && detail::equal(p.a1, q.a1) && detail::equal(p.a2, q.a2);
    }
    friend constexpr bool operator!=(const euler_angles& p, const euler_angles& q) noexcept { return !(p == q); }
    /// @}
};

/// What to_euler returns: the angles, and whether the middle angle was at gimbal lock.
template <class T>
struct euler_result {
    /// The angles.
    euler_angles<T> angles;
    /// True when the middle angle was at gimbal lock (the first and third axes aligned).
    bool gimbal_lock{false};
};

/// An order and a frame, so a named convention is one value.
struct euler_convention {
    /// The axis sequence.
    euler_order order;
    /// Intrinsic (rotating axes) or extrinsic (fixed axes).
    euler_frame frame;
};

/// True for the six proper Euler orders (xyx, xzx, yxy, yzy, zxz, zyz), false for Tait-Bryan.
constexpr bool is_proper_euler(euler_order order) noexcept {
    return static_cast<int>(order) >= static_cast<int>(euler_order::xyx);
}

/// The rotation of angles (radians, sequence order) for the order and frame: intrinsic abc is
/// q_a(a0) q_b(a1) q_c(a2), extrinsic abc is q_c(a2) q_b(a1) q_a(a0). Any angles, not only the
/// to_euler ranges. Unit result (to rounding). A NaN or infinite angle gives an all-NaN quaternion.
template <class T>
quat<T> from_euler(const euler_angles<T>& angles, euler_order order, euler_frame frame) noexcept {
#if HAMILTON_DETAIL_FAST_MATH
    // IEEE arithmetic carries the NaN of sin(angle) into every component; under fast math clang may
    // fold NaN · sin(0) to 0 for a zero angle it can see, so the NaN is tested for here.
    if (!detail::is_finite(angles.a0) || !detail::is_finite(angles.a1) || !detail::is_finite(angles.a2))
        return detail::nan_quat<T>();
#endif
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
    /// The three angles, in radians.
    /// @{
    T yaw{0}, pitch{0}, roll{0};
    /// @}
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
    /// The three angles, in degrees.
    /// @{
    T pitch{0}, yaw{0}, roll{0};
    /// @}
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
