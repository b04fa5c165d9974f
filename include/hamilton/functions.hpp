// SPDX-License-Identifier: MIT
// exp, log, pow and sqrt of general (not only unit) quaternions (source document sections 11 and 12).
// Conventions as in quat.hpp. Each takes w + v with v = (x, y, z) and writes θ = |v|, v̂ = v / θ.
#pragma once

#include <cmath>
#include <limits>

#include "quat.hpp"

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
    const T e = static_cast<T>(s.e), et = e * t, err = std::fma(e, t, -et);
    return std::pow(s.u, t) * std::exp2(et) * (T(1) + err * ln2<T>);
}


// The principal logarithm for q without NaN and with max_abs(q) <= max / 4 or infinite (log()
// handles the rest). Never recursive, so no input can make log() recurse.
template <class T>
quat<T> log_core(const quat<T>& q) noexcept {
    const vec3<T> v = vector(q);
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
    if (is_zero(max_abs(q))) return t > T(0) ? quat<T>{0, 0, 0, 0} : quat<T>::real(std::numeric_limits<T>::infinity());
    const vec3<T> v = vector(q);
    const T theta = length(v);
    // Polar form rather than exp(t log q): |q|^t by std::pow is accurate to an ulp, whereas rounding
    // t ln|q| first and exponentiating it loses |t ln|q|| ulps (35 ulps at |q| = 1e30, t = ½).
    const T mag = length_pow(q, t);
    const T phi = std::atan2(theta, q.w);
    const T tphi = product_mod(t, phi, T(2) * pi<T>);
    const vec3<T> axis = theta > T(0) ? normalize(v) : vec3<T>{q.w < T(0) ? T(1) : T(0), T(0), T(0)};
    return {scale_keep_zero(axis * std::sin(tphi), mag), mag * std::cos(tphi)};
}
}  // namespace detail

/// e^q = e^w (cos θ + v̂ sin θ) for any quaternion (section 12). For a pure q = (θ/2) û this is the
/// rotation by θ about the unit axis û; exp(0) = 1. Overflows only where e^w does; exp(-inf) = 0,
/// exp(+inf + 0i) = +inf; an infinite vector part or any NaN gives a NaN quaternion.
template <class T>
quat<T> exp(const quat<T>& q) noexcept {
    if (detail::has_nan(q)) return detail::nan_quat<T>();
    const vec3<T> v = vector(q);
    const T theta = length(v);
    // v̂ sin θ, formed so that no intermediate overflows or underflows.
    const vec3<T> s = theta < T(1) ? v * detail::sinc(theta) : (v / theta) * std::sin(theta);
    const T ew = std::exp(q.w);
    return {detail::scale_keep_zero(s, ew), ew * std::cos(theta)};
}

/// The principal logarithm ln|q| + v̂ atan2(θ, w), with the vector part's length in [0, π].
/// log(-r) for a negative real -r is ln r + πi (the axis is undefined there; i is chosen, matching
/// sqrt). log(0) = -inf; a q with an infinite component has real part +inf. NaN in, NaN out.
template <class T>
quat<T> log(const quat<T>& q) noexcept {
    if (detail::has_nan(q)) return detail::nan_quat<T>();
    const T m = detail::max_abs(q);
    if (m > (std::numeric_limits<T>::max)() / 4 && detail::is_finite(m)) {
        // |q| or |v| could overflow (finite q near the top of the range): log q = log(q / 2) + ln 2.
        // One halving brings every component below max / 4, so log_core takes no such branch.
        quat<T> r = detail::log_core(q * T(0.5));
        r.w += detail::ln2<T>;
        return r;
    }
    return detail::log_core(q);
}

