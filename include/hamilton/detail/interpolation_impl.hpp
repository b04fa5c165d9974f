// SPDX-License-Identifier: MIT
// Internal: the machinery behind interpolation.hpp: the great-arc point used by slerp, sign alignment.
// The public header includes it first; it declares the class templates it works on, and its
// templates reach the public functions by argument-dependent lookup.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "fp.hpp"
#include "functions_impl.hpp"  // product_mod
#include "quat_impl.hpp"       // quat_v4, divided, normalize_guarded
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
// relative error ε even when |e| = sin Ω is tiny. Returns p exactly when e = 0 with c >= 0 (p = q);
// the caller handles e = 0 with c < 0 (p = -q).
//
// This is the general form, for c < 0 (the long way of slerp_no_flip, Ω in (π/2, π]) and for the rare
// |e| too small to square (arc_point_near's cold path): Ω = atan2(|e|, c) is accurate at every angle.
// (2 atan(sin Ω / (1 + c)) is cheaper than atan2 but measured 3.15 ulps against slerp's bound of 3
// over 10^6 float samples; atan2 stays.)
template <class T>
quat<T> arc_point(const quat<T>& p, const quat<T>& d, T c, T s) noexcept {
    const quat<T> e = d - dot(p, d) * p;
    const T sin_omega = length(e);
    if (is_zero(sin_omega)) return p;
    const T h = s * std::atan2(sin_omega, c);
    return std::cos(h) * p + std::sin(h) * (e / sin_omega);
}
template <class T>
HAMILTON_DETAIL_COLD quat<T> arc_point_cold(const quat<T>& p, const quat<T>& d, T c, T s) noexcept {
    return arc_point(p, d, c, s);
}

// sin h and cos h from one call where the C library declares sincos (glibc: g++ turns a sin and a
// cos of the same argument into that call by itself, clang does not); glibc computes the pair by the
// same code as sin and cos, so the results are theirs.
template <class T>
HAMILTON_DETAIL_INLINE void sin_cos(T h, T& sin_h, T& cos_h) noexcept {
#if defined(__GLIBC__) && defined(__USE_GNU)  // declared under _GNU_SOURCE, which C++ on glibc sets
    if constexpr (std::is_same_v<T, float>) {
        ::sincosf(h, &sin_h, &cos_h);
    } else if constexpr (std::is_same_v<T, double>) {
        ::sincos(h, &sin_h, &cos_h);
    } else {
        ::sincosl(h, &sin_h, &cos_h);
    }
#else
    sin_h = std::sin(h);
    cos_h = std::cos(h);
#endif
}

// float slerp's arc angle, and the sine and cosine of s times it, in double from polynomials: no
// call into <cmath> on the fast path, so slerp inlines whole and the batch kernel vectorizes the
// very same expressions (slerp_kernel). Fitted by Chebyshev interpolation; the coefficients are the
// nearest doubles. Their errors are below a fiftieth of a float ulp, so the float results round as
// if the functions were exact (`accuracy --only slerp`: the same bounds, smaller errors).
//
// asin(x) for x in [0, 0.75] (arc_point_near's arguments are at most √½ for unit input):
// x + x z P(z), z = x², P of degree 9; relative error below 1.3e-9 (float ulp: 6e-8).
// z is x² as the caller has it (slerp: |e|² for x = |e|, c² rounded to float for x = c); a relative
// error δ in z moves the result by less than δ/10 of it.
inline double asin_poly(double x, double z) noexcept {
    // Estrin's scheme: a dependency chain of five products where Horner's has ten (the scalar
    // slerp waits for it; the batch kernel does not mind).
    const double z2 = z * z, z4 = z2 * z2;
    const double p01 = 0.0750003902924328 * z + 0.16666666556615375;
    const double p23 = 0.030883762141065373 * z + 0.04462025626973641;
    const double p45 = 0.052342805635302116 * z + 0.016792190006492853;
    const double p67 = 0.29816849586388444 * z - 0.11610511078476471;
    const double p89 = 0.20139984607254405 * z - 0.3417114565189149;
    const double p03 = p23 * z2 + p01, p47 = p67 * z2 + p45;
    const double p = (p89 * z4 + p47) * z4 + p03;
    return x + x * z * p;
}
// sin h and cos h for |h| <= 1.6 (slerp's h = sΩ with |s| <= 1 and Ω <= π/2): h + h u S(u) and
// 1 + u C(u), u = h², S and C of degree 4 (Estrin's scheme too); errors below 1.4e-10 and 1.2e-9
// (absolute).
inline constexpr float sin_cos_poly_s_max = 1;  // |s| for which |sΩ| <= 1.6
inline void sin_cos_poly(double h, double& sin_h, double& cos_h) noexcept {
    const double u = h * h, u2 = u * u;
    const double s01 = 0.008333332679824697 * u - 0.16666666663321525;
    const double s23 = 2.7534889966899014e-06 * u - 0.00019841065356598702;
    const double c01 = 0.04166665821055951 * u - 0.4999999995671701;
    const double c23 = 2.477254619924554e-05 * u - 0.0013888624241932563;
    const double ps = (-2.404443376470433e-08 * u2 + s23) * u2 + s01;
    const double pc = (-2.6251312391673946e-07 * u2 + c23) * u2 + c01;
    sin_h = h + h * u * ps;
    cos_h = 1 + u * pc;
}
// Where float slerp takes these polynomials: float is binary32 and double binary64.
template <class T>
inline constexpr bool polynomial_arc = std::is_same_v<T, float> && fp_format<float> == 1 && fp_format<double> == 2;

