// SPDX-License-Identifier: MIT
// Internal: the machinery behind interpolation.hpp: the great-arc point used by slerp, sign alignment.
// The public header includes it first; it declares the class templates it works on, and its
// templates reach the public functions by argument-dependent lookup.
#pragma once

#include <cmath>

#include "fp.hpp"
#include "functions_impl.hpp"  // product_mod
#include "vec3_impl.hpp"       // max_abs

namespace hamilton {

template <class T>
struct quat;
template <class T>
struct vec3;

namespace detail {

// The point at parameter s on the great arc of the 4-D unit sphere from unit p toward unit q, where
// c = dot(p, q) and d = q - p (c >= 0) or q + p (c < 0).
//
// Why not sin((1 - s)Ω) / sin Ω p + sin(sΩ) / sin Ω q with Ω = acos(c): acos loses half the digits of
// a small Ω and the division by sin Ω blows up near Ω = 0 and Ω = π. Instead take e, the part of q
// orthogonal to p, and write the arc as cos(sΩ) p + sin(sΩ) e / |e|. Forming e from d is exact where
// it matters: d = q ∓ p has no rounding when q ≈ ±p (Sterbenz), and e = d - (p·d) p then carries
// relative error ε even when |e| = sin Ω is tiny. Ω = atan2(|e|, c) is accurate at every angle.
// Returns p exactly when e = 0 with c >= 0 (p = q); the caller handles e = 0 with c < 0 (p = -q).
// (2 atan(sin Ω / (1 + c)) is cheaper than atan2 but measured 3.15 ulps against slerp's bound of 3
// over 10^6 float samples; atan2 stays.)
template <class T>
inline quat<T> arc_point(const quat<T>& p, const quat<T>& d, T c, T s) noexcept {
    const quat<T> e = d - dot(p, d) * p;
    const T sin_omega = length(e);
    if (is_zero(sin_omega)) return p;
    const T h = s * std::atan2(sin_omega, c);
    return std::cos(h) * p + std::sin(h) * (e / sin_omega);
}

// -q when dot(p, q) < 0, else q: the sign of q nearest p.
template <class T>
constexpr quat<T> align(const quat<T>& p, const quat<T>& q) noexcept {
    return dot(p, q) < T(0) ? -q : q;
}


// |ω| dt, reduced mod 4π (the period of exp(θ/2) in θ) where it overflows, also where |ω| itself
// does (ω = max (1, 1, 0)): then |ω| = m |ω / m| with m = max_abs(ω). An infinite ω or dt gives an
// infinite angle (or NaN), so the rotation is NaN: there is no angle to turn by.
template <class T>
T turn_angle(const vec3<T>& omega, T dt) noexcept {
    const T len = length(omega);
    if (!is_finite(dt)) return len * dt;
    if (is_finite(len)) return product_mod(len, dt, T(4) * pi<T>);
    const T m = max_abs(omega.x, omega.y, omega.z);
    if (!is_finite(m)) return len * dt;
    const T r = length(omega / m), rdt = r * dt;  // r in [1, √3]
    return product_mod(m, is_finite(rdt) ? rdt : dt, T(4) * pi<T>);
}
}  // namespace detail

}  // namespace hamilton
