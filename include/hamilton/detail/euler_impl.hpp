// SPDX-License-Identifier: MIT
// Internal: the machinery behind euler.hpp: axis rotations, angle wrapping, the lock threshold, the direct decomposition.
// (fwd.hpp: how it meets the public header.)
#pragma once

#include <cmath>
#include <limits>

#include "fp.hpp"
#include "fwd.hpp"
#include "quat_impl.hpp"

namespace hamilton {

namespace detail {

// Axis indices 0 = x, 1 = y, 2 = z of an order, in sequence order.
struct euler_axes {
    int first, second, third;
};
template <class Order>  // euler_order, declared in euler.hpp
constexpr euler_axes axes_of(Order order) noexcept {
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
    if (!greater(n, T(0)) || is_inf(n)) {  // zero, infinite or NaN quaternion: no rotation to decompose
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
template <class T, class Order, class Frame>  // euler_order, euler_frame
euler_core<T> decompose(const quat<T>& q_any, Order order, Frame frame) noexcept {
    // An exact power-of-two rescaling: the sums w ± q_b of a q near the top of the range overflow.
    const quat<T> q = scaled(q_any, square_scale(max_abs(q_any)));
    const euler_axes ax = axes_of(order);
    if (frame == Frame::intrinsic) return decompose(q, ax.first, ax.second, ax.third, false);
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

}  // namespace hamilton
