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
#include <cstddef>
#include <limits>

#include "detail/traits.hpp"
#include "detail/motion_impl.hpp"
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
    return detail::slerp_core(unit_a, unit_b, dot(unit_a, unit_b), static_cast<T>(t_any));
}

/// Spherical linear interpolation along the shortest arc from unit a to unit b (b is negated first
/// when dot(a, b) < 0, so the result may be -b at t = 1: the same rotation). Constant angular speed,
/// unit length, exact a at t = 0, accurate to a few ulps at every angle including a ≈ b and a ≈ -b
/// (no acos of a cosine near 1, no division by a small sine). t outside [0, 1] extrapolates. NaN in,
/// NaN out. float computes the angle, its sine and its cosine in double from polynomials (no call
/// into the C library for t in [-1, 2]); double and long double call its asin and sincos.
template <class T, class S, detail::if_arithmetic<S> = 0>
HAMILTON_DETAIL_INLINE quat<T> slerp(const quat<T>& unit_a, const quat<T>& unit_b, S t) noexcept {
    const T c = dot(unit_a, unit_b);
    const T sign = detail::flip_sign(c);  // detail::align, with the dot product kept
    const quat<T> b = unit_b * sign;
    HAMILTON_ASSERT(detail::is_unit_quat(unit_a) && detail::is_unit_quat(b));
    return detail::slerp_core(unit_a, b, c * sign, static_cast<T>(t));
}

/// normalize((1 - t) a + t b) with the signs as given (no flip). Not constant speed. a at t = 0 and b
/// at t = 1 (renormalized, so to rounding); a zero blend (b = -a at t = 1/2) gives the identity, as
/// normalize does.
template <class T, class S, detail::if_arithmetic<S> = 0>
HAMILTON_DETAIL_INLINE quat<T> nlerp_no_flip(const quat<T>& unit_a, const quat<T>& unit_b, S t_any) noexcept {
    HAMILTON_ASSERT(detail::is_unit_quat(unit_a) && detail::is_unit_quat(unit_b));
    const T t = static_cast<T>(t_any);
    return normalize((T(1) - t) * unit_a + t * unit_b);
}

/// Normalized linear interpolation along the shortest arc: nlerp_no_flip(a, ±b, t) with the sign of
/// b nearest a. Cheaper than slerp, same path, but the angular speed is not constant (it is fastest
/// at t = 1/2); unit length; a at t = 0 to rounding.
template <class T, class S, detail::if_arithmetic<S> = 0>
HAMILTON_DETAIL_INLINE quat<T> nlerp(const quat<T>& unit_a, const quat<T>& unit_b, S t_any) noexcept {
    HAMILTON_ASSERT(detail::is_unit_quat(unit_a) && detail::is_unit_quat(unit_b));
    // The sign of b nearest a, s = ±1, applied to the products: (t b) s is (t s) b exactly, and t b
    // does not wait for dot(a, b); dot(a, b) and |blend|² summed pairwise (detail::nlerp_shortest).
    return detail::nlerp_shortest(unit_a, unit_b, static_cast<T>(t_any));
}

