// SPDX-License-Identifier: MIT
// Internal: the machinery behind rotation.hpp: the rotation matrix of a near-unit or rescaled q, Shepperd's method and the
// scaled and guarded from-matrix paths, any_perpendicular.
// (fwd.hpp: how it meets the public header.)
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <limits>
#include <optional>

#include "fp.hpp"
#include "fwd.hpp"
#include "quat_impl.hpp"
#include "vec3_impl.hpp"  // rounded

namespace hamilton {

namespace detail {
template <class T>
constexpr bool has_nan(const vec3<T>& v) noexcept {
    return is_nan(v.x) || is_nan(v.y) || is_nan(v.z);
}
template <class T>
constexpr vec3<T> nan_vec3() noexcept {
    return {quiet_nan<T>(), quiet_nan<T>(), quiet_nan<T>()};
}
}  // namespace detail

namespace detail {
// |d| <= near_unit<T> (a power of two, at most sqrt(ε) / 4) is what "|q|² = 1 + d is unit to
// rounding" means for the fast paths: then 2 / |q|² = 2 (2 - |q|²) (1 + O(d²)), a relative error
// below ε / 16, and a column of a rotation matrix of length 1 + O(d) needs no normalizing for
// from_mat3's bounds.
template <class T>
inline constexpr T near_unit = pow2<T>(-((std::numeric_limits<T>::digits + 4) / 2));
template <class T>
constexpr bool is_near_unit(T n) noexcept {  // both compares evaluated: no branch; NaN gives false
    return static_cast<bool>(static_cast<unsigned>(n - T(1) <= near_unit<T>) &
                             static_cast<unsigned>(n - T(1) >= -near_unit<T>));
}

// The rotation matrix of q with s = 2 / |q|² given: the 9 products scaled once, as the 9 sums they
// form (GLM's count plus 9 scalings). NaN s gives an all-NaN matrix.
template <class T>
constexpr mat3<T> scaled_rotation_matrix(const quat<T>& q, T s) noexcept {
    const T xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
    const T xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z;
    const T wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
    return {vec3<T>{T(1) - s * (yy + zz), s * (xy + wz), s * (xz - wy)},   // column 0: image of x
            vec3<T>{s * (xy - wz), T(1) - s * (xx + zz), s * (yz + wx)},   // column 1: image of y
            vec3<T>{s * (xz + wy), s * (yz - wx), T(1) - s * (xx + yy)}};  // column 2: image of z
}

// |q|² as to_mat3's fast path sums it, (x² + y²) + (z² + w²): the order the lane form below gets
// from one vector product and two adds. Every path that must give to_mat3's bits (the scalar form,
// the palettes) sums it so.
template <class T>
constexpr T rotation_norm(const quat<T>& q) noexcept {
    return (q.x * q.x + q.y * q.y) + (q.z * q.z + q.w * q.w);
}

// The rotation matrix of q with s = 2 / |q|² given, each product scaled (the cold path's formula,
// whose rounding the accuracy bounds of far-from-unit q were measured with). NaN s: all NaN.
template <class T>
constexpr mat3<T> rotation_matrix(const quat<T>& q, T s) noexcept {
    const T xx = q.x * q.x * s, yy = q.y * q.y * s, zz = q.z * q.z * s;
    const T xy = q.x * q.y * s, xz = q.x * q.z * s, yz = q.y * q.z * s;
    const T wx = q.w * q.x * s, wy = q.w * q.y * s, wz = q.w * q.z * s;
    return {vec3<T>{T(1) - (yy + zz), xy + wz, xz - wy},   // column 0: image of x
            vec3<T>{xy - wz, T(1) - (xx + zz), yz + wx},   // column 1: image of y
            vec3<T>{xz + wy, yz - wx, T(1) - (xx + yy)}};  // column 2: image of z
}

// For |q|² = n = 1 + d with |d| <= near_unit: s = 2 / n as 2 (2 - n), no division (2 - n is exact
// for n >= 1, Sterbenz, and one rounding below 1).
template <class T>
constexpr T near_unit_two_over(T n) noexcept {
    return T(2) * (T(2) - n);
}

// to_mat3's scale for a q with |q|² not near 1: an exact power-of-two factor k that keeps |k q|² in
// range for every finite q, and s = 2 / |k q|² (NaN for a zero, infinite or NaN q). Two T, so both
// come back in registers and the matrix is built once, in the caller.
template <class T>
struct rotation_scale {
    T k, s;
};
template <class T>
HAMILTON_DETAIL_COLD constexpr rotation_scale<T> to_mat3_scale(const quat<T>& q) noexcept {
    const T n = length_squared(q);
    if (squares_in_range(n)) return {T(1), T(2) / n};
    const T k = square_scale(max_abs(q));
    const T nk = length_squared(scaled(q, k));
    return {k, (is_zero(nk) || is_inf(nk)) ? quiet_nan<T>() : T(2) / nk};
}
// to_mat3 of a q whose |q|² is not near 1: the scale from out of line (one call, two T in
// registers), the matrix built here with each product scaled.
template <class T>
HAMILTON_DETAIL_INLINE constexpr mat3<T> to_mat3_far(const quat<T>& q) noexcept {
    const rotation_scale<T> r = to_mat3_scale(q);
    return rotation_matrix(q * r.k, r.s);
}

// to_mat3 in scalar code: where the lanes below do not pay, and in constant evaluation.
template <class T>
HAMILTON_DETAIL_INLINE constexpr mat3<T> to_mat3_scalar(const quat<T>& q) noexcept {
    const T n = rotation_norm(q);
    if (is_near_unit(n)) return scaled_rotation_matrix(q, near_unit_two_over(n));
    return to_mat3_far(q);
}

// to_mat3 in vector lanes where GNU vectors and SSE are there: float in 16 bytes, double in 32
// (AVX; without AVX in pairs, below). The scalar form spends 9 + 9 scalar products and sums, and
// 6 shuffles to pack the results for the stores (Zen 5, 1 Ki, g++ -O2: 3.6 ns against GLM's 2.9).
// Two lane forms, one per build, so that to_mat3 and to_mat4 of a build share one and agree bit
// for bit:
// - with FMA, each group of four stored entries, [R00 R10 R20 R01] [R11 R21 R02 R12] R22, is formed
//   where it is stored (mat3_lane_groups): more shuffles of q, but the sign products fold into the
//   fused multiply-adds and nothing is repacked (Zen 5, 1 Ki, float to_mat3 2.1 ns against the
//   other form's 2.3, clang and g++ -O3 -march=native);
// - without FMA, the diagonal, the off-diagonal sums and the differences as three vectors
//   (mat3_lane_parts): 3 shuffles of q and 9 vector operations fewer, then repacked (float, g++ and
//   clang -O2: to_mat3 2.6 ns against 2.7-2.8, to_mat4 3.1 against 3.4-3.6).
// Every entry is scaled_rotation_matrix's expression, operand for operand (x z - w y as
// x z + (-(w y)), 1 - s a as 1 + (-s) a, z x for x z: all exact), so the bits are the same wherever
// nothing contracts; with FMA contraction the scalar form's fused roundings differ (within the
// contraction tolerance the tests allow).
#if defined(__SSE2__) && (defined(__GNUC__) || defined(__clang__)) && defined(__has_builtin) && \
    !defined(HAMILTON_NO_GNU_VECTORS) && HAMILTON_DETAIL_HAS_BIT_CAST
#if __has_builtin(__builtin_shufflevector)
#define HAMILTON_DETAIL_MAT3_LANES 1
#endif
#endif
#ifndef HAMILTON_DETAIL_MAT3_LANES
#define HAMILTON_DETAIL_MAT3_LANES 0
#endif
#if HAMILTON_DETAIL_MAT3_LANES
// float; double only with AVX (32-byte lanes; in two-lane SSE2 halves it would take more shuffles
// than the scalar form saves).
template <class T>
inline constexpr bool mat3_lanes_for = std::is_same_v<T, float>
#if defined(__AVX__)
                                       || std::is_same_v<T, double>
#endif
    ;
// N lanes of T, loadable from any T-aligned address.
template <class T, int N>
struct mat3_lanes_of {
    typedef T type __attribute__((vector_size(N * sizeof(T)), aligned(sizeof(T))));
};
template <class T>
using mat3_v4 = typename mat3_lanes_of<T, 4>::type;

// Where both lane forms start: q's lanes (x y z w), h = (x² + y², ., z² + w², .) and
// rotation_norm(q) in every lane of n.
template <class T>
struct mat3_lane_start {
    mat3_v4<T> v, h, n;
};
template <class T>  // a template, so that quat need only be complete where it is used
HAMILTON_DETAIL_INLINE mat3_lane_start<T> lane_start(const quat<T>& q) noexcept {
    static_assert(sizeof(quat<T>) == 4 * sizeof(T), "packed x, y, z, w");
    typedef mat3_v4<T> v4;
    v4 v;
    std::memcpy(&v, &q.x, sizeof v);
    const v4 t = v * v;
    const v4 h = t + __builtin_shufflevector(t, t, 1, 0, 3, 2);
    return {v, h, h + __builtin_shufflevector(h, h, 2, 3, 0, 1)};
}

#if defined(__FMA__)
// The three groups of to_mat3(q)'s entries, [R00 R10 R20 R01] [R11 R21 R02 R12] R22, when |q|² is
// near 1; false (and nothing formed) otherwise. One function for to_mat3 and to_mat4, so that both
// get the same expressions, and so the same contraction and the same bits.
template <class T>  // a template, so that quat and mat3 need only be complete where it is used
HAMILTON_DETAIL_INLINE bool mat3_lane_groups(const quat<T>& q, mat3_v4<T>& c0, mat3_v4<T>& c1, T& r22) noexcept {
    typedef mat3_v4<T> v4;
    const mat3_lane_start<T> l = lane_start(q);
    const v4 v = l.v, p = l.h, n = l.n;
    if (!is_near_unit(n[0])) return false;
    const v4 two = {T(2), T(2), T(2), T(2)};
    const v4 s = two * (two - n);  // near_unit_two_over
    // Signs applied as products with ±1 (exact).
    const v4 neg0 = {T(-1), T(1), T(1), T(1)}, neg23 = {T(1), T(1), T(-1), T(-1)}, neg3 = {T(1), T(1), T(1), T(-1)};
    const v4 ns = s * neg0;  // -s, s, s, s
    const v4 zw = __builtin_shufflevector(v, v, 2, 3, 3, 3);
    // y y + z z, x y + w z, x z - w y, x y - w z
    const v4 a = __builtin_shufflevector(v, v, 1, 0, 0, 0) * __builtin_shufflevector(v, v, 1, 1, 2, 1) +
                 zw * __builtin_shufflevector(v, v, 2, 2, 1, 2) * neg23;
    // x x + z z, y z + w x, x z + w y, y z - w x
    const v4 b = __builtin_shufflevector(v, v, 0, 1, 0, 1) * __builtin_shufflevector(v, v, 0, 2, 2, 2) +
                 zw * __builtin_shufflevector(v, v, 2, 0, 1, 0) * neg3;
    // 1 + (-s a) in lane 0, and + (-0) (exact for every value, -0 included) in the others: a
    // vector add, where an element update (c[0] += 1) took g++ through the stack.
    const v4 one0 = {T(1), -T(0), -T(0), -T(0)};
    c0 = ns * a + one0;
    c1 = ns * b + one0;
    // R22 = 1 - s (x² + y²) as a scalar: the one entry that contraction fused in to_mat3 and not
    // in to_mat4 (clang -ffp-contract=fast), so it is one FMA, explicitly.
    r22 = std::fma(-s[0], p[0], T(1));
    return true;
}
#else
// The entries of to_mat3(q) when |q|² is near 1 as three vectors: the diagonal d = (R00, R11, R22),
// the scaled off-diagonal sums p = (R10, R21, R02) and differences m = (R01, R12, R20); lane 3 of
// each is +0. False (and nothing formed) otherwise. From u = (y, z, x, w) and r = (z, x, y, w):
// the products v u = (xy, yz, zx), w r = (wz, wx, wy), and u² + r² = (y² + z², z² + x², x² + y²).
template <class T>  // a template, so that quat and mat3 need only be complete where it is used
HAMILTON_DETAIL_INLINE bool mat3_lane_parts(const quat<T>& q, mat3_v4<T>& d, mat3_v4<T>& p, mat3_v4<T>& m) noexcept {
    typedef mat3_v4<T> v4;
    const mat3_lane_start<T> l = lane_start(q);
    const v4 v = l.v, n = l.n;
    if (!is_near_unit(n[0])) return false;
    // Lane 3 of the constants is not the others' (g++ 12 builds a uniform vector constant from a
    // scalar load and a shuffle, SSE2), and chosen so that lane 3 of s, d, p and m is +0 (s:
    // -0 (-0 - n) with n near 1), which to_mat4 stores as its bottom row.
    const v4 two = {T(2), T(2), T(2), -T(0)}, one = {T(1), T(1), T(1), T(0)};
    const v4 s = two * (two - n);  // near_unit_two_over
    const v4 u = __builtin_shufflevector(v, v, 1, 2, 0, 3);
    const v4 r = __builtin_shufflevector(v, v, 2, 0, 1, 3);
    const v4 a = v * u, b = __builtin_shufflevector(v, v, 3, 3, 3, 3) * r;
    const v4 uu = u * u, rr = r * r;  // the scalar form's rounded squares (clang contracts within a statement only)
    d = one - s * (uu + rr);
    p = s * (a + b);
    m = s * (a - b);
    return true;
}
#endif

template <class T>  // mat3_lanes_for<T>
HAMILTON_DETAIL_INLINE mat3<T> to_mat3_lanes(const quat<T>& q) noexcept {
    static_assert(sizeof(mat3<T>) == 9 * sizeof(T), "9 packed entries");
    typedef mat3_v4<T> v4;
    // The initializers keep g++'s -Wmaybe-uninitialized quiet; they cost nothing.
#if defined(__FMA__)
    v4 c0 = {}, c1 = {};
    T r22 = 0;
    if (!mat3_lane_groups(q, c0, c1, r22)) return to_mat3_far(q);
#else
    v4 d = {}, p = {}, m = {};
    if (!mat3_lane_parts(q, d, p, m)) return to_mat3_far(q);
    const v4 dp = __builtin_shufflevector(d, p, 0, 4, 1, 5);  // R00 R10 R11 R21
    const v4 c0 = __builtin_shufflevector(dp, m, 0, 1, 6, 4);  // R00 R10 R20 R01
    const v4 c1 = __builtin_shufflevector(dp, __builtin_shufflevector(p, m, 2, 2, 5, 5), 2, 3, 4, 6);  // R11 R21 R02 R12
    const T r22 = d[2];
#endif
    mat3<T> out;
    std::memcpy(out.data, &c0, sizeof c0);
    std::memcpy(out.data + 4, &c1, sizeof c1);
    out.data[8] = r22;
    return out;
}

// double without AVX, in 16-byte pairs (with AVX, mat3_lanes_for): a 4-lane double vector split into SSE2 halves cost more
// than it saved (Zen 5, 1 Ki, to_mat3 38 ns with g++ 12 -O2 and 3.7 with clang 14, against the
// scalar form's 3.6). From lo = (x, y), hi = (z, w), ls = (y, x) and hs = (-w, z), six pair
// products give the twelve products the off-diagonal sums need, already in the lanes they are
// summed in: p = (R01, R10), m = (R12, R21), e = (R20, R02), with d = (R00, R11) and r = R22 from
// the squares; then 4 shuffles make the stored pairs (to_mat3 3.1-3.4 ns against 3.6, to_mat4
// 3.5-3.7 against 3.8-4.0, g++ and clang -O2). The entries are scaled_rotation_matrix's
// expressions, operand for operand (x y - w z as x y + (-z w), exact), so the bits are the
// scalar form's.
template <class T>
inline constexpr bool mat3_pairs_for = std::is_same_v<T, double> && !mat3_lanes_for<T>;
template <class T>
using mat3_v2 = typename mat3_lanes_of<T, 2>::type;
template <class T>
struct mat3_pair_parts {
    mat3_v2<T> d, p, m, e, r;  // (R00, R11), (R01, R10), (R12, R21), (R20, R02), (R22, R22)
};
// False (and nothing formed) when |q|² is not near 1.
template <class T>  // a template, so that quat need only be complete where it is used
HAMILTON_DETAIL_INLINE bool mat3_pairs(const quat<T>& q, mat3_pair_parts<T>& o) noexcept {
    static_assert(sizeof(quat<T>) == 4 * sizeof(T), "packed x, y, z, w");
    typedef mat3_v2<T> v2;
    v2 lo, hi;  // (x, y), (z, w)
    std::memcpy(&lo, &q.x, sizeof lo);
    std::memcpy(&hi, &q.z, sizeof hi);
    // The sign of -w as a bit flip, not a product with (-1, 1): the same value, off the multipliers.
    typedef same_width_int<T> u2 __attribute__((vector_size(2 * sizeof(T))));
    const u2 flip0 = {sign_bit_mask<T>, 0};
    const v2 ls = __builtin_shufflevector(lo, lo, 1, 0);  // y, x
    const v2 hs = __builtin_bit_cast(v2, __builtin_bit_cast(u2, __builtin_shufflevector(hi, hi, 1, 0)) ^ flip0);  // -w, z
    const v2 tl = lo * lo, th = hi * hi;                          // xx, yy and zz, ww
    const v2 tls = ls * ls;                                       // yy, xx
    const v2 h = tl + tls;                                        // xx + yy in both lanes
    const v2 n = h + (th + __builtin_shufflevector(th, th, 1, 0));  // rotation_norm(q) in both lanes
    // is_near_unit(n) as one compare of |n - 1| (the same answer, NaN included): g++ -O2 made its
    // two compares two branches.
    if (!(std::fabs(n[0] - T(1)) <= near_unit<T>)) return false;
    const v2 one = {T(1), T(1)}, two = {T(2), T(2)};
    const v2 s = two * (two - n);  // near_unit_two_over
    const v2 a = lo * ls, b = hi * hs;  // xy, yx and -zw, wz
    const v2 c = lo * hs, e = ls * hi;  // -xw, yz and yz, xw
    const v2 f = lo * hi, g = ls * hs;  // xz, yw and -yw, xz
    o.d = one - s * (tls + __builtin_shufflevector(th, th, 0, 0));  // 1 - s (yy + zz), 1 - s (xx + zz)
    o.p = s * (a + b);
    o.m = s * (c + e);
    o.e = s * (f + g);
    o.r = one - s * h;
    return true;
}

template <class T>  // mat3_pairs_for<T>
HAMILTON_DETAIL_INLINE mat3<T> to_mat3_pairs(const quat<T>& q) noexcept {
    static_assert(sizeof(mat3<T>) == 9 * sizeof(T), "9 packed entries");
    typedef mat3_v2<T> v2;
    mat3_pair_parts<T> o = {};  // initialized for g++'s -Wmaybe-uninitialized; costs nothing
    if (!mat3_pairs(q, o)) return to_mat3_far(q);
    const v2 k[4] = {__builtin_shufflevector(o.d, o.p, 0, 3),   // R00 R10
                     __builtin_shufflevector(o.e, o.p, 0, 2),   // R20 R01
                     __builtin_shufflevector(o.d, o.m, 1, 3),   // R11 R21
                     __builtin_shufflevector(o.e, o.m, 1, 2)};  // R02 R12
    mat3<T> out;
    std::memcpy(out.data, k, sizeof k);
    out.data[8] = o.r[0];
    return out;
}

template <class T>  // mat3_pairs_for<T>
HAMILTON_DETAIL_INLINE mat4<T> to_mat4_pairs(const quat<T>& q, const vec3<T>& t) noexcept {
    static_assert(sizeof(mat4<T>) == 16 * sizeof(T), "16 packed entries");
    typedef mat3_v2<T> v2;
    const v2 zero = {};
    v2 k[8];
    mat3_pair_parts<T> o = {};  // as in to_mat3_pairs
    if (mat3_pairs(q, o)) {
        k[0] = __builtin_shufflevector(o.d, o.p, 0, 3);     // R00 R10
        k[1] = __builtin_shufflevector(o.e, zero, 0, 2);    // R20 0
        k[2] = __builtin_shufflevector(o.p, o.d, 0, 3);     // R01 R11
        k[3] = __builtin_shufflevector(o.m, zero, 1, 2);    // R21 0
        k[4] = __builtin_shufflevector(o.e, o.m, 1, 2);     // R02 R12
        k[5] = __builtin_shufflevector(o.r, zero, 0, 2);    // R22 0
    } else {
        const mat3<T> f = to_mat3_far(q);
        k[0] = v2{f.data[0], f.data[1]};
        k[1] = v2{f.data[2], T(0)};
        k[2] = v2{f.data[3], f.data[4]};
        k[3] = v2{f.data[5], T(0)};
        k[4] = v2{f.data[6], f.data[7]};
        k[5] = v2{f.data[8], T(0)};
    }
    k[6] = v2{t.x, t.y};
    k[7] = v2{t.z, T(1)};
    mat4<T> out;
    std::memcpy(out.data, k, sizeof k);
    return out;
}

// to_mat4(q, t) from the same lanes as to_mat3: the columns [R00 R10 R20 0] [R01 R11 R21 0]
// [R02 R12 R22 0] [t 1], and the far path's matrix loaded into the same vectors, so both paths
// meet in registers and the matrix is written once by 4 vector stores (a mat4 built from the mat3
// took g++ through the stack and 16 scalar stores: 3.8 ns against 3.4 with the groups, g++ -O2).
template <class T>  // mat3_lanes_for<T>
HAMILTON_DETAIL_INLINE mat4<T> to_mat4_lanes(const quat<T>& q, const vec3<T>& t) noexcept {
    static_assert(sizeof(mat4<T>) == 16 * sizeof(T), "16 packed entries");
    typedef mat3_v4<T> v4;
    v4 k0, k1, k2;
#if defined(__FMA__)
    // Lane 3 cleared by a bit mask (a zero lane written as a shuffle became an extract and an
    // insert per column).
    typedef same_width_int<T> u4 __attribute__((vector_size(4 * sizeof(T))));
    const u4 keep = {-1, -1, -1, 0};
    v4 c0 = {}, c1 = {};  // as in to_mat3_lanes
    T r22 = 0;
    if (mat3_lane_groups(q, c0, c1, r22)) {
        const v4 r = {r22, T(0), T(0), T(0)};
        k0 = __builtin_bit_cast(v4, __builtin_bit_cast(u4, c0) & keep);
        k1 = __builtin_bit_cast(v4, __builtin_bit_cast(u4, __builtin_shufflevector(c0, c1, 3, 4, 5, 5)) & keep);
        k2 = __builtin_shufflevector(c1, r, 2, 3, 4, 5);
    } else {
#else
    v4 d = {}, p = {}, m = {};  // as in to_mat3_lanes
    if (mat3_lane_parts(q, d, p, m)) {
        // Lane 3 from a lane 3 of d, p or m, which is +0: no masks.
        const v4 dp = __builtin_shufflevector(d, p, 0, 4, 1, 5);                             // R00 R10 R11 R21
        k0 = __builtin_shufflevector(dp, m, 0, 1, 6, 7);                                     // R00 R10 R20 0
        k1 = __builtin_shufflevector(__builtin_shufflevector(m, d, 0, 4, 1, 5), p, 0, 3, 5, 7);  // R01 R11 R21 0
        k2 = __builtin_shufflevector(__builtin_shufflevector(p, m, 2, 2, 5, 5), d, 0, 2, 6, 7);  // R02 R12 R22 0
    } else {
#endif
        const mat3<T> f = to_mat3_far(q);
        k0 = v4{f.data[0], f.data[1], f.data[2], T(0)};
        k1 = v4{f.data[3], f.data[4], f.data[5], T(0)};
        k2 = v4{f.data[6], f.data[7], f.data[8], T(0)};
    }
    const v4 k3 = {t.x, t.y, t.z, T(1)};
    mat4<T> out;
    std::memcpy(out.data, &k0, sizeof k0);
    std::memcpy(out.data + 4, &k1, sizeof k1);
    std::memcpy(out.data + 8, &k2, sizeof k2);
    std::memcpy(out.data + 12, &k3, sizeof k3);
    return out;
}
#endif
}  // namespace detail

namespace detail {
// Shepperd's method for a matrix whose columns are orthonormal (up to drift): of 4w², 4x², 4y², 4z²
// (each 1 ± the diagonal entries), take the largest, t >= 1, and the other three components from
// off-diagonal sums or differences, with no cancellation at any angle. The trace-only formula
// w = sqrt(1 + trace) / 2 divides by w -> 0 near a half turn instead. With t = 4c² for the chosen
// component c, the textbook form c = sqrt(t) / 2, others = sum / (4c) is (t, sums) / (4c), so it is
// (t, sums) normalized: one sqrt and the normalize's divisions, no separate sqrt(t) and 1 / (4c).
// Returns a unit quaternion with w >= 0.
// No branch at all: which candidate wins, and whether the result is negated, vary from matrix to
// matrix, and a mispredicted branch costs more than the arithmetic below (GLM's quat_cast, a
// four-way branch, goes from 3-4 ns to 12-17 ns a matrix once its inputs no longer repeat).
#if defined(__has_builtin) && (defined(__GNUC__) || defined(__clang__)) && HAMILTON_DETAIL_HAS_BIT_CAST
#if __has_builtin(__builtin_shufflevector)  // clang, g++ 12
#define HAMILTON_DETAIL_SHEPPERD_LANES 1
#endif
#endif
#ifndef HAMILTON_DETAIL_SHEPPERD_LANES
#define HAMILTON_DETAIL_SHEPPERD_LANES 0
#endif

#if HAMILTON_DETAIL_SHEPPERD_LANES
// shepperd() for float and double in GNU vectors of four lanes (x, y, z, w): the same operations on
// the same values, so the same bits, in a third of the instructions of the scalar code (whose
// candidates the compilers assemble lane by lane). t = (tx, ty, tz, tw) is 1 + m00 ± m11 ± m22 with
// the signs as sign-bit flips (a - b is a + (-b) exactly); the candidates are rows of the symmetric
// matrix of t, the sums and the differences; the selects are bit masks.
template <class T>
HAMILTON_DETAIL_INLINE quat<T> shepperd_lanes(const mat3<T>& m) noexcept {
    using U = same_width_int<T>;
    typedef T v4 __attribute__((vector_size(4 * sizeof(T))));
    typedef U u4 __attribute__((vector_size(4 * sizeof(T))));
    // Macros, not lambdas: a function taking a 32-byte vector changes the ABI without AVX (-Wpsabi).
#define HAMILTON_DETAIL_BITS(v) __builtin_bit_cast(u4, v)
#define HAMILTON_DETAIL_BLEND(mask, a, b) \
    __builtin_bit_cast(v4, (HAMILTON_DETAIL_BITS(a) & (mask)) | (HAMILTON_DETAIL_BITS(b) & ~(mask)))
    const T* e = m.data;  // column-major: e[3 c + r] = m(r, c)
    const v4 lo = {e[0], e[1], e[2], e[3]}, hi = {e[4], e[5], e[6], e[7]};
    const v4 p = __builtin_shufflevector(lo, hi, 1, 2, 5, 5);  // m10, m20, m21
    const v4 q = __builtin_shufflevector(lo, hi, 3, 6, 7, 7);  // m01, m02, m12
    const v4 sums = p + q;                                     // s01, s02, s12
    const U sign = sign_bit_mask<T>;
    const u4 flip_y = {0, sign, 0, 0}, flip_yz = {0, sign, sign, 0}, flip_xz = {sign, 0, sign, 0},
             flip_xy = {sign, sign, 0, 0};
    const v4 pq = p - q, one = {T(1), T(1), T(1), T(1)};
    const v4 diffs = __builtin_bit_cast(v4, HAMILTON_DETAIL_BITS(pq) ^ flip_y);  // d10, d02, d21
    const v4 b0 = {e[0], e[0], e[0], e[0]}, b1 = {e[4], e[4], e[4], e[4]}, b2 = {e[8], e[8], e[8], e[8]};
    const v4 t = ((one + __builtin_bit_cast(v4, HAMILTON_DETAIL_BITS(b0) ^ flip_yz)) +
                  __builtin_bit_cast(v4, HAMILTON_DETAIL_BITS(b1) ^ flip_xz)) +
                 __builtin_bit_cast(v4, HAMILTON_DETAIL_BITS(b2) ^ flip_xy);  // tx, ty, tz, tw
    const v4 cx = __builtin_shufflevector(__builtin_shufflevector(sums, diffs, 0, 0, 1, 6), t, 4, 1, 2, 3);
    const v4 cy = __builtin_shufflevector(__builtin_shufflevector(sums, diffs, 0, 0, 2, 5), t, 0, 5, 2, 3);
    const v4 cz = __builtin_shufflevector(__builtin_shufflevector(sums, diffs, 1, 2, 2, 4), t, 0, 1, 6, 3);
    const v4 cw = __builtin_shufflevector(diffs, t, 2, 1, 0, 7);
    // The tournament of shepperd(): (tw >= tx, ty >= tz) in lanes 0 and 1, then the winners compared.
    const v4 first = __builtin_shufflevector(t, t, 3, 1, 3, 1), second = __builtin_shufflevector(t, t, 0, 2, 0, 2);
    const u4 ge = __builtin_bit_cast(u4, first >= second);
    const v4 winners = HAMILTON_DETAIL_BLEND(ge, first, second);
    const v4 runner_up = __builtin_shufflevector(winners, winners, 1, 0, 1, 0);
    const u4 ge2 = __builtin_bit_cast(u4, winners >= runner_up);
    const u4 pick_w = __builtin_shufflevector(ge, ge, 0, 0, 0, 0), pick_y = __builtin_shufflevector(ge, ge, 1, 1, 1, 1);
    const u4 pick_wx = __builtin_shufflevector(ge2, ge2, 0, 0, 0, 0);
    const v4 c_wx = HAMILTON_DETAIL_BLEND(pick_w, cw, cx), c_yz = HAMILTON_DETAIL_BLEND(pick_y, cy, cz);
    const v4 c = HAMILTON_DETAIL_BLEND(pick_wx, c_wx, c_yz);
#undef HAMILTON_DETAIL_BLEND
#undef HAMILTON_DETAIL_BITS
    const v4 sq = c * c;
    const T len = std::copysign(std::sqrt(((sq[0] + sq[1]) + sq[2]) + sq[3]), c[3]);
    const v4 r = c / v4{len, len, len, len};
    return {r[0], r[1], r[2], r[3]};
}
#endif

template <class T>
HAMILTON_DETAIL_INLINE quat<T> shepperd(const mat3<T>& m) noexcept {
#if HAMILTON_DETAIL_SHEPPERD_LANES
    // Doubles only with AVX: in two SSE registers the shuffles cost more than the scalar code.
#if defined(__AVX__)
    if constexpr (fp_format<T> == 1 || fp_format<T> == 2) return shepperd_lanes(m);
#else
    if constexpr (fp_format<T> == 1) return shepperd_lanes(m);
#endif
#endif
    const T m00 = m(0, 0), m11 = m(1, 1), m22 = m(2, 2);
    const T tw = T(1) + m00 + m11 + m22;
    const T tx = T(1) + m00 - m11 - m22;
    const T ty = T(1) - m00 + m11 - m22;
    const T tz = T(1) - m00 - m11 + m22;
    const T s01 = m(0, 1) + m(1, 0), s02 = m(0, 2) + m(2, 0), s12 = m(1, 2) + m(2, 1);
    const T d21 = m(2, 1) - m(1, 2), d02 = m(0, 2) - m(2, 0), d10 = m(1, 0) - m(0, 1);
    // The largest of tw, tx, ty, tz (the first on ties) as four weights, exactly one of them 1 and
    // the others 0, and the candidate as their weighted sum: every entry is finite here, so the
    // products by 0 and 1 are exact and the sum is the chosen candidate (up to the sign of a zero).
    // (Bit-mask selects of doubles in general registers became branches with clang.)
    const auto ge = [](T a, T b) { return static_cast<unsigned>(a >= b); };  // 0 or 1, no short circuit
    const unsigned pw = ge(tw, tx) & ge(tw, ty) & ge(tw, tz);
    const unsigned px = (pw ^ 1u) & ge(tx, ty) & ge(tx, tz);
    const unsigned py = (pw ^ 1u) & (px ^ 1u) & ge(ty, tz);
    const unsigned pz = (pw | px | py) ^ 1u;
    const T fw = static_cast<T>(static_cast<int>(pw)), fx = static_cast<T>(static_cast<int>(px));
    const T fy = static_cast<T>(static_cast<int>(py)), fz = static_cast<T>(static_cast<int>(pz));
    const quat<T> c{fw * d21 + fx * tx + fy * s01 + fz * s02, fw * d02 + fx * s01 + fy * ty + fz * s12,
                    fw * d10 + fx * s02 + fy * s12 + fz * tz, fw * tw + fx * d21 + fy * d02 + fz * d10};
    // c / |c| with w >= 0: the divisor takes the sign of c.w (a select, or 1 - 2 (c.w < 0), becomes a
    // branch with g++). The four t sum to 4, so the chosen t >= 1 and 1 <= |c|² <= 64: in range, and
    // this is normalize(c) without its guard, negated where c.w < 0.
    return divided(c, std::copysign(std::sqrt(length_squared(c)), c.w));
}

// try_from_mat3's fast-path test: every |column|² = 1 + d with |d| <= near_unit (a rotation matrix
// to rounding, so every entry is finite) and det(m) > 0, all evaluated and combined into one flag
// (one branch). Shepperd's final normalization removes any common scale, and the rest of d moves
// the result by O(d): a few ε for a rotation rounded to T (within the accuracy bounds), O(drift)
// for drift, as documented. NaN gives false.
template <class T>
HAMILTON_DETAIL_INLINE bool rotation_to_rounding(const mat3<T>& m) noexcept {
    // Not named `near`: <windows.h> defines near and far as empty macros.
    const auto unit_column = [](const vec3<T>& c) {
        return static_cast<unsigned>(std::fabs(length_squared(c) - T(1)) <= near_unit<T>);
    };
    return static_cast<bool>(unit_column(m.column(0)) & unit_column(m.column(1)) & unit_column(m.column(2)) &
                             static_cast<unsigned>(greater(determinant(m), T(0))));
}

// try_from_mat3 where a column's |c|² is out of squares_in_range: a zero, non-finite or extreme
// column. A separate function, so the common-case fast path stays small.
template <class T>
std::optional<quat<T>> try_from_mat3_guarded(const mat3<T>& m) noexcept {
    for (T e : m.data)
        if (is_nan(e) || is_inf(e)) return std::nullopt;
    const vec3<T> c0 = normalize(m.column(0)), c1 = normalize(m.column(1)), c2 = normalize(m.column(2));
    const mat3<T> n{c0, c1, c2};
    if (!greater(determinant(n), T(0))) return std::nullopt;  // also catches a zero column
    return shepperd(n);
}

// try_from_mat3 for any other m: each column normalized first (scaled model matrices, drift), with
// the range guard of try_from_mat3_guarded for zero, non-finite or extreme columns.
template <class T>
std::optional<quat<T>> try_from_mat3_scaled(const mat3<T>& m) noexcept {
    const vec3<T> a0 = m.column(0), a1 = m.column(1), a2 = m.column(2);
    const T n0 = length_squared(a0), n1 = length_squared(a1), n2 = length_squared(a2);
    if (squares_in_range(n0) && squares_in_range(n1) && squares_in_range(n2)) {
        const mat3<T> u{a0 / std::sqrt(n0), a1 / std::sqrt(n1), a2 / std::sqrt(n2)};
        if (!greater(determinant(u), T(0))) return std::nullopt;
        return shepperd(u);
    }
    return try_from_mat3_guarded(m);
}

// try_from_mat3 where rotation_to_rounding(m) is false: nothing for a rotation matrix to rounding
// with det(m) <= 0 (a reflection), else the scaled path.
template <class T>
HAMILTON_DETAIL_COLD std::optional<quat<T>> try_from_mat3_cold(const mat3<T>& m) noexcept {
    if (is_near_unit(length_squared(m.column(0))) && is_near_unit(length_squared(m.column(1))) &&
        is_near_unit(length_squared(m.column(2))))
        return std::nullopt;
    return try_from_mat3_scaled(m);
}
template <class T>
HAMILTON_DETAIL_COLD quat<T> from_mat3_cold(const mat3<T>& m) noexcept {
    const std::optional<quat<T>> q = try_from_mat3_cold(m);
    return q ? *q : nan_quat<T>();
}

#if defined(__clang__)
// from_mat3 for float and double: Shepperd's result and the cold path's joined as one quat, then
// copied out whole through a vector, here (through quat_from_lanes the two shuffles came back).
// Returned from either path directly, clang split both into the two 8-byte halves a quat<float> is
// returned in and put Shepperd's quotient back together after the join: two shuffles a call (Zen 5,
// 1 Ki, clang -O2: float 10.2 -> 9.8 ns, double 12.7 -> 12.1; -O3 -march=native float 8.9 -> 8.5).
// The same operations, so the same bits.
template <class T>  // float or double
HAMILTON_DETAIL_INLINE quat<T> from_mat3_joined(const mat3<T>& m) noexcept {
    quat<T> g;
    if (rotation_to_rounding(m))
        g = shepperd(m);
    else
        g = from_mat3_cold(m);
    quat_v4<T> r;
    std::memcpy(&r, &g, sizeof r);
    quat<T> out;
    std::memcpy(static_cast<void*>(&out), &r, sizeof r);
    return out;
}
#endif
}  // namespace detail

namespace detail {
// A unit vector perpendicular to the unit vector u: u × e, normalized, where e is the coordinate
// axis least aligned with u (the first of x, y, z on ties), so |u × e| >= sqrt(2/3).
template <class T>
vec3<T> any_perpendicular(const vec3<T>& u) noexcept {
    const T ax = abs(u.x), ay = abs(u.y), az = abs(u.z);
    if (ax <= ay && ax <= az) return normalize(vec3<T>{T(0), u.z, -u.y});  // u × x
    if (ay <= az) return normalize(vec3<T>{-u.z, T(0), u.x});             // u × y
    return normalize(vec3<T>{u.y, -u.x, T(0)});                             // u × z
}
}  // namespace detail

}  // namespace hamilton
