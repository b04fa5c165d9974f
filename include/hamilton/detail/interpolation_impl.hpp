// SPDX-License-Identifier: MIT
// Internal: the machinery behind interpolation.hpp: the great-arc point used by slerp, sign alignment.
// The public header includes it first; it declares the class templates it works on, and its
// templates reach the public functions by argument-dependent lookup.
#pragma once

#include <cmath>

#include "fp.hpp"

namespace hamilton {

template <class T>
struct quat;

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
    if (sin_omega == T(0)) return p;
    const T h = s * std::atan2(sin_omega, c);
    return std::cos(h) * p + std::sin(h) * (e / sin_omega);
}

// -q when dot(p, q) < 0, else q: the sign of q nearest p.
template <class T>
constexpr quat<T> align(const quat<T>& p, const quat<T>& q) noexcept {
    return dot(p, q) < T(0) ? -q : q;
}

}  // namespace detail

}  // namespace hamilton
