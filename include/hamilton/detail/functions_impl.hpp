// SPDX-License-Identifier: MIT
// Internal: the machinery behind functions.hpp: sinc, exact rescaled lengths for log and pow.
// The public header includes it first; it declares the class templates it works on, and its
// templates reach the public functions by argument-dependent lookup.
#pragma once

#include <cmath>
#include <limits>

#include "fp.hpp"
#include "quat_impl.hpp"

namespace hamilton {

template <class T>
struct vec3;
template <class T>
struct quat;

namespace detail {

// sin(θ)/θ. Below θ = 2^(-digits/4) the next Taylor term θ⁴/120 is under ε/120, so the form
// 1 - θ²/6 is exact to rounding, and it avoids 0/0 at θ = 0. (A compile-time constant: no
// function-local static, so no guard on the hot path.)
template <class T>
inline constexpr T sinc_cut = pow2<T>(-std::numeric_limits<T>::digits / 4);
template <class T>
T sinc(T theta) noexcept {
    if (abs(theta) < sinc_cut<T>) return T(1) - theta * theta / T(6);
    return std::sin(theta) / theta;
}

// v * s, where a zero component stays exactly zero even if s is infinite (so exp(1000) is inf + 0i,
// not inf + NaN i).
template <class T>
vec3<T> scale_keep_zero(const vec3<T>& v, T s) noexcept {
    auto f = [s](T c) { return c == T(0) ? c : c * s; };
    return {f(v.x), f(v.y), f(v.z)};
}

template <class T>
inline constexpr T ln2 = static_cast<T>(0.693147180559945309417232121458176568L);

// |q| = 2^e |u| with u = 2^-e q, an exact rescaling and |u| in [1, 4). Where |q| lies outside the
// safe square range it is not usable as a T in ln|q| or |q|^t: rounded into the denormals it has
// lost digits (|dmin (1 + i)| rounds to dmin), or it overflows (|max (1 + i)|). Finite, nonzero q.
template <class T>
struct split_length {
    int e;
    T u;
};
template <class T>
split_length<T> split(const quat<T>& q) noexcept {
    const int e = std::ilogb(max_abs(q));
    const quat<T> u{std::ldexp(q.x, -e), std::ldexp(q.y, -e), std::ldexp(q.z, -e), std::ldexp(q.w, -e)};
    return {e, std::sqrt(length_squared(u))};
}
template <class T>
bool length_in_range(const quat<T>& q) noexcept {
    const T m = max_abs(q);
    return !(m > square_range<T>::limit || m < T(1) / square_range<T>::limit) || m == T(0) || is_inf(m);
}

// ln |q|. Near |q| = 1, ln |q| = ½ log1p(|q|² - 1) with |q|² - 1 = (w - 1)(w + 1) + |v|²: the
// subtraction w - 1 is exact there, so a unit quaternion's log has a real part of order ε θ², not ε.
// Outside the safe range, ln |q| = ln |u| + e ln 2 (split above).
template <class T>
T log_length(const quat<T>& q) noexcept {
    if (!length_in_range(q)) {
        const split_length<T> s = split(q);
        return std::log(s.u) + static_cast<T>(s.e) * ln2<T>;
    }
    const T n = length_squared(q);
    if (n > T(0.5) && n < T(2)) {
        const T d = (q.w - T(1)) * (q.w + T(1)) + (q.x * q.x + q.y * q.y + q.z * q.z);
        return T(0.5) * std::log1p(d);
    }
    return std::log(length(q));
}

// |q|^t. Outside the safe range |q|^t = |u|^t 2^(e t) (split above), with e t split exactly by fma
// into et + err, so no rounding of e t is exponentiated: 2^err = 1 + err ln 2 to rounding.
template <class T>
T length_pow(const quat<T>& q, T t) noexcept {
    if (length_in_range(q)) return std::pow(length(q), t);
    const split_length<T> s = split(q);
    const T e = static_cast<T>(s.e), et = e * t, err = std::fma(e, t, -et);
    return std::pow(s.u, t) * std::exp2(et) * (T(1) + err * ln2<T>);
}

}  // namespace detail

}  // namespace hamilton
