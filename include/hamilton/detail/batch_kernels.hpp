// SPDX-License-Identifier: MIT
// Internal to batch.hpp: the loops behind rotate, transform and rotate_about over arrays.
//
// Why the loops look the way they do: the one-rotation forms convert q to its 3×3 matrix once
// (9 multiplies and 6 adds per point instead of the quaternion form's 15 and 15) and stream the
// points in a loop whose count is visibly a multiple of 16 (n & ~15), followed by a scalar tail. A
// trip count that is a known multiple of every vector width is what g++'s -O2 vectorizer (the "very
// cheap" cost model: no runtime alias checks, no scalar epilogue) accepts, and __restrict on the
// kernels removes the alias checks it refuses to emit. (Fixed-count inner blocks of 16 also
// vectorize at -O2, but at -O3 g++ unrolls them and rebuilds the matrix vectors in every block.)
// In-place calls (out == in) go to a kernel with one pointer per array, where a read and a write of
// the same element are visibly the same object. The compilers vectorize these plain loops at -O2
// (SSE2) and at -O3 -march=native. One exception, measured by bench/: g++ with AVX-512 gets the same
// arithmetic written in GNU vector types (g++ 12 otherwise re-loads every input once per use), and
// streaming stores for outputs larger than the caches; everything else takes the plain loops.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "../config.hpp"
#include "../quat.hpp"
#include "../vec3.hpp"
#include "batch_avx512.hpp"
#include "batch_point_map.hpp"
#include "rotate_terms.hpp"

