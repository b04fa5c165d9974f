// SPDX-License-Identifier: MIT
// Interpolation and motion of rotations: slerp, nlerp, squad, and integrating an angular velocity
// (angle_between and same_rotation are in rotation.hpp; random_rotation in random.hpp). Conventions as in
// quat.hpp: radians, p -> q p q^-1, a * b applies b first, q and -q are the same rotation.
//
// Names: slerp() and nlerp() take the shortest arc (they negate b when dot(a, b) < 0), because that is
// what interpolating two orientations means. slerp_no_flip() and nlerp_no_flip() follow the 4-D arc
// from a to b exactly as the signs are given, which is the long way round when dot(a, b) < 0 (GLM's
// mix() and Magnum's slerp() do this under the plain name).
#pragma once

#include <cmath>
#include <limits>

#include "detail/traits.hpp"
#include "functions.hpp"
#include "quat.hpp"
#include "rotation.hpp"
#include "vec3.hpp"
#include "detail/interpolation_impl.hpp"

namespace hamilton {

/// The point at t on the 4-D great arc from unit a to unit b, with the signs as given (no shortest-arc
/// flip): when dot(a, b) < 0 this turns the long way, up to a full turn. Unit length, exact a at t = 0
/// and b at t = 1, symmetric (slerp_no_flip(a, b, t) == slerp_no_flip(b, a, 1 - t) to rounding), and
/// accurate to a few ulps also when a ≈ b and a ≈ -b. For a == -b exactly, the arc is undefined; the
/// result is then a (cos πt + k sin πt): a full turn about a's local z axis. t outside [0, 1]
/// extrapolates along the same arc. NaN in (a, b or t), NaN out. t of any arithmetic type.
template <class T, class S, detail::if_arithmetic<S> = 0>
inline quat<T> slerp_no_flip(const quat<T>& unit_a, const quat<T>& unit_b, S t_any) noexcept {
    HAMILTON_ASSERT(detail::is_unit_quat(unit_a) && detail::is_unit_quat(unit_b));
    const T t = static_cast<T>(t_any);
    if (detail::is_nan(t)) return detail::nan_quat<T>();  // a == b would otherwise ignore t
    const T c = dot(unit_a, unit_b);
    // Evaluate from the nearer end so both endpoints are exact and the formula is symmetric.
    const bool from_b = t > T(0.5);
    const quat<T>& p = from_b ? unit_b : unit_a;
    const quat<T>& q = from_b ? unit_a : unit_b;
    const T s = from_b ? T(1) - t : t;
    if (c < T(0)) {
        const quat<T> d = q + p;
        if (d == quat<T>{0, 0, 0, 0}) {  // b = -a exactly: the documented full turn, always from a
            const quat<T>& a = unit_a;
            const T h = t * detail::pi<T>;
            return std::cos(h) * a + std::sin(h) * quat<T>{a.y, -a.x, a.w, -a.z};  // a (cos h + k sin h)
        }
        return detail::arc_point(p, d, c, s);
    }
    return detail::arc_point(p, q - p, c, s);
}

/// Spherical linear interpolation along the shortest arc from unit a to unit b (b is negated first
/// when dot(a, b) < 0, so the result may be -b at t = 1: the same rotation). Constant angular speed,
/// unit length, exact a at t = 0, accurate to a few ulps at every angle including a ≈ b and a ≈ -b
/// (no acos, no division by a small sine). t outside [0, 1] extrapolates. NaN in, NaN out.
template <class T, class S, detail::if_arithmetic<S> = 0>
inline quat<T> slerp(const quat<T>& unit_a, const quat<T>& unit_b, S t) noexcept {
    return slerp_no_flip(unit_a, detail::align(unit_a, unit_b), static_cast<T>(t));
}

/// normalize((1 - t) a + t b) with the signs as given (no flip). Not constant speed. a at t = 0 and b
/// at t = 1 (renormalized, so to rounding); a zero blend (b = -a at t = 1/2) gives the identity, as
/// normalize does.
template <class T, class S, detail::if_arithmetic<S> = 0>
quat<T> nlerp_no_flip(const quat<T>& unit_a, const quat<T>& unit_b, S t_any) noexcept {
    HAMILTON_ASSERT(detail::is_unit_quat(unit_a) && detail::is_unit_quat(unit_b));
    const T t = static_cast<T>(t_any);
    return normalize((T(1) - t) * unit_a + t * unit_b);
}

/// Normalized linear interpolation along the shortest arc: nlerp_no_flip(a, ±b, t) with the sign of
/// b nearest a. Cheaper than slerp, same path, but the angular speed is not constant (it is fastest
/// at t = 1/2); unit length; a at t = 0 to rounding.
template <class T, class S, detail::if_arithmetic<S> = 0>
quat<T> nlerp(const quat<T>& unit_a, const quat<T>& unit_b, S t) noexcept {
    return nlerp_no_flip(unit_a, detail::align(unit_a, unit_b), static_cast<T>(t));
}

/// The squad control point (Shoemake) of key cur between keys prev and next:
/// cur exp(-(log(cur^-1 next) + log(cur^-1 prev)) / 4), with prev and next first given the sign nearest
/// cur. Evenly spaced keys on one great arc give cur itself (GLM's intermediate() gives 0 there).
/// For the first or last key pass the key itself as prev or next. Unit inputs, unit result.
template <class T>
quat<T> squad_tangent(const quat<T>& unit_prev, const quat<T>& unit_cur, const quat<T>& unit_next) noexcept {
    HAMILTON_ASSERT(detail::is_unit_quat(unit_prev) && detail::is_unit_quat(unit_cur) &&
                    detail::is_unit_quat(unit_next));
    const quat<T> inv = conjugate(unit_cur);
    // Only the vector parts: a unit quaternion's log is pure, and keeping ln|q| (rounding noise) would
    // scale the result off the unit sphere.
    const vec3<T> to_next = vector_part(log(inv * detail::align(unit_cur, unit_next)));
    const vec3<T> to_prev = vector_part(log(inv * detail::align(unit_cur, unit_prev)));
    return unit_cur * exp(quat<T>::pure((to_next + to_prev) * T(-0.25)));
}

/// Spherical quadrangle interpolation between keys q0 (t = 0) and q1 (t = 1) with control points
/// s0 = squad_tangent(q_prev, q0, q1) and s1 = squad_tangent(q0, q1, q_next):
/// slerp(slerp(q0, q1, t), slerp(s0, s1, t), 2t(1 - t)), without flips inside. Signs are aligned first
/// (q1 and s1 to q0's side, s0 to q0, s1 to q1), so any sign of the inputs takes the shortest path.
/// Passes through q0 at t = 0 and q1 (up to sign) at t = 1 exactly; C1 across keys when the key
/// times are evenly spaced; for keys evenly spaced on one arc it is slerp(q0, q1, t). Unit length.
template <class T, class S, detail::if_arithmetic<S> = 0>
quat<T> squad(const quat<T>& unit_q0, const quat<T>& unit_q1, const quat<T>& unit_s0,
              const quat<T>& unit_s1, S t_any) noexcept {
    HAMILTON_ASSERT(detail::is_unit_quat(unit_q0) && detail::is_unit_quat(unit_q1) &&
                    detail::is_unit_quat(unit_s0) && detail::is_unit_quat(unit_s1));
    const T t = static_cast<T>(t_any);
    const bool flip = dot(unit_q0, unit_q1) < T(0);
    const quat<T> q1 = flip ? -unit_q1 : unit_q1;
    const quat<T> s1 = detail::align(q1, flip ? -unit_s1 : unit_s1);
    const quat<T> s0 = detail::align(unit_q0, unit_s0);
    return slerp_no_flip(slerp_no_flip(unit_q0, q1, t), slerp_no_flip(s0, s1, t), T(2) * t * (T(1) - t));
}

/// The orientation after turning unit q for dt seconds at the constant angular velocity
/// world_angular_velocity (rad/s, about world axes, right-hand rule): exp(ω dt / 2) q, renormalized.
/// Exact for constant ω (no first-order error); ω = 0 gives q. Negative dt turns back.
template <class T, class S, detail::if_arithmetic<S> = 0>
quat<T> integrate_world_angular_velocity(const quat<T>& unit_q, const vec3<T>& world_angular_velocity,
                                         S dt_any) noexcept {
    HAMILTON_ASSERT(detail::is_unit_quat(unit_q));
    const T dt = static_cast<T>(dt_any);
    return normalize(from_axis_angle(world_angular_velocity, length(world_angular_velocity) * dt) * unit_q);
}

/// As integrate_world_angular_velocity, for an angular velocity about the body's own (local) axes:
/// q exp(ω dt / 2), renormalized. Equal to the world form with ω_world = rotate(q, ω_local).
template <class T, class S, detail::if_arithmetic<S> = 0>
quat<T> integrate_local_angular_velocity(const quat<T>& unit_q, const vec3<T>& local_angular_velocity,
                                         S dt_any) noexcept {
    HAMILTON_ASSERT(detail::is_unit_quat(unit_q));
    const T dt = static_cast<T>(dt_any);
    return normalize(unit_q * from_axis_angle(local_angular_velocity, length(local_angular_velocity) * dt));
}

}  // namespace hamilton
