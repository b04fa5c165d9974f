// SPDX-License-Identifier: MIT
// Internal: the machinery behind dualquat.hpp, written on (real, dual) quaternion pairs so it needs
// no dualquat type: normalization onto the unit dual quaternions, the rigid-matrix test, screw
// parameters, the screw power behind sclerp, and the blend accumulation.
#pragma once

#include <cmath>
#include <limits>

#include "../mat3.hpp"
#include "../mat4.hpp"
#include "../quat.hpp"
#include "../rotation.hpp"
#include "../vec3.hpp"
#include "fp.hpp"

namespace hamilton::detail {

/// A (real, dual) pair as the kernels return it.
template <class T>
struct dq_parts {
    quat<T> real;
    quat<T> dual;
};

template <class T>
constexpr dq_parts<T> nan_dq() noexcept {
    return {nan_quat<T>(), nan_quat<T>()};
}

// 2 vec(d r̄) / |r|²: the translation of the rigid motion (r, d), for any non-zero finite r. With
// r̄ = (-r_v, r_w), vec(d r̄) = r_w d_v - d_w r_v + r_v × d_v. An exact power-of-two rescaling of both
// parts (which leaves the ratio unchanged) keeps |r|² in range; a zero or non-finite r gives NaN.
template <class T>
constexpr vec3<T> dq_translation(const quat<T>& r_any, const quat<T>& d_any) noexcept {
    const T s = square_scale(max_abs(r_any));
    const quat<T> r = scaled(r_any, s), d = scaled(d_any, s);
    const T n = length_squared(r);
    if (!greater(n, T(0)) || is_inf(n)) return nan_vec3<T>();
    const vec3<T> rv{r.x, r.y, r.z}, dv{d.x, d.y, d.z};
    const vec3<T> v = r.w * dv - d.w * rv + cross(rv, dv);
    return v * (T(2) / n);
}

// q w with each product rounded before blend sums it. Contracted, r += q w became fma(q, w, r) in
// one inlining context and not in another (g++ -O3 -march=native), so blend of (a, b) and of
// (a, -b), the same sum, differed in the last bit; rounded terms sum alike everywhere.
template <class T>
quat<T> rounded_scaled(const quat<T>& q, T w) noexcept {
    return {rounded(q.x * w), rounded(q.y * w), rounded(q.z * w), rounded(q.w * w)};
}

// The unit dual quaternion nearest in the sense of Kavan et al. 2008: r' = r / |r|, d' = d / |r|, then
// the part of d' along r' removed, d' -= r' (r' · d'), so that r' · d' = 0 (to rounding). This is the
// exact normalization (r + εd) / |r + εd| with |r + εd| = |r| + ε (r · d) / |r|. A zero real part
// gives the identity; NaN anywhere gives NaN; an infinite real part gives its direction (as
// quat normalize) and a dual part divided by infinity.
template <class T>
dq_parts<T> dq_normalize_guarded(const quat<T>& r, const quat<T>& d) noexcept {
    if (has_nan(r) || has_nan(d)) return nan_dq<T>();
    const T len = length(r);
    if (is_zero(len)) return {quat<T>{}, quat<T>{T(0), T(0), T(0), T(0)}};
    const quat<T> ru = normalize(r);
    const quat<T> du = is_inf(len) ? d * T(0) : d / len;
    return {ru, du - ru * dot(ru, du)};
}
template <class T>
dq_parts<T> dq_normalize(const quat<T>& r, const quat<T>& d) noexcept {
    const T n = length_squared(r);
    if (squares_in_range(n) && !has_nan(d)) {  // the common case: the guarded path's arithmetic
        const T len = std::sqrt(n);
        const quat<T> ru{r.x / len, r.y / len, r.z / len, r.w / len};
        const quat<T> du{d.x / len, d.y / len, d.z / len, d.w / len};
        return {ru, du - ru * dot(ru, du)};
    }
    return dq_normalize_guarded(r, d);
}

// The rigid transform of a 4×4 matrix, or false: the bottom row must be exactly 0 0 0 1, every entry
// finite, the linear part orthonormal to within `tolerance` (max |MᵀM - I| entry) with det > 0.
template <class T>
bool dq_from_rigid(const mat4<T>& m, T tolerance, quat<T>& rotation, vec3<T>& translation) noexcept {
    for (T e : m.data)
        if (is_nan(e) || is_inf(e)) return false;
    if (!equal(m(3, 0), T(0)) || !equal(m(3, 1), T(0)) || !equal(m(3, 2), T(0)) ||
        !equal(m(3, 3), T(1)))
        return false;
    const mat3<T> a = m.linear();
    for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t j = i; j < 3; ++j) {
            const T g = dot(a.column(i), a.column(j)) - (i == j ? T(1) : T(0));
            if (!less_equal(abs(g), tolerance)) return false;
        }
    if (!greater(determinant(a), T(0))) return false;
    rotation = shepperd(a);
    translation = m.translation();
    return true;
}