// __restrict is honoured on a function's own parameters; g++ forgets it once the function is inlined
// into a caller whose pointers are not restrict, so the kernels are kept out of line (one call per
// batch).
#if defined(__GNUC__) || defined(__clang__)
#define HAMILTON_DETAIL_RESTRICT __restrict
#define HAMILTON_DETAIL_NOINLINE __attribute__((noinline))
#elif defined(_MSC_VER)
#define HAMILTON_DETAIL_RESTRICT __restrict
#define HAMILTON_DETAIL_NOINLINE __declspec(noinline)
#else
#define HAMILTON_DETAIL_RESTRICT
#define HAMILTON_DETAIL_NOINLINE
#endif
namespace hamilton {

namespace detail {

// Array of structs, out-of-place: in and out do not overlap.
template <class F, class T>
HAMILTON_DETAIL_NOINLINE void map_aos(const F f, const vec3<T>* HAMILTON_DETAIL_RESTRICT in, vec3<T>* HAMILTON_DETAIL_RESTRICT out,
             std::size_t n) noexcept {
    std::size_t i = 0;
#if HAMILTON_DETAIL_GNU_VECTORS
    if constexpr (gnu_vectors_for<T>) {
        if (n * sizeof(vec3<T>) >= stream_bytes) {
            for (; i < n && !aligned64(out + i); ++i) f(in[i].x, in[i].y, in[i].z, out[i].x, out[i].y, out[i].z);
            i = map_aos_vectors<true>(f, in, out, i, n);
            stream_fence();  // order the streaming stores before anything the caller does next
        } else {
            i = map_aos_vectors<false>(f, in, out, 0, n);
        }
    } else
#endif
    {
        for (const std::size_t bulk = whole_blocks(n); i < bulk; ++i) f(in[i].x, in[i].y, in[i].z, out[i].x, out[i].y, out[i].z);
    }
    for (; i < n; ++i) f(in[i].x, in[i].y, in[i].z, out[i].x, out[i].y, out[i].z);
}

// Array of structs, in place.
template <class F, class T>
HAMILTON_DETAIL_NOINLINE void map_aos_inplace(const F f, vec3<T>* p, std::size_t n) noexcept {
    std::size_t i = 0;
#if HAMILTON_DETAIL_GNU_VECTORS
    if constexpr (gnu_vectors_for<T>) {
        i = map_aos_vectors<false>(f, p, p, 0, n);
    } else
#endif
    {
        for (const std::size_t bulk = whole_blocks(n); i < bulk; ++i) f(p[i].x, p[i].y, p[i].z, p[i].x, p[i].y, p[i].z);
    }
    for (; i < n; ++i) f(p[i].x, p[i].y, p[i].z, p[i].x, p[i].y, p[i].z);
}

// Structure of arrays, out-of-place: no output array overlaps an input array or another output.
template <class F, class T>
HAMILTON_DETAIL_NOINLINE void map_soa(const F f, const T* HAMILTON_DETAIL_RESTRICT ix, const T* HAMILTON_DETAIL_RESTRICT iy,
             const T* HAMILTON_DETAIL_RESTRICT iz, T* HAMILTON_DETAIL_RESTRICT ox, T* HAMILTON_DETAIL_RESTRICT oy,
             T* HAMILTON_DETAIL_RESTRICT oz, std::size_t n) noexcept {
    std::size_t i = 0;
#if HAMILTON_DETAIL_GNU_VECTORS
    if constexpr (gnu_vectors_for<T>) {
        const auto misalignment = [](const T* p) { return reinterpret_cast<std::uintptr_t>(p) % 64; };
        if (3 * n * sizeof(T) >= stream_bytes && misalignment(ox) == misalignment(oy) &&
            misalignment(ox) == misalignment(oz)) {
            for (; i < n && !aligned64(ox + i); ++i) f(ix[i], iy[i], iz[i], ox[i], oy[i], oz[i]);
            i = map_soa_vectors<true>(f, ix, iy, iz, ox, oy, oz, i, n);
            stream_fence();
        } else {
            i = map_soa_vectors<false>(f, ix, iy, iz, ox, oy, oz, 0, n);
        }
    } else
#endif
    {
        for (const std::size_t bulk = whole_blocks(n); i < bulk; ++i) f(ix[i], iy[i], iz[i], ox[i], oy[i], oz[i]);
    }
    for (; i < n; ++i) f(ix[i], iy[i], iz[i], ox[i], oy[i], oz[i]);
}

// Structure of arrays, in place: x, y, z are three distinct arrays.
template <class F, class T>
HAMILTON_DETAIL_NOINLINE void map_soa_inplace(const F f, T* HAMILTON_DETAIL_RESTRICT x, T* HAMILTON_DETAIL_RESTRICT y, T* HAMILTON_DETAIL_RESTRICT z,
                     std::size_t n) noexcept {
    std::size_t i = 0;
#if HAMILTON_DETAIL_GNU_VECTORS
    if constexpr (gnu_vectors_for<T>) {
        i = map_soa_vectors<false>(f, x, y, z, x, y, z, 0, n);
    } else
#endif
    {
        for (const std::size_t bulk = whole_blocks(n); i < bulk; ++i) f(x[i], y[i], z[i], x[i], y[i], z[i]);
    }
    for (; i < n; ++i) f(x[i], y[i], z[i], x[i], y[i], z[i]);
}

// Any other aliasing of the structure-of-arrays form (say out_x == in_y): plain loop, each element
// read completely before it is written. Correct whenever output i aliases only input i.
template <class F, class T>
void map_soa_general(const F f, const T* ix, const T* iy, const T* iz, T* ox, T* oy, T* oz,
                     std::size_t n) noexcept {
    for (std::size_t i = 0; i < n; ++i) {
        T rx, ry, rz;
        f(ix[i], iy[i], iz[i], rx, ry, rz);
        ox[i] = rx;
        oy[i] = ry;
        oz[i] = rz;
    }
}

template <class F, class T>
void dispatch_aos(const F f, const vec3<T>* in, vec3<T>* out, std::size_t n) noexcept {
    static_assert(sizeof(vec3<T>) == 3 * sizeof(T), "vec3<T> must be three packed T");
    if (in == out) return map_aos_inplace(f, out, n);
    HAMILTON_ASSERT(!ranges_overlap(in, n, out, n));
    map_aos(f, in, out, n);
}

template <class F, class T>
void dispatch_soa(const F f, const T* ix, const T* iy, const T* iz, T* ox, T* oy, T* oz,
                  std::size_t n) noexcept {
    if (ox == ix && oy == iy && oz == iz) {
        HAMILTON_ASSERT(!ranges_overlap(ox, n, oy, n) && !ranges_overlap(ox, n, oz, n) &&
                        !ranges_overlap(oy, n, oz, n));
        return map_soa_inplace(f, ox, oy, oz, n);
    }
    const T* const ins[3] = {ix, iy, iz};
    const T* const outs[3] = {ox, oy, oz};
    bool disjoint = true;
    for (const T* o : outs)
        for (const T* a : ins) disjoint = disjoint && !ranges_overlap(o, n, a, n);
    const bool outs_disjoint = !ranges_overlap(ox, n, oy, n) && !ranges_overlap(ox, n, oz, n) &&
                               !ranges_overlap(oy, n, oz, n);
    if (disjoint && outs_disjoint) return map_soa(f, ix, iy, iz, ox, oy, oz, n);
    // Otherwise each output array must be one of the input arrays exactly (output i then aliases
    // only input i, which map_soa_general reads before it writes) or overlap none of them. A shifted
    // overlap (out_x = in_x + 1) would read values already overwritten.
    bool aliasing_ok = outs_disjoint;
    for (const T* o : outs) {
        bool exact = false, overlaps = false;
        for (const T* a : ins) {
            exact = exact || o == a;
            overlaps = overlaps || ranges_overlap(o, n, a, n);
        }
        aliasing_ok = aliasing_ok && (exact || !overlaps);
    }
    HAMILTON_ASSERT(aliasing_ok);
    map_soa_general(f, ix, iy, iz, ox, oy, oz, n);
}

// Many pairs: out[i] = rotate(q[i], in[i]) by rotate_terms, rotate()'s own formula (the same bits,
// fused in the same order where the target has FMA).
template <class T>
HAMILTON_DETAIL_INLINE void rotate_pair(const quat<T>& q, T vx, T vy, T vz, T& ox, T& oy, T& oz) noexcept {
    rotate_terms<T>(q.x, q.y, q.z, q.w, vx, vy, vz, ox, oy, oz);
}

// Four float pairs in SSE lanes where there is no AVX (g++ leaves the array-of-structs loop scalar
// at -O2: 2.8 ns a pair against 1.8): the quaternions transposed into x, y, z, w, the three vectors
// of four points into vx, vy, vz, rotate_terms on them (the same bits), and the results
// interleaved back. Reads every input before the first store, so src may be dst (in place). With AVX the compilers' own loops are faster (measured).
#if defined(__SSE2__) && !defined(__AVX__) && (defined(__GNUC__) || defined(__clang__)) && defined(__has_builtin) && \
    !defined(HAMILTON_NO_GNU_VECTORS)
#if __has_builtin(__builtin_shufflevector)
#define HAMILTON_DETAIL_PAIRS_LANES 1
#endif
#endif
#ifndef HAMILTON_DETAIL_PAIRS_LANES
#define HAMILTON_DETAIL_PAIRS_LANES 0
#endif
// The 4x4 transpose of GNU vectors of type v4 (here and in batch_anim.hpp): rows r0..r3 (four
// quaternions) to columns (x, y, z, w), and back.
#define HAMILTON_DETAIL_TRANSPOSE4(r0, r1, r2, r3, c0, c1, c2, c3)                 \
    do {                                                                        \
        const v4 t0_ = __builtin_shufflevector(r0, r1, 0, 4, 1, 5);             \
        const v4 t1_ = __builtin_shufflevector(r0, r1, 2, 6, 3, 7);             \
        const v4 t2_ = __builtin_shufflevector(r2, r3, 0, 4, 1, 5);             \
        const v4 t3_ = __builtin_shufflevector(r2, r3, 2, 6, 3, 7);             \
        c0 = __builtin_shufflevector(t0_, t2_, 0, 1, 4, 5);                     \
        c1 = __builtin_shufflevector(t0_, t2_, 2, 3, 6, 7);                     \
        c2 = __builtin_shufflevector(t1_, t3_, 0, 1, 4, 5);                     \
        c3 = __builtin_shufflevector(t1_, t3_, 2, 3, 6, 7);                     \
    } while (false)

#if defined(__has_builtin) && (defined(__GNUC__) || defined(__clang__))
#if __has_builtin(__builtin_shufflevector)
// The same transpose in each group of four lanes of a GNU vector V of 4, 8 or 16 lanes, where one
// instruction shuffles all groups at once (AVX's and AVX-512's in-lane unpacks). Row k holds N / 4
// quaternions, one per group; column lane 4 g + j gets quaternion j N / 4 + g of the N. The rows
// of that permuted order are the same call on the columns, so the same call also transposes back.
template <class V>
HAMILTON_DETAIL_INLINE void transpose_groups(const V& r0, const V& r1, const V& r2, const V& r3, V& c0, V& c1, V& c2,
                                             V& c3) noexcept {
    using v4 = V;
    constexpr std::size_t n = sizeof(V) / sizeof(r0[0]);
    static_assert(n == 4 || n == 8 || n == 16, "4, 8 or 16 lanes");
    if constexpr (n == 4) {
        HAMILTON_DETAIL_TRANSPOSE4(r0, r1, r2, r3, c0, c1, c2, c3);
    } else if constexpr (n == 8) {
#define HAMILTON_DETAIL_GROUPS8(a, b, i, j, k, l) \
    __builtin_shufflevector(a, b, i, j, k, l, (i) + 4, (j) + 4, (k) + 4, (l) + 4)
        const v4 t0 = HAMILTON_DETAIL_GROUPS8(r0, r1, 0, 8, 1, 9), t1 = HAMILTON_DETAIL_GROUPS8(r0, r1, 2, 10, 3, 11);
        const v4 t2 = HAMILTON_DETAIL_GROUPS8(r2, r3, 0, 8, 1, 9), t3 = HAMILTON_DETAIL_GROUPS8(r2, r3, 2, 10, 3, 11);
        c0 = HAMILTON_DETAIL_GROUPS8(t0, t2, 0, 1, 8, 9), c1 = HAMILTON_DETAIL_GROUPS8(t0, t2, 2, 3, 10, 11);
        c2 = HAMILTON_DETAIL_GROUPS8(t1, t3, 0, 1, 8, 9), c3 = HAMILTON_DETAIL_GROUPS8(t1, t3, 2, 3, 10, 11);
#undef HAMILTON_DETAIL_GROUPS8
    } else {
#define HAMILTON_DETAIL_GROUPS16(a, b, i, j, k, l)                                                                  \
    __builtin_shufflevector(a, b, i, j, k, l, (i) + 4, (j) + 4, (k) + 4, (l) + 4, (i) + 8, (j) + 8, (k) + 8, (l) + 8, \
                            (i) + 12, (j) + 12, (k) + 12, (l) + 12)
        const v4 t0 = HAMILTON_DETAIL_GROUPS16(r0, r1, 0, 16, 1, 17), t1 = HAMILTON_DETAIL_GROUPS16(r0, r1, 2, 18, 3, 19);
        const v4 t2 = HAMILTON_DETAIL_GROUPS16(r2, r3, 0, 16, 1, 17), t3 = HAMILTON_DETAIL_GROUPS16(r2, r3, 2, 18, 3, 19);
        c0 = HAMILTON_DETAIL_GROUPS16(t0, t2, 0, 1, 16, 17), c1 = HAMILTON_DETAIL_GROUPS16(t0, t2, 2, 3, 18, 19);
        c2 = HAMILTON_DETAIL_GROUPS16(t1, t3, 0, 1, 16, 17), c3 = HAMILTON_DETAIL_GROUPS16(t1, t3, 2, 3, 18, 19);
#undef HAMILTON_DETAIL_GROUPS16
    }
}
// The quaternions q[0, N) as x, y, z, w vectors of N lanes in transpose_groups' order, and back
// to out. Named vectors, not an array of them: g++ kept such arrays on the stack (16 extra stores
// a pass of compose).
template <class V, class Q>
HAMILTON_DETAIL_INLINE void load_groups(const Q* q, V& x, V& y, V& z, V& w) noexcept {
    constexpr std::size_t per = sizeof(V) / sizeof(Q);  // quaternions a vector
    V r0, r1, r2, r3;
    std::memcpy(&r0, q, sizeof r0), std::memcpy(&r1, q + per, sizeof r1);
    std::memcpy(&r2, q + 2 * per, sizeof r2), std::memcpy(&r3, q + 3 * per, sizeof r3);
    // Pinned: g++ otherwise folds each load into both unpacks that read it (batch compose, g++ -O3
    // -march=native, 1 Ki: 0.26-0.37 ns a product unpinned, 0.23 pinned).
    HAMILTON_DETAIL_PIN(r0); HAMILTON_DETAIL_PIN(r1); HAMILTON_DETAIL_PIN(r2); HAMILTON_DETAIL_PIN(r3);
    transpose_groups(r0, r1, r2, r3, x, y, z, w);
}
template <class V, class Q>
HAMILTON_DETAIL_INLINE void store_groups(Q* out, const V& x, const V& y, const V& z, const V& w) noexcept {
    constexpr std::size_t per = sizeof(V) / sizeof(Q);
    V r0, r1, r2, r3;
    transpose_groups(x, y, z, w, r0, r1, r2, r3);
    std::memcpy(static_cast<void*>(out), &r0, sizeof r0), std::memcpy(static_cast<void*>(out + per), &r1, sizeof r1);
    std::memcpy(static_cast<void*>(out + 2 * per), &r2, sizeof r2);
    std::memcpy(static_cast<void*>(out + 3 * per), &r3, sizeof r3);
}
// One pass of the array-of-structs pairs kernels: the quaternions by load_groups and the 3 N
// coordinates of their N points as three vectors; and the three result vectors back (every load
// before any store).
template <class V, class Q, class T>
HAMILTON_DETAIL_INLINE void load_pairs(const Q* q, const T* src, V& x, V& y, V& z, V& w, V& a0, V& a1,
                                       V& a2) noexcept {
    constexpr std::size_t n = sizeof(V) / sizeof(T);
    load_groups(q, x, y, z, w);
    std::memcpy(&a0, src, sizeof a0), std::memcpy(&a1, src + n, sizeof a1), std::memcpy(&a2, src + 2 * n, sizeof a2);
}
template <class V, class T>
HAMILTON_DETAIL_INLINE void store_three(T* dst, const V& o0, const V& o1, const V& o2) noexcept {
    constexpr std::size_t n = sizeof(V) / sizeof(T);
    std::memcpy(dst, &o0, sizeof o0), std::memcpy(dst + n, &o1, sizeof o1), std::memcpy(dst + 2 * n, &o2, sizeof o2);
}
// A vector of one value per quaternion (a weight) in transpose_groups' column order.
template <class V>
HAMILTON_DETAIL_INLINE V in_group_order(const V& v) noexcept {
    constexpr std::size_t n = sizeof(V) / sizeof(v[0]);
    if constexpr (n == 4) return v;
    else if constexpr (n == 8) return __builtin_shufflevector(v, v, 0, 2, 4, 6, 1, 3, 5, 7);
    else return __builtin_shufflevector(v, v, 0, 4, 8, 12, 1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15);
}
// One pass of an array-of-structs pairs kernel in vectors V of T: load_pairs, pick (the three
// point vectors to vx, vy, vz in load_groups' order), rotate_terms, place (the inverse), store.
template <class V, class T, class Pick, class Place>
HAMILTON_DETAIL_INLINE void rotate_pairs_pass(const quat<T>* q, const T* src, T* dst, const Pick& pick,
                                              const Place& place) noexcept {
    static_assert(sizeof(quat<T>) == 4 * sizeof(T) && sizeof(vec3<T>) == 3 * sizeof(T), "packed x, y, z(, w)");
    V x, y, z, w, a0, a1, a2, vx, vy, vz, rx, ry, rz, o0, o1, o2;
    load_pairs(q, src, x, y, z, w, a0, a1, a2);
    pick(a0, a1, a2, vx, vy, vz);
    rotate_terms<T>(x, y, z, w, vx, vy, vz, rx, ry, rz);
    place(rx, ry, rz, o0, o1, o2);
    store_three(dst, o0, o1, o2);
}
#endif
#endif

#if HAMILTON_DETAIL_PAIRS_LANES
inline void rotate_four_pairs(const quat<float>* q, const float* src, float* dst) noexcept {
    typedef float v4 __attribute__((vector_size(16)));
    // a0 = x0 y0 z0 x1, a1 = y1 z1 x2 y2, a2 = z2 x3 y3 z3
    rotate_pairs_pass<v4>(
        q, src, dst,
        [](const v4& a0, const v4& a1, const v4& a2, v4& vx, v4& vy, v4& vz) {
            vx = __builtin_shufflevector(__builtin_shufflevector(a0, a1, 0, 3, 6, 6), a2, 0, 1, 2, 5);
            vy = __builtin_shufflevector(__builtin_shufflevector(a0, a1, 1, 4, 7, 7), a2, 0, 1, 2, 6);
            vz = __builtin_shufflevector(__builtin_shufflevector(a0, a1, 2, 5, 5, 5), a2, 0, 1, 4, 7);
        },
        [](const v4& rx, const v4& ry, const v4& rz, v4& o0, v4& o1, v4& o2) {
            const v4 lo = __builtin_shufflevector(rx, ry, 0, 4, 1, 5);  // x0 y0 x1 y1
            const v4 hi = __builtin_shufflevector(rx, ry, 2, 6, 3, 7);  // x2 y2 x3 y3
            o0 = __builtin_shufflevector(lo, rz, 0, 1, 4, 2);
            o1 = __builtin_shufflevector(__builtin_shufflevector(lo, rz, 3, 5, 3, 5), hi, 0, 1, 4, 5);
            o2 = __builtin_shufflevector(__builtin_shufflevector(rz, hi, 2, 6, 7, 3), rz, 0, 1, 2, 7);
        });
}
#endif
// Sixteen float pairs in AVX-512 lanes (g++'s and clang's own loops: 0.35 ns a pair, this 0.32): the
// quaternions by load_groups, the 48 floats of the points picked into vx, vy, vz in load_groups'
// order (two two-source permutes each), rotate_terms on them, and the inverse permutes. As
// rotate_four_pairs, every input is read before the first store, so src may be dst.
#if defined(__AVX512F__) && defined(__has_builtin) && (defined(__GNUC__) || defined(__clang__)) && \
    !defined(HAMILTON_NO_GNU_VECTORS)
#if __has_builtin(__builtin_shufflevector)
#define HAMILTON_DETAIL_PAIRS_LANES16 1
#endif
#endif
#ifndef HAMILTON_DETAIL_PAIRS_LANES16
#define HAMILTON_DETAIL_PAIRS_LANES16 0
#endif
#if HAMILTON_DETAIL_PAIRS_LANES16
inline void rotate_sixteen_pairs(const quat<float>* q, const float* src, float* dst) noexcept {
    typedef float v16 __attribute__((vector_size(64)));
    // Lane 4 g + j holds point e = 4 j + g; component c is float 3 e + c of a0 a1 a2: the inner
    // permute takes the floats below 32 (a0, a1), the outer one the rest from a2 (index 16 + k is
    // a2[k]); the outputs are the inverse (float k of o0 o1 o2 from lane 4 (e % 4) + e / 4, e = k / 3).
    rotate_pairs_pass<v16>(
        q, src, dst,
        [](const v16& a0, const v16& a1, const v16& a2, v16& vx, v16& vy, v16& vz) {
            vx = __builtin_shufflevector(__builtin_shufflevector(a0, a1, 0, 12, 24, 3, 3, 15, 27, 7, 6, 18, 30, 11, 9, 21, 14, 15), a2,
                0, 1, 2, 20, 4, 5, 6, 23, 8, 9, 10, 26, 12, 13, 17, 29);
            vy = __builtin_shufflevector(__builtin_shufflevector(a0, a1, 1, 13, 25, 3, 4, 16, 28, 7, 7, 19, 31, 11, 10, 22, 14, 15), a2,
                0, 1, 2, 21, 4, 5, 6, 24, 8, 9, 10, 27, 12, 13, 18, 30);
            vz = __builtin_shufflevector(__builtin_shufflevector(a0, a1, 2, 14, 26, 3, 5, 17, 29, 7, 8, 20, 10, 11, 11, 23, 14, 15), a2,
                0, 1, 2, 22, 4, 5, 6, 25, 8, 9, 16, 28, 12, 13, 19, 31);
        },
        [](const v16& rx, const v16& ry, const v16& rz, v16& o0, v16& o1, v16& o2) {
            o0 = __builtin_shufflevector(__builtin_shufflevector(rx, ry, 0, 16, 0, 4, 20, 0, 8, 24, 0, 12, 28, 0, 1, 17, 0, 5), rz,
                0, 1, 16, 3, 4, 20, 6, 7, 24, 9, 10, 28, 12, 13, 17, 15);
            o1 = __builtin_shufflevector(__builtin_shufflevector(rx, ry, 21, 0, 9, 25, 0, 13, 29, 0, 2, 18, 0, 6, 22, 0, 10, 26), rz,
                0, 21, 2, 3, 25, 5, 6, 29, 8, 9, 18, 11, 12, 22, 14, 15);
            o2 = __builtin_shufflevector(__builtin_shufflevector(rx, ry, 0, 14, 30, 0, 3, 19, 0, 7, 23, 0, 11, 27, 0, 15, 31, 0), rz,
                26, 1, 2, 30, 4, 5, 19, 7, 8, 23, 10, 11, 27, 13, 14, 31);
        });
}
#endif
// Eight double pairs in AVX-512 lanes, rotate_sixteen_pairs' scheme for double: g++ vectorizes
// the plain loop of the fused formula with spills (native, 1 Ki: 1.07 ns a pair against GLM's
// 0.75; this kernel 0.76 against 0.83 in the main run). Lane 4 g + j holds point e = 2 j + g; component c is double 3 e + c of a0 a1 a2 (index
// 8 + k of the second permute is a2[k]); the outputs are the inverse (double k from lane
// 4 (e % 2) + e / 2, e = k / 3).
#if HAMILTON_DETAIL_PAIRS_LANES16
inline void rotate_eight_pairs(const quat<double>* q, const double* src, double* dst) noexcept {
    typedef double v8 __attribute__((vector_size(64)));
    rotate_pairs_pass<v8>(
        q, src, dst,
        [](const v8& a0, const v8& a1, const v8& a2, v8& vx, v8& vy, v8& vz) {
            vx = __builtin_shufflevector(__builtin_shufflevector(a0, a1, 0, 6, 12, 0, 3, 9, 15, 0), a2, 0, 1, 2, 10, 4, 5, 6, 13);
            vy = __builtin_shufflevector(__builtin_shufflevector(a0, a1, 1, 7, 13, 0, 4, 10, 0, 0), a2, 0, 1, 2, 11, 4, 5, 8, 14);
            vz = __builtin_shufflevector(__builtin_shufflevector(a0, a1, 2, 8, 14, 0, 5, 11, 0, 0), a2, 0, 1, 2, 12, 4, 5, 9, 15);
        },
        [](const v8& rx, const v8& ry, const v8& rz, v8& o0, v8& o1, v8& o2) {
            o0 = __builtin_shufflevector(__builtin_shufflevector(rx, ry, 0, 8, 0, 4, 12, 0, 1, 9), rz, 0, 1, 8, 3, 4, 12, 6, 7);
            o1 = __builtin_shufflevector(__builtin_shufflevector(rx, ry, 0, 5, 13, 0, 2, 10, 0, 6), rz, 9, 1, 2, 13, 4, 5, 10, 7);
            o2 = __builtin_shufflevector(__builtin_shufflevector(rx, ry, 14, 0, 3, 11, 0, 7, 15, 0), rz, 0, 14, 2, 3, 11, 5, 6, 15);
        });
}
#endif
// The leading pairs that the lane kernels take (float: all but the last n % 4 or n % 16); returns how many.
template <class T>
inline std::size_t rotate_pairs_lanes(const quat<T>* q, const vec3<T>* in, vec3<T>* out,
                                                                   std::size_t n) noexcept {
    std::size_t i = 0;
#if HAMILTON_DETAIL_PAIRS_LANES16
    if constexpr (std::is_same_v<T, float>)
        for (; i + 16 <= n; i += 16) rotate_sixteen_pairs(q + i, &in[i].x, &out[i].x);
    else if constexpr (std::is_same_v<T, double>)
        for (; i + 8 <= n; i += 8) rotate_eight_pairs(q + i, &in[i].x, &out[i].x);
#elif HAMILTON_DETAIL_PAIRS_LANES
    if constexpr (std::is_same_v<T, float>)
        for (; i + 4 <= n; i += 4) rotate_four_pairs(q + i, &in[i].x, &out[i].x);
#else
    static_cast<void>(q);
    static_cast<void>(in);
    static_cast<void>(out);
    static_cast<void>(n);
#endif
    return i;
}

template <class T>
HAMILTON_DETAIL_NOINLINE void rotate_pairs(const quat<T>* HAMILTON_DETAIL_RESTRICT q, const vec3<T>* HAMILTON_DETAIL_RESTRICT in,
                  vec3<T>* HAMILTON_DETAIL_RESTRICT out, std::size_t n) noexcept {
    std::size_t i = rotate_pairs_lanes(q, in, out, n);
    for (const std::size_t bulk = whole_blocks(n); i < bulk; ++i)
        rotate_pair(q[i], in[i].x, in[i].y, in[i].z, out[i].x, out[i].y, out[i].z);
    for (; i < n; ++i) rotate_pair(q[i], in[i].x, in[i].y, in[i].z, out[i].x, out[i].y, out[i].z);
}

template <class T>
HAMILTON_DETAIL_NOINLINE void rotate_pairs_inplace(const quat<T>* HAMILTON_DETAIL_RESTRICT q, vec3<T>* HAMILTON_DETAIL_RESTRICT p,
                          std::size_t n) noexcept {
    std::size_t i = rotate_pairs_lanes(q, p, p, n);
    for (const std::size_t bulk = whole_blocks(n); i < bulk; ++i)
        rotate_pair(q[i], p[i].x, p[i].y, p[i].z, p[i].x, p[i].y, p[i].z);
    for (; i < n; ++i) rotate_pair(q[i], p[i].x, p[i].y, p[i].z, p[i].x, p[i].y, p[i].z);
}

}  // namespace detail

}  // namespace hamilton