// c ? x : y from the bits, which no compiler turns into a branch: with ?: g++ moves an operand's
// computation into the selected arm, where an operation that could trap (1 - t, a conversion)
// keeps the branch, and the batch kernel's loop scalar.
inline float select_bits(bool c, float x, float y) noexcept {
    std::uint32_t ux, uy;
    std::memcpy(&ux, &x, sizeof ux);
    std::memcpy(&uy, &y, sizeof uy);
    const std::uint32_t mask = 0u - static_cast<std::uint32_t>(c), r = (ux & mask) | (uy & ~mask);
    float f;
    std::memcpy(&f, &r, sizeof f);
    return f;
}

// Ω from |e|² = n, c and |e| = sin_omega (floats, n in squares_in_range): asin(|e|) where |e| < c
// (Ω < 45°), else π/2 - asin(c), each argument clamped to 1 (non-unit input stays finite), with
// x² given as n and c² (rounded to float) so that the polynomial need not wait for a square root.
// Two spellings of the same arithmetic: arc_angle_branch for slerp() (a branch the predictor
// learns, so that asin(c) need not wait for |e|²), arc_angle_select for the batch kernel (no branch
// in its loop: float selects, and the second form as 1 π/2 + asin(-c) with a selected
// coefficient). asin_poly is odd in x bit for bit (every rounding is symmetric), so 0 π/2 + a and
// 1 π/2 + asin_poly(-c) are a and π/2 - asin_poly(c) exactly: the same bits.
HAMILTON_DETAIL_INLINE double arc_angle_branch(float n, float c, float sin_omega) noexcept {
    if (n < c * c)
        return asin_poly(static_cast<double>(sin_omega < 1.0f ? sin_omega : 1.0f), static_cast<double>(n < 1.0f ? n : 1.0f));
    const float x = c < 1.0f ? c : 1.0f;
    return pi<double> / 2 - asin_poly(static_cast<double>(x), static_cast<double>(x * x));
}
HAMILTON_DETAIL_INLINE double arc_angle_select(float n, float c, float sin_omega) noexcept {
    const float xe = sin_omega < 1.0f ? sin_omega : 1.0f, ze = n < 1.0f ? n : 1.0f;
    const float xc = c < 1.0f ? c : 1.0f, zc = xc * xc;
    const bool below = n < c * c;
    const float x = select_bits(below, xe, -xc), z = select_bits(below, ze, zc);
    const float quarter = select_bits(below, 0.0f, 1.0f);
    return static_cast<double>(quarter) * (pi<double> / 2) + asin_poly(static_cast<double>(x), static_cast<double>(z));
}
// The point's weights from Ω (double) and s, |s| <= 1: cos sΩ and sin sΩ / |e|, each rounded to
// float once.
HAMILTON_DETAIL_INLINE void arc_weights_poly(double omega, float s, float sin_omega, float& cos_h,
                                             float& k) noexcept {
    // The reciprocal, not a quotient: its division then overlaps the polynomials instead of
    // following them (the double rounding it adds is 2^-29 of a float ulp).
    const double inv = 1.0 / static_cast<double>(sin_omega);
    double sin_hd, cos_hd;
    sin_cos_poly(static_cast<double>(s) * omega, sin_hd, cos_hd);
    cos_h = static_cast<float>(cos_hd);
    k = static_cast<float>(sin_hd * inv);
}
// |s| > 1 (t outside [-1, 2]): the same weights from <cmath>'s double sine and cosine.
inline void arc_weights_far(double omega, float s, float sin_omega, float& cos_h, float& k) noexcept {
    const double h = static_cast<double>(s) * omega;
    cos_h = static_cast<float>(std::cos(h));
    k = static_cast<float>(std::sin(h) / static_cast<double>(sin_omega));
}

