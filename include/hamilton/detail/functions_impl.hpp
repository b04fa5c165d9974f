// SPDX-License-Identifier: MIT
// Internal: the machinery behind functions.hpp: sinc, exact rescaled lengths for log and pow.
// (fwd.hpp: how it meets the public header.)
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

#include "fp.hpp"
#include "fwd.hpp"
#include "quat_impl.hpp"

namespace hamilton {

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
    auto f = [s](T c) { return is_zero(c) ? c : c * s; };
    return {f(v.x), f(v.y), f(v.z)};
}

template <class T>
inline constexpr T ln2 = static_cast<T>(0.693147180559945309417232121458176568L);

// e^w with its limits stated rather than left to the library: +inf above ln(max), 0 below the
// smallest subnormal's log (and for -inf). Under -ffast-math g++ inlines long double exp as x87 code
// that gives NaN for an infinite or huge |w|.
template <class T>
T exp_real(T w) noexcept {
    using lim = std::numeric_limits<T>;
    constexpr T top = static_cast<T>(lim::max_exponent) * ln2<T>;                         // > ln(max)
    constexpr T bottom = static_cast<T>(lim::min_exponent - lim::digits - 1) * ln2<T>;  // < ln(denorm_min)
    if (w > top) return inf_value<T>();  // +inf too
    if (w < bottom) return T(0);          // -inf too
    return std::exp(w);
}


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
    return !(m > square_range<T>::limit || m < T(1) / square_range<T>::limit) || is_zero(m) || is_inf(m);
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
    const T e = static_cast<T>(s.e);
#if HAMILTON_DETAIL_FAST_MATH
    // Fast math may split fma(e, t, -e t) into a rounded product and a sum (clang does), which makes
    // the residual 0 and costs |e t| ulps in exp2. Veltkamp's split t = th + tl, behind barriers, has
    // half of t's digits in th, so e th is exact (|e| < 2^15) and 2^(e t) = 2^(e th) 2^(e tl). A |t|
    // above 2^16 over- or underflows whatever the rounding (|e| is large on this path).
    if (abs(t) <= T(65536)) {
        constexpr T c = T(std::uint64_t{1} << ((std::numeric_limits<T>::digits + 1) / 2)) + T(1);
        const T p = barrier(t * c), th = barrier(p - barrier(p - t)), tl = t - th;
        return std::pow(s.u, t) * std::exp2(e * th) * std::exp2(e * tl);
    }
#endif
    const T et = e * t, err = std::fma(e, t, -et);
    return std::pow(s.u, t) * std::exp2(et) * (T(1) + err * ln2<T>);
}

// The principal logarithm for q without NaN and with max_abs(q) <= max / 4 or infinite (log()
// handles the rest). Never recursive, so no input can make log() recurse.
template <class T>
quat<T> log_core(const quat<T>& q) noexcept {
    const vec3<T> v = vector_part(q);
    const T theta = length(v);
    const T re = log_length(q);
    if (is_zero(theta)) return {q.w < T(0) ? pi<T> : T(0), T(0), T(0), re};
    // (v / θ) atan2(θ, w): no 0/0, and accurate for tiny θ, where atan2 ≈ θ / w.
    return {normalize(v) * std::atan2(theta, q.w), re};
}

// The angle a b for finite a and b; where a b overflows, a finite angle congruent to it mod period
// (> 0): then the smaller factor y is above 1 in magnitude and a b = (x mod (period / |y|)) |y| up to
// the rounding of period / |y|. No digit of such an angle is meaningful; the point is that it is finite.
template <class T>
T product_mod(T a, T b, T period) noexcept {
    const T p = a * b;
    if (is_finite(p)) return p;
    const T x = abs(a) < abs(b) ? b : a, y = abs(a) < abs(b) ? a : b;
    return std::fmod(x, period / abs(y)) * abs(y) * (y < T(0) ? T(-1) : T(1));
}

// q^t for q without NaN, max_abs(q) <= max / 4 or infinite, and finite t other than 0 and 1 (pow()
// handles the rest). Never recursive.
template <class T>
quat<T> pow_core(const quat<T>& q, T t) noexcept {
    if (is_zero(max_abs(q))) return t > T(0) ? quat<T>{0, 0, 0, 0} : quat<T>::real(inf_value<T>());
    const vec3<T> v = vector_part(q);
    const T theta = length(v);
    // Polar form rather than exp(t log q): |q|^t by std::pow is accurate to an ulp, whereas rounding
    // t ln|q| first and exponentiating it loses |t ln|q|| ulps (35 ulps at |q| = 1e30, t = ½).
    const T mag = length_pow(q, t);
    const T phi = std::atan2(theta, q.w);
    const T tphi = trig_angle(product_mod(t, phi, T(2) * pi<T>));
    const vec3<T> axis = theta > T(0) ? normalize(v) : vec3<T>{q.w < T(0) ? T(1) : T(0), T(0), T(0)};
    return {scale_keep_zero(axis * std::sin(tphi), mag), mag * std::cos(tphi)};
}
}  // namespace detail

}  // namespace hamilton
