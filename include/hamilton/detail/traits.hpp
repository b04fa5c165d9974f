// SPDX-License-Identifier: MIT
// Internal: the scalar-parameter trait and the unit-length precondition check shared by the API.
#pragma once

#include <limits>
#include <type_traits>

namespace hamilton::detail {

// Scalar parameters of the public API are a separate template parameter S constrained by this,
// so they take no part in deducing T: slerp(quatf, quatf, 0.5) and from_axis_angle(vec3f, 1) compile,
// and the conversion to T is an explicit static_cast inside (no -Wconversion warning at the call).
template <class S>
using if_arithmetic = std::enable_if_t<std::is_arithmetic_v<S>, int>;

// if_arithmetic for several scalar parameters at once (rotation_spline_segment's five times).
template <class... S>
using if_all_arithmetic = std::enable_if_t<(std::is_arithmetic_v<S> && ...), int>;

// The precondition of every parameter named unit_*: |n - 1| <= unit_tolerance<T> for n = |q|²,
// with unit_tolerance = 64 ε_float for every T. Why ε of float and not of T: a unit quaternion
// rounded to float and widened (quatd(qf), a float asset in a double pipeline, a long double
// reference of a float input) is unit only to about 4 ε_float in double or long double, and rotating
// with it is as accurate as the float input allows; a tolerance of k ε_T would reject it. Why k = 64:
// normalize() leaves |n - 1| within about 4 ε (four components rounded once, then squared and summed),
// each product of two unit quaternions adds at most about 8 ε (four-term dot products), and rounding
// to float adds about 2 ε; 64 ε covers normalize() followed by several products with a margin of 2.
// A real mistake (an unnormalized axis-angle, a scaled, zero or infinite quaternion) is off by far
// more. NaN passes: NaN in gives the documented NaN out. The NaN test reads the bits, so it holds
// under -ffinite-math-only too, where !(NaN > tol) may be folded the other way.
template <class T>
inline constexpr T unit_tolerance = T(64) * static_cast<T>(std::numeric_limits<float>::epsilon());

// Defined in fp.hpp, which includes this header through constants.hpp.
template <class T>
constexpr bool is_nan(T v) noexcept;

template <class T>
constexpr bool unit_norm(T n) noexcept {
    if (is_nan(n)) return true;
    const T d = n - T(1);
    return !(d > unit_tolerance<T> || -d > unit_tolerance<T>);
}

// For any type with members x, y, z, w (quat<T>), without including quat.hpp.
template <class Q>
constexpr bool is_unit_quat(const Q& q) noexcept {
    return unit_norm(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
}

}  // namespace hamilton::detail