// arc_point for c >= 0 (Ω in [0, π/2]: every slerp, and slerp_no_flip's short way), inlined, with
// one division. Ω = asin(|e|) where |e| < c (Ω < 45°) and acos(c) = π/2 - asin(c) above: each asin
// argument is then at most √½, where asin is well conditioned (an error δ in |e| or c moves Ω by at
// most √2 δ); atan2 costs three times as much. Measured by `accuracy --only slerp --samples 1000000`:
// the same largest errors as atan2 for float and double. |e|² out of range (e = 0, p = q, or |e|
// below about 2^-50 in float) takes the general form out of line. float: the polynomials above.
template <class T>
HAMILTON_DETAIL_INLINE quat<T> arc_point_near(const quat<T>& p, const quat<T>& q, T c, T s) noexcept {
    const quat<T> d = q - p;
    const quat<T> e = d - dot(p, d) * p;
    const T n = length_squared(e);
    if (!squares_in_range(n)) return arc_point_cold(p, d, c, s);
    const T sin_omega = std::sqrt(n);
    if constexpr (polynomial_arc<T>) {
        const double omega = arc_angle_branch(n, c, sin_omega);
        T cos_h, k;
        if (std::fabs(s) <= sin_cos_poly_s_max) arc_weights_poly(omega, s, sin_omega, cos_h, k);
        else arc_weights_far(omega, s, sin_omega, cos_h, k);
        return cos_h * p + k * e;
    } else {
        // |e| < c, decided without waiting for the square root; a call in each arm, so the compilers
        // branch rather than select (a select would put the square root before either asin).
        // Both arguments are at most √½ for unit input; clamped to 1, non-unit input stays finite.
        const T omega = n < c * c ? std::asin(sin_omega < T(1) ? sin_omega : T(1))
                                  : pi<T> / T(2) - std::asin(c < T(1) ? c : T(1));
        T sin_h, cos_h;
        sin_cos(s * omega, sin_h, cos_h);
        return cos_h * p + (sin_h / sin_omega) * e;
    }
}

// slerp_no_flip without its precondition check, given c = dot(a, b): the NaN answer, the evaluation
// from the nearer end (both endpoints exact, the formula symmetric); slerp_far takes c < 0, with the
// documented full turn for b = -a exactly.
template <class T>
quat<T> slerp_far(const quat<T>& unit_a, const quat<T>& p, const quat<T>& q, T c, T s, T t) noexcept {
    const quat<T> d = q + p;
    if (d == quat<T>{0, 0, 0, 0}) {  // b = -a exactly: the documented full turn, always from a
        const quat<T>& a = unit_a;
        const T h = t * pi<T>;
        return std::cos(h) * a + std::sin(h) * quat<T>{a.y, -a.x, a.w, -a.z};  // a (cos h + k sin h)
    }
    return arc_point(p, d, c, s);
}
template <class T>
HAMILTON_DETAIL_INLINE quat<T> slerp_core(const quat<T>& unit_a, const quat<T>& unit_b, T c, T t) noexcept {
    // NaN in, NaN out, read from the bits (a == b would otherwise ignore t, and under
    // -ffinite-math-only the comparisons below could not see a NaN in a or b).
    if (is_nan(t) || has_nan(unit_a) || has_nan(unit_b)) return nan_quat<T>();
    const bool from_b = t > T(0.5);
    const quat<T>& p = from_b ? unit_b : unit_a;
    const quat<T>& q = from_b ? unit_a : unit_b;
    const T s = from_b ? T(1) - t : t;
    if (c < T(0)) return slerp_far(unit_a, p, q, c, s, t);
    return arc_point_near(p, q, c, s);
}

// -1 when c < 0, else 1 (c + 0 turns -0 into +0): q * flip_sign(dot(p, q)) is -q or q exactly. The
// sign bit is copied, not tested, so no compiler branches on it (g++ turns c < 0 ? -1 : 1, and the
// selected quaternion, into a branch: random for unrelated pairs, a misprediction every other element).
template <class T>
inline T flip_sign(T c) noexcept {
    return std::copysign(T(1), c + T(0));
}
// -q when dot(p, q) < 0, else q: the sign of q nearest p.
template <class T>
inline quat<T> align(const quat<T>& p, const quat<T>& q) noexcept {
    return q * flip_sign(dot(p, q));
}

