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
    // v̂ sin θ, formed so that no intermediate overflows or underflows; normalize(v) is v / θ, and
    // stays 1 in length where fast math would turn v / θ into v · (1/θ) with 1/θ flushed to 0.
    const T angle = detail::trig_angle(theta);
    const vec3<T> s = theta < T(1) ? v * detail::sinc(theta) : normalize(v) * std::sin(angle);
    const T ew = detail::exp_real(q.w);
    return {detail::scale_keep_zero(s, ew), ew * std::cos(angle)};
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
template <class T, class S, detail::if_arithmetic<S> = 0>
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
        return {detail::scale_keep_zero(vector_part(h), f), h.w * f};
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
        const T inf = detail::inf_value<T>();
        return {detail::scale_keep_zero(vector_part(s), inf), detail::is_zero(s.w) ? T(0) : inf};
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
    if (detail::is_zero(nv)) return {t, T(0), T(0), T(0)};  // q = -r: every root is pure; choose +√r i
    return {(v / nv) * t, nv / (T(2) * t)};
}

}  // namespace hamilton