// The screw of a unit dual quaternion (r, d), r taken with w >= 0 so the angle is in [0, π]:
// l = r_v / |r_v|, θ = 2 atan2(|r_v|, r_w), pitch = t · l (t the translation), and moment = p × l
// for the point p of the axis nearest the origin, p = ½ (t - (t·l) l + cot(θ/2) l × t), i.e.
// moment = ½ (t × l + cot(θ/2) (t - (t·l) l)). A zero rotation (|r_v| == 0) is a pure translation:
// axis t / |t| (or +x for t = 0), angle 0, pitch |t|, moment 0. Screw is the aggregate
// {axis, angle, pitch, moment} (hamilton::screw<T>).
template <class Screw, class T>
Screw dq_to_screw(const quat<T>& r_in, const quat<T>& d_in) noexcept {
    if (has_nan(r_in) || has_nan(d_in)) return {nan_vec3<T>(), quiet_nan<T>(), quiet_nan<T>(), nan_vec3<T>()};
    const bool flip = r_in.w < T(0);
    const quat<T> r = flip ? -r_in : r_in, d = flip ? -d_in : d_in;
    const vec3<T> t = dq_translation(r, d);
    const vec3<T> rv{r.x, r.y, r.z};
    const T s = length(rv);
    if (is_zero(s)) {
        const T lt = length(t);
        if (is_zero(lt)) return {vec3<T>{T(1), T(0), T(0)}, T(0), T(0), vec3<T>{}};
        return {t / lt, T(0), lt, vec3<T>{}};
    }
    const vec3<T> l = rv / s;
    const T pitch = dot(t, l);
    const vec3<T> moment = T(0.5) * (cross(t, l) + (r.w / s) * (t - pitch * l));
    return {l, T(2) * std::atan2(s, r.w), pitch, moment};
}

// The unit dual quaternion of a screw: r = (sin(θ/2) l, cos(θ/2)),
// d = (½ pitch cos(θ/2) l + sin(θ/2) m, -½ pitch sin(θ/2)), with the moment's component along l
// removed first (a Plücker line has m ⟂ l).
template <class T>
dq_parts<T> dq_from_screw(const vec3<T>& unit_axis, T angle, T pitch, const vec3<T>& moment) noexcept {
    const vec3<T> m = moment - dot(moment, unit_axis) * unit_axis;
    const T sn = std::sin(angle / T(2)), cs = std::cos(angle / T(2));
    return {quat<T>{sn * unit_axis, cs}, quat<T>{(T(0.5) * pitch * cs) * unit_axis + sn * m, T(-0.5) * pitch * sn}};
}

// Δ^t for a unit dual quaternion Δ = (r, d) with r_w >= 0, along its screw, without forming the screw
// axis's moment (which diverges as the angle goes to 0). With φ = θ/2 = atan2(s, c), s = |r_v|,
// c = r_w, l = r_v / s, p the pitch and ρ = sin(tφ) / s (ρ = t at s = 0):
//   real = (sin(tφ) l, cos(tφ)),
//   dual = (ρ d_v + ½ p l (t cos(tφ) - c ρ), t ρ d_w).
// The factor t cos(tφ) - c ρ is O(φ²) and is computed with an absolute error of a few ε, which
// the product with ½ p l (of size |translation|) turns into an error of a few ε |translation|: the
// size of the result's own rounding. At s == 0 the factor is exactly 0 and the pure translation
// Δ^t = (1, t d) comes out; near a half turn c -> 0 and nothing divides by it.
template <class T>
dq_parts<T> dq_screw_power(const quat<T>& r, const quat<T>& d, T t) noexcept {
    const vec3<T> rv{r.x, r.y, r.z}, dv{d.x, d.y, d.z};
    const T s = length(rv);
    if (is_zero(s)) return {quat<T>{}, d * t};
    const T phi = std::atan2(s, r.w);
    const T sn = std::sin(t * phi), cs = std::cos(t * phi);
    const T rho = sn / s;
    const vec3<T> l = rv / s;
    const vec3<T> trans = dq_translation(r, d);
    const T factor = t * cs - r.w * rho;
    const vec3<T> dual_v = rho * dv + (T(0.5) * dot(trans, l) * factor) * l;
    return {quat<T>{sn * l, cs}, quat<T>{dual_v, t * rho * d.w}};
}

}  // namespace hamilton::detail