// nlerp's arithmetic: e = (1 - t) a + (t b) s with s = flip_sign(c), c = dot(a, b), then e / |e|.
// c and |e|² are summed pairwise, (x x' + z z') + (y y' + w w'). In one vector of lanes that sum is
// two shuffles and two additions and lands in every lane (the sign to flip tb by, the length to
// divide by), where the left-to-right dot() and length_squared() took a shuffle and a scalar
// operation a term (the benchmark's nlerp loop, Zen 5, float, 1 Ki: g++ -O2 4.4 -> 2.9 ns, clang -O2
// 4.3 -> 2.8, -O3 -march=native 3.5-3.9 -> 2.6-2.7; double with AVX 4.0 -> 3.4-3.5; double without
// AVX stays bound by its two divisions and a square root, 4.5 ns). Each product there also feeds a
// shuffle, so no compiler fuses it. The pairwise sum's error bound is the smaller. The scalar form
// below is the same arithmetic, so every path gives the same bits wherever nothing contracts;
// nlerp's batch kernels sum in this order too.
#if (defined(__GNUC__) || defined(__clang__)) && defined(__has_builtin) && HAMILTON_DETAIL_HAS_BIT_CAST && \
    !defined(HAMILTON_NO_GNU_VECTORS)
#if __has_builtin(__builtin_shufflevector)
#define HAMILTON_DETAIL_NLERP_PACKED 1
#endif
#endif
#ifndef HAMILTON_DETAIL_NLERP_PACKED
#define HAMILTON_DETAIL_NLERP_PACKED 0
#endif
#if HAMILTON_DETAIL_NLERP_PACKED
// r = (v0 + v2) + (v1 + v3) in every lane. Through a reference: returning a 32-byte vector changes
// the ABI without AVX (-Wpsabi).
template <class V>
HAMILTON_DETAIL_INLINE void pair_sum_lanes(const V& v, V& r) noexcept {
    const V s = v + __builtin_shufflevector(v, v, 2, 3, 0, 1);
    r = s + __builtin_shufflevector(s, s, 1, 0, 3, 2);
}
#endif
template <class T>
HAMILTON_DETAIL_INLINE quat<T> nlerp_shortest(const quat<T>& a, const quat<T>& b, T t) noexcept {
#if HAMILTON_DETAIL_NLERP_PACKED
    if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) {
        using v4 = quat_v4<T>;
        using U = same_width_int<T>;
        typedef U u4 __attribute__((vector_size(sizeof(v4))));
        const T u = T(1) - t;
        const v4 zero{}, tv = {t, t, t, t}, uv = {u, u, u, u};
        const u4 sign = {sign_bit_mask<T>, sign_bit_mask<T>, sign_bit_mask<T>, sign_bit_mask<T>};
        v4 va, vb, c, n;
        std::memcpy(&va, &a.x, sizeof va);
        std::memcpy(&vb, &b.x, sizeof vb);
        pair_sum_lanes(va * vb, c);
        c = c + zero;  // as flip_sign adds
        const v4 tb = tv * vb;
        const v4 sb = __builtin_bit_cast(v4, __builtin_bit_cast(u4, tb) ^ (__builtin_bit_cast(u4, c) & sign));
        const v4 ua = uv * va;  // its own statement: (1 - t) a + tb s, as the operators on quat
        const v4 e = ua + sb;
        pair_sum_lanes(e * e, n);
#if defined(__clang__)
        // The quotient and the cold path's result joined as one vector and copied out whole, as
        // normalize_lanes (clang otherwise splits and rejoins the quotient's halves: two shuffles).
        v4 r;
        if (squares_in_range(n[0])) {  // the common case, as normalize()
            const T len = std::sqrt(n[0]);
            const v4 lv = {len, len, len, len};
            r = e / lv;
        } else {
            const quat<T> g = normalize_guarded(quat<T>{e[0], e[1], e[2], e[3]});
            std::memcpy(&r, &g, sizeof r);
        }
        return quat_from_lanes<quat<T>>(r);
#else
        if (squares_in_range(n[0])) {  // the common case, as normalize()
            const T len = std::sqrt(n[0]);
            const v4 lv = {len, len, len, len};
            const v4 r = e / lv;
            return {r[0], r[1], r[2], r[3]};
        }
        return normalize_guarded(quat<T>{e[0], e[1], e[2], e[3]});
#endif
    } else
#endif
    {
        const T c = (a.x * b.x + a.z * b.z) + (a.y * b.y + a.w * b.w);
        const quat<T> tb = t * b;
        const quat<T> e = (T(1) - t) * a + tb * flip_sign(c);
        const T n = (e.x * e.x + e.z * e.z) + (e.y * e.y + e.w * e.w);
        if (squares_in_range(n)) return divided(e, std::sqrt(n));
        return normalize_guarded(e);
    }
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
