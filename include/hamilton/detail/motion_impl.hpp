// SPDX-License-Identifier: MIT
// Internal: the pieces of the rotation spline in interpolation.hpp (the inverse right Jacobian of the
// rotation-vector map, the key angular velocities of a non-uniform Catmull-Rom tangent).
#pragma once

#include <cmath>
#include <limits>

#include "../quat.hpp"
#include "../rotation.hpp"
#include "../vec3.hpp"
#include "fp.hpp"

namespace hamilton::detail {

// J_r(φ)^-1 x for the rotation vector φ: exp(φ + δ) = exp(φ) exp(J_r(φ) δ) to first order, so a
// curve q0 exp(r(t)) turns at the body angular velocity J_r(r) r'(t), and r' = J_r(r)^-1 ω gives
// the body velocity ω at r. J_r^-1 = I + ½ [φ]× + c [φ]×² with c = (1 - (θ/2) cot(θ/2)) / θ²
// (θ = |φ|); written with cot(θ/2) it has no 0/0 at θ = π, where the (1 + cos θ) / (2 θ sin θ)
// form does. c tends to 1/12 at θ = 0; below 2^(-digits/4) the next term θ²/720 is under ε.
template <class T>
vec3<T> inverse_right_jacobian_times(const vec3<T>& phi, const vec3<T>& x) noexcept {
    const T theta = length(phi);
    T c;
    if (theta < pow2<T>(-std::numeric_limits<T>::digits / 4)) {
        c = T(1) / T(12);
    } else {
        const T h = theta / T(2);
        c = (T(1) - h * std::cos(h) / std::sin(h)) / (theta * theta);
    }
    const vec3<T> px = cross(phi, x);
    return x + px / T(2) + c * cross(phi, px);
}

// The constant body angular velocity (rad/s) of the shortest arc from unit a to unit b in time h:
// to_rotation_vector(a^-1 b) / h.
template <class T>
vec3<T> arc_velocity(const quat<T>& a, const quat<T>& b, T h) noexcept {
    return to_rotation_vector(conjugate(a) * b) / h;
}

// The non-uniform three-point (Bessel / Catmull-Rom) derivative at a key between a segment of
// duration h_in with velocity v_in and one of duration h_out with velocity v_out: the slope at the
// key of the parabola through the three keys, (h_out v_in + h_in v_out) / (h_in + h_out).
template <class T>
vec3<T> key_velocity(const vec3<T>& v_in, T h_in, const vec3<T>& v_out, T h_out) noexcept {
    return (v_in * h_out + v_out * h_in) / (h_in + h_out);
}

}  // namespace hamilton::detail
