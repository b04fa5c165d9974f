// SPDX-License-Identifier: MIT
// exp, log, pow and sqrt of general (not only unit) quaternions (source document sections 11 and 12).
// Conventions as in quat.hpp. Each takes w + v with v = (x, y, z) and writes θ = |v|, v̂ = v / θ.
#pragma once

#include <cmath>
#include <limits>

#include "quat.hpp"
#include "detail/functions_impl.hpp"

namespace hamilton {

/// e^q = e^w (cos θ + v̂ sin θ) for any quaternion (section 12). For a pure q = (θ/2) û this is the
/// rotation by θ about the unit axis û; exp(0) = 1. Overflows only where e^w does; exp(-inf) = 0,
/// exp(+inf + 0i) = +inf; an infinite vector part or any NaN gives a NaN quaternion.
template <class T>
quat<T> exp(const quat<T>& q) noexcept {
    if (detail::has_nan(q)) return detail::nan_quat<T>();
    const vec3<T> v = vector_part(q);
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
    if (m > std::numeric_limits<T>::max() / 4 && !detail::is_inf(m)) {
        // |q| or |v| could overflow (finite q near the top of the range): log q = log(q / 2) + ln 2.
        quat<T> r = log(q * T(0.5));
        r.w += std::log(T(2));
        return r;
    }
    const vec3<T> v = vector_part(q);
    const T theta = length(v);
    const T re = detail::log_length(q);
    if (theta == T(0)) return {q.w < T(0) ? detail::pi<T> : T(0), T(0), T(0), re};
    // (v / θ) atan2(θ, w): no 0/0, and accurate for tiny θ, where atan2 ≈ θ / w.
    return {normalize(v) * std::atan2(theta, q.w), re};
}

/// q^t = exp(t log q) for real t, on the principal branch of log: |q|^t (cos tφ + v̂ sin tφ) with
/// φ = atan2(|v|, w) in [0, π] (v̂ = i for a negative real q, as in log). pow(q, 0) = 1 for every q
/// (as std::pow), pow(q, 1) = q, pow(0, t > 0) = 0, pow(0, t < 0) = +inf; other NaN in gives NaN out.
/// pow(q, 0.5) agrees with sqrt(q) to rounding. Infinite components follow IEEE arithmetic on the
/// polar form (components may be ±inf where the exact limit has 0); sqrt treats them exactly.
template <class T, class S, detail::if_scalar<S> = 0>
quat<T> pow(const quat<T>& q, S exponent) noexcept {
    const T t = static_cast<T>(exponent);
    if (t == T(0)) return quat<T>{};
    if (detail::has_nan(q) || detail::is_nan(t)) return detail::nan_quat<T>();
    if (t == T(1)) return q;
    const T m = detail::max_abs(q);
    if (m > std::numeric_limits<T>::max() / 4 && !detail::is_inf(m)) {
        // |q| or |v| could overflow (finite q near the top of the range): q^t = (q / 2)^t 2^t.
        const quat<T> h = pow(q * T(0.5), t);
        const T f = std::pow(T(2), t);
        return {detail::scale_keep_zero(vector_part(h), f), h.w * f};
    }
    if (detail::max_abs(q) == T(0)) return t > T(0) ? quat<T>{0, 0, 0, 0} : quat<T>::real(std::numeric_limits<T>::infinity());
    const vec3<T> v = vector_part(q);
    const T theta = length(v);
    // Polar form rather than exp(t log q): |q|^t by std::pow is accurate to an ulp, whereas rounding
    // t ln|q| first and exponentiating it loses |t ln|q|| ulps (35 ulps at |q| = 1e30, t = ½).
    const T mag = detail::length_pow(q, t);
    const T phi = std::atan2(theta, q.w);
    const T tphi = t * phi;
    const vec3<T> axis = theta > T(0) ? normalize(v) : vec3<T>{q.w < T(0) ? T(1) : T(0), T(0), T(0)};
    return {detail::scale_keep_zero(axis * std::sin(tphi), mag), mag * std::cos(tphi)};
}

/// The square root by the document's branch rule (section 11, step 2): the root with positive real
/// part; if every root has real part 0 (q = -r, r > 0), the root +√r i; sqrt(0) = 0.
/// sqrt(q)² = q to a few ulps of |q| everywhere, including just off the negative real axis.
/// A quaternion with infinite components has the infinite root in the direction of sqrt(normalize(q)).
template <class T>
quat<T> sqrt(const quat<T>& q) noexcept {
    if (detail::has_nan(q)) return detail::nan_quat<T>();
    const T m = detail::max_abs(q);
    if (m == T(0)) return {T(0), T(0), T(0), T(0)};
    if (detail::is_inf(m)) {
        const quat<T> s = sqrt(normalize(q));
        const T inf = std::numeric_limits<T>::infinity();
        return {detail::scale_keep_zero(vector_part(s), inf), s.w == T(0) ? T(0) : inf};
    }
    if (m > detail::square_range<T>::limit || m < T(1) / detail::square_range<T>::limit) {
        // sqrt(4^-k q) 2^k: an exact rescaling that keeps tiny (denormal) and huge q accurate.
        const int k = std::ilogb(m) / 2;
        const quat<T> s = sqrt(quat<T>{std::ldexp(q.x, -2 * k), std::ldexp(q.y, -2 * k),
                                       std::ldexp(q.z, -2 * k), std::ldexp(q.w, -2 * k)});
        return {std::ldexp(s.x, k), std::ldexp(s.y, k), std::ldexp(s.z, k), std::ldexp(s.w, k)};
    }
    const vec3<T> v = vector_part(q);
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
    if (nv == T(0)) return {t, T(0), T(0), T(0)};  // q = -r: every root is pure; choose +√r i
    return {(v / nv) * t, nv / (T(2) * t)};
}

}  // namespace hamilton