/// q^t = exp(t log q) for real t, on the principal branch of log: |q|^t (cos tφ + v̂ sin tφ) with
/// φ = atan2(|v|, w) in [0, π] (v̂ = i for a negative real q, as in log). pow(q, 0) = 1 for every q
/// (as std::pow), pow(q, 1) = q, pow(0, t > 0) = 0, pow(0, t < 0) = +inf; other NaN in gives NaN out.
/// t = ±inf: the real std::pow(|q|, t) (0, 1 or +inf), since tφ has no limit; std::pow(-1, ±inf) = 1
/// is the same rule. Where tφ overflows (a huge t) the angle is reduced mod 2π first: the result has
/// length |q|^t, and its direction no correct digits. pow(q, 0.5) agrees with sqrt(q) to rounding.
/// Infinite components follow IEEE arithmetic on the polar form (components may be ±inf where the
/// exact limit has 0); sqrt treats them exactly.
template <class T, class S, detail::if_scalar<S> = 0>
quat<T> pow(const quat<T>& q, S exponent) noexcept {
    const T t = static_cast<T>(exponent);
    // NaN first: under -ffinite-math-only a comparison with NaN may come out true.
    if (detail::is_nan(t)) return detail::nan_quat<T>();
    if (detail::is_zero(t)) return quat<T>{};
    if (detail::has_nan(q)) return detail::nan_quat<T>();
    if (detail::equal(t, T(1))) return q;
    if (detail::is_inf(t)) return quat<T>::real(std::pow(length(q), t));
    const T m = detail::max_abs(q);
    if (m > (std::numeric_limits<T>::max)() / 4 && detail::is_finite(m)) {
        // |q| or |v| could overflow (finite q near the top of the range): q^t = (q / 2)^t 2^t. One
        // halving brings every component below max / 4, so pow_core takes no such branch.
        const quat<T> h = detail::pow_core(q * T(0.5), t);
        const T f = std::pow(T(2), t);
        return {detail::scale_keep_zero(vector(h), f), h.w * f};
    }
    return detail::pow_core(q, t);
}

/// The square root by the document's branch rule (section 11, step 2): the root with positive real
/// part; if every root has real part 0 (q = -r, r > 0), the root +√r i; sqrt(0) = 0.
/// sqrt(q)² = q to a few ulps of |q| everywhere, including just off the negative real axis.
/// A quaternion with infinite components has the infinite root in the direction of sqrt(normalize(q)).
template <class T>
quat<T> sqrt(const quat<T>& q) noexcept {
    if (detail::has_nan(q)) return detail::nan_quat<T>();
    const T m = detail::max_abs(q);
    if (detail::is_zero(m)) return {T(0), T(0), T(0), T(0)};
    if (detail::is_inf(m)) {
        const quat<T> s = sqrt(normalize(q));
        const T inf = std::numeric_limits<T>::infinity();
        return {detail::scale_keep_zero(vector(s), inf), detail::is_zero(s.w) ? T(0) : inf};
    }
    if (m > detail::square_range<T>::limit || m < T(1) / detail::square_range<T>::limit) {
        // sqrt(4^-k q) 2^k: an exact rescaling that keeps tiny (denormal) and huge q accurate.
        const int k = std::ilogb(m) / 2;
        const quat<T> s = sqrt(quat<T>{std::ldexp(q.x, -2 * k), std::ldexp(q.y, -2 * k),
                                       std::ldexp(q.z, -2 * k), std::ldexp(q.w, -2 * k)});
        return {std::ldexp(s.x, k), std::ldexp(s.y, k), std::ldexp(s.z, k), std::ldexp(s.w, k)};
    }
    const vec3<T> v = vector(q);
    const T r = length(q);
    if (q.w >= T(0)) {
        // No cancellation in r + w: a = sqrt((r + w) / 2), and the vector part v / (2a).
        const T a = std::sqrt((r + q.w) / T(2));
        return {v / (T(2) * a), a};
    }
    // w < 0: r + w cancels. The root's vector length t = sqrt((r - w) / 2) has no cancellation, and
    // its real part is |v| / (2t) because (r + w)(r - w) = |v|².
    const T t = std::sqrt((r - q.w) / T(2));
    const T nv = length(v);
    if (detail::is_zero(nv)) return {t, T(0), T(0), T(0)};  // q = -r: every root is pure; choose +√r i
    return {(v / nv) * t, nv / (T(2) * t)};
}

}  // namespace hamilton