/// The squad control point (Shoemake) of key cur between keys prev and next:
/// cur exp(-(log(cur^-1 next) + log(cur^-1 prev)) / 4), with prev and next first given the sign nearest
/// cur. Evenly spaced keys on one great arc give cur itself (GLM's intermediate() gives 0 there).
/// For the first or last key pass the key itself as prev or next. Unit inputs, unit result; a zero
/// cur counts as the identity (as normalize(0) is), a zero prev or next adds no tangent.
template <class T>
quat<T> squad_tangent(const quat<T>& unit_prev, const quat<T>& unit_cur, const quat<T>& unit_next) noexcept {
    HAMILTON_ASSERT(detail::is_unit_quat(unit_prev) && detail::is_unit_quat(unit_cur) &&
                    detail::is_unit_quat(unit_next));
    if (unit_cur == quat<T>{0, 0, 0, 0}) return squad_tangent(unit_prev, quat<T>{}, unit_next);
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
/// Exact for constant ω (no first-order error); ω = 0 or dt = 0 gives q (also for an infinite ω).
/// Negative dt turns back. Finite for finite input: where |ω| dt overflows, the angle is reduced
/// mod 4π first (its digits are meaningless there, the result is still a unit quaternion).
template <class T, class S, detail::if_arithmetic<S> = 0>
quat<T> integrate_world_angular_velocity(const quat<T>& unit_q, const vec3<T>& world_angular_velocity,
                                         S dt_any) noexcept {
    HAMILTON_ASSERT(detail::is_unit_quat(unit_q));
    const T dt = static_cast<T>(dt_any);
    if (detail::is_zero(dt) && !detail::has_nan(world_angular_velocity)) return normalize(unit_q);
    return normalize(from_axis_angle(world_angular_velocity, detail::turn_angle(world_angular_velocity, dt)) * unit_q);
}

/// As integrate_world_angular_velocity, for an angular velocity about the body's own (local) axes:
/// q exp(ω dt / 2), renormalized. Equal to the world form with ω_world = rotate(q, ω_local).
template <class T, class S, detail::if_arithmetic<S> = 0>
quat<T> integrate_local_angular_velocity(const quat<T>& unit_q, const vec3<T>& local_angular_velocity,
                                         S dt_any) noexcept {
    HAMILTON_ASSERT(detail::is_unit_quat(unit_q));
    const T dt = static_cast<T>(dt_any);
    if (detail::is_zero(dt) && !detail::has_nan(local_angular_velocity)) return normalize(unit_q);
    return normalize(unit_q * from_axis_angle(local_angular_velocity, detail::turn_angle(local_angular_velocity, dt)));
}

// ---------------------------------------------------------------------------------------------
// Motion between two orientations, and a rotation spline for keys at uneven times.

/// The constant world-frame angular velocity (rad/s) that takes unit q0 to unit q1 in time dt along
/// the shortest arc: to_rotation_vector(q1 q0^-1) / dt, so |ω dt| <= π and
/// integrate_world_angular_velocity(q0, ω, dt) ≡ q1. q1 == q0 or q1 == -q0 (the same orientation)
/// gives exactly zero, whatever FMA contraction does to the product; dt = 0 gives the zero vector
/// (no motion can be inferred), an infinite dt the limit 0; dt < 0 is allowed (time runs back). NaN
/// in, NaN out. unit_q0 and unit_q1 are HAMILTON_ASSERT-checked (as slerp's); dt of any arithmetic
/// type.
template <class T, class S, detail::if_arithmetic<S> = 0>
vec3<T> world_angular_velocity(const quat<T>& unit_q0, const quat<T>& unit_q1, S dt_any) noexcept {
    HAMILTON_ASSERT(detail::is_unit_quat(unit_q0) && detail::is_unit_quat(unit_q1));
    const T dt = static_cast<T>(dt_any);
    if (detail::has_nan(unit_q0) || detail::has_nan(unit_q1) || detail::is_nan(dt)) return detail::nan_vec3<T>();
    // An infinite dt gives the limit 0 here, not from v / dt: fast math divides by a reciprocal
    // with a Newton step, 0 · (2 - inf · 0) = NaN.
    if (detail::is_zero(dt) || detail::is_inf(dt) || unit_q1 == unit_q0 || unit_q1 == -unit_q0) return {};
    return to_rotation_vector(unit_q1 * conjugate(unit_q0)) / dt;
}

/// As world_angular_velocity, about the body's own axes: to_rotation_vector(q0^-1 q1) / dt, the
/// inverse of integrate_local_angular_velocity; equal to rotate(conjugate(q0), world velocity).
/// Same results for dt = 0, q1 ≡ -q0 and NaN; the same checks and scalar rule.
template <class T, class S, detail::if_arithmetic<S> = 0>
vec3<T> local_angular_velocity(const quat<T>& unit_q0, const quat<T>& unit_q1, S dt_any) noexcept {
    HAMILTON_ASSERT(detail::is_unit_quat(unit_q0) && detail::is_unit_quat(unit_q1));
    const T dt = static_cast<T>(dt_any);
    if (detail::has_nan(unit_q0) || detail::has_nan(unit_q1) || detail::is_nan(dt)) return detail::nan_vec3<T>();
    // An infinite dt gives the limit 0 here, not from v / dt: fast math divides by a reciprocal
    // with a Newton step, 0 · (2 - inf · 0) = NaN.
    if (detail::is_zero(dt) || detail::is_inf(dt) || unit_q1 == unit_q0 || unit_q1 == -unit_q0) return {};
    return to_rotation_vector(conjugate(unit_q0) * unit_q1) / dt;
}

/// Turns unit `from` toward unit `to` by at most max_angle_rad along the shortest arc: `to` itself
/// (bitwise, its sign as given) once angle_between(from, to) <= max_angle_rad or the angle is 0,
/// else slerp(from, to, max_angle_rad / angle). A negative max_angle_rad turns away from `to` along
/// the same arc by |max_angle_rad|, stopping at the rotation π from `to` (Unity's RotateTowards
/// also moves away for a negative step; it does not stop). NaN in, NaN out. unit_from and unit_to
/// are HAMILTON_ASSERT-checked; max_angle_rad of any arithmetic type.
template <class T, class S, detail::if_arithmetic<S> = 0>
quat<T> rotate_towards(const quat<T>& unit_from, const quat<T>& unit_to, S max_angle_rad_any) noexcept {
    HAMILTON_ASSERT(detail::is_unit_quat(unit_from) && detail::is_unit_quat(unit_to));
    const T max_angle_rad = static_cast<T>(max_angle_rad_any);
    if (detail::has_nan(unit_from) || detail::has_nan(unit_to) || detail::is_nan(max_angle_rad))
        return detail::nan_quat<T>();
    const T angle = angle_between(unit_from, unit_to);
    if (angle <= max_angle_rad || detail::is_zero(angle)) return unit_to;
    if (max_angle_rad >= T(0)) return slerp(unit_from, unit_to, max_angle_rad / angle);
    const T away = angle - max_angle_rad;  // the angle from `to` wanted, > angle
    return slerp(unit_from, unit_to, T(1) - (away < detail::pi<T> ? away : detail::pi<T>) / angle);
}

/// One segment of the rotation spline: the orientation at time t between key q0 (time t0) and key
/// q1 (time t1 > t0), shaped by the neighbouring keys prev (t_prev < t0) and next (t_next > t1).
/// It is q0 exp(r(u)/2) with u = (t - t0) / (t1 - t0) and r a cubic Hermite curve in q0's tangent
/// space from 0 to the shortest-arc rotation vector d of q0^-1 q1; the body angular velocity at each
/// key is the non-uniform Catmull-Rom value (h_out v_in + h_in v_out) / (h_in + h_out) of the two
/// adjacent arcs' constant velocities v = d / h, and the end tangent is mapped through the inverse
/// right Jacobian of exp at d, so the angular velocity (not only the orientation) is continuous
/// across keys: the spline is C1 in angular velocity, its angular acceleration jumps at keys.
/// A neighbour whose time is not strictly outside [t0, t1] is ignored (pass q0, t0 as prev at the
/// first segment and q1, t1 as next at the last): that key's velocity is the segment's own v.
/// t <= t0 gives q0 and t >= t1 gives q1 exactly (no extrapolation; t0 == t1 never divides).
/// Keys on one great arc at a constant angular speed give slerp, whatever the times. Inside a
/// segment the sign follows q0 (the curve reaches ±q1); align key signs (dot >= 0 between
/// neighbours) for a quaternion-continuous output. NaN in, NaN out. The four keys are
/// HAMILTON_ASSERT-checked for every t; the five times may each be of any arithmetic type.
template <class T, class Sp, class S0, class S1, class Sn, class St, detail::if_all_arithmetic<Sp, S0, S1, Sn, St> = 0>
quat<T> rotation_spline_segment(const quat<T>& unit_prev, Sp t_prev_any, const quat<T>& unit_q0, S0 t0_any,
                                const quat<T>& unit_q1, S1 t1_any, const quat<T>& unit_next, Sn t_next_any,
                                St t_any) noexcept {
    HAMILTON_ASSERT(detail::is_unit_quat(unit_prev) && detail::is_unit_quat(unit_q0) &&
                    detail::is_unit_quat(unit_q1) && detail::is_unit_quat(unit_next));
    const T t_prev = static_cast<T>(t_prev_any), t0 = static_cast<T>(t0_any), t1 = static_cast<T>(t1_any),
            t_next = static_cast<T>(t_next_any), t = static_cast<T>(t_any);
    if (detail::is_nan(t) || detail::is_nan(t0) || detail::is_nan(t1)) return detail::nan_quat<T>();
    if (t <= t0) return unit_q0;
    if (t >= t1) return unit_q1;
    const T h = t1 - t0;
    const vec3<T> d = to_rotation_vector(conjugate(unit_q0) * unit_q1);
    const vec3<T> v = d / h;
    const vec3<T> w0 = t_prev < t0 ? detail::key_velocity(detail::arc_velocity(unit_prev, unit_q0, t0 - t_prev),
                                                          t0 - t_prev, v, h)
                                   : v;
    const vec3<T> w1 = t_next > t1 ? detail::key_velocity(v, h, detail::arc_velocity(unit_q1, unit_next, t_next - t1),
                                                          t_next - t1)
                                   : v;
    // Tangents per unit u: r'(0) = h w0 (J_r(0) = I), r'(1) = h J_r(d)^-1 w1.
    const vec3<T> m0 = w0 * h, m1 = detail::inverse_right_jacobian_times(d, w1) * h;
    const T u = (t - t0) / h, u2 = u * u, u3 = u2 * u;
    const T h10 = u3 - T(2) * u2 + u, h01 = T(3) * u2 - T(2) * u3, h11 = u3 - u2;
    return unit_q0 * from_rotation_vector(m0 * h10 + d * h01 + m1 * h11);
}

/// The rotation spline through n keys (keys[i] at times[i], strictly increasing) at time t: the
/// segment times[i] <= t < times[i + 1] (binary search) evaluated by rotation_spline_segment from
/// keys i - 1 .. i + 2 where they exist. Passes through every key exactly, C1 in angular velocity,
/// no heap. t before the first key gives keys[0], after the last keys[n - 1]; n = 1 gives keys[0];
/// n = 0 gives the identity. Repeated times are keys that the search skips. NaN t gives NaN.
/// Every unit_keys[i] is HAMILTON_ASSERT-checked (a separate loop, gone when assertions are off);
/// t of any arithmetic type (times stays const T*).
template <class T, class S, detail::if_arithmetic<S> = 0>
quat<T> rotation_spline(const quat<T>* unit_keys, const T* times, std::size_t n, S t_any) noexcept {
    for (std::size_t i = 0; i < n; ++i) {
        HAMILTON_ASSERT(detail::is_unit_quat(unit_keys[i]));
    }
    const T t = static_cast<T>(t_any);
    if (n == 0) return {};
    if (detail::is_nan(t)) return detail::nan_quat<T>();
    if (n == 1 || t <= times[0]) return unit_keys[0];
    if (t >= times[n - 1]) return unit_keys[n - 1];
    std::size_t lo = 0, hi = n - 1;  // times[lo] <= t < times[hi]
    while (hi - lo > 1) {
        const std::size_t mid = lo + (hi - lo) / 2;
        if (times[mid] <= t) lo = mid; else hi = mid;
    }
    const std::size_t prev = lo > 0 ? lo - 1 : lo, next = hi + 1 < n ? hi + 1 : hi;
    return rotation_spline_segment(unit_keys[prev], times[prev], unit_keys[lo], times[lo], unit_keys[hi],
                                   times[hi], unit_keys[next], times[next], t);
}

}  // namespace hamilton
