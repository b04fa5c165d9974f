// SPDX-License-Identifier: MIT
// Internal: the kernels of batch.hpp's animation and skinning functions (pose blending, compose,
// normalize, skinning palettes, pairs in the structure-of-arrays layout).
//
// Every kernel computes, per element, the same expressions as the single-element function it
// mirrors, so its results are the same bits (where the compiler does not contract a * b + c
// differently in the two loops). Those functions have a fast path for the common case (|q|² in
// squares_in_range) and an out-of-line cold path for the rest. The kernels run the fast path
// branch-free over chunks of anim_chunk elements with __restrict pointers (what lets the compilers
// vectorize at -O2 without runtime alias checks), OR together "this element needs the cold path",
// and the driver recomputes a flagged chunk element by element with the single-element function.
// In place (out == an input) the driver first copies the input chunk to the stack, so the kernel's
// pointers never alias. The structure-of-arrays forms gather a chunk into the same stack buffers
// and run the same kernels. Included by batch.hpp after its own internals (ranges_overlap,
// rotate_pair) and its quat_arrays view.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "../interpolation.hpp"
#include "../mat3.hpp"
#include "../mat4.hpp"
#include "../quat.hpp"
#include "../rotation.hpp"
#include "../vec3.hpp"
#include "../quat_arrays.hpp"
#include "batch_kernels.hpp"
#include "fp.hpp"
#include "traits.hpp"

#if defined(__SSE2__) || defined(_M_X64)
#include <immintrin.h>  // sqrt of a block (sqrt_chunk), the palettes' transposed stores
#endif

// __restrict is honoured on a function's own parameters (and forgotten once it is inlined), so the
// kernels stay out of line: one call per chunk.
#if defined(__GNUC__) || defined(__clang__)
#define HAMILTON_DETAIL_ANIM_NOINLINE __attribute__((noinline))
#define HAMILTON_DETAIL_ANIM_RESTRICT __restrict
#elif defined(_MSC_VER)
#define HAMILTON_DETAIL_ANIM_NOINLINE __declspec(noinline)
#define HAMILTON_DETAIL_ANIM_RESTRICT __restrict
#else
#define HAMILTON_DETAIL_ANIM_NOINLINE
#define HAMILTON_DETAIL_ANIM_RESTRICT
#endif
// g++'s -O2 cost model ("very cheap") refuses any loop that needs a permutation, which every
// array-of-structs loop of quaternions does; the kernels ask for the full one.
#if defined(__GNUC__) && !defined(__clang__)
#define HAMILTON_DETAIL_ANIM_VECTORIZE __attribute__((optimize("vect-cost-model=dynamic")))
#else
#define HAMILTON_DETAIL_ANIM_VECTORIZE
#endif

namespace hamilton {

namespace detail {

template <class T>
struct anim_identity {
    using type = T;
};
// A parameter type that takes no part in template argument deduction.
template <class T>
using anim_nondeduced = typename anim_identity<T>::type;

// Elements per kernel call: a multiple of 16 (the widest vector of floats), small enough that the
// stack copies of one chunk stay in L1.
inline constexpr std::size_t anim_chunk = 64;

// !squares_in_range(n) without a branch (both compares evaluated), so the loop stays vectorizable.
template <class T>
constexpr unsigned out_of_range(T n) noexcept {
    return static_cast<unsigned>(!(n >= square_range<T>::min_square)) |
           static_cast<unsigned>(!(n <= square_range<T>::max_square));
}

// The two tests above and is_near_unit's as T, 1 where the element needs the cold path, stored per
// element and tested afterwards (any_flag): g++ -O2 vectorizes neither a narrowing of double
// compares to a 32-bit flag nor a select of 64-bit integers, either of which keeps the whole loop
// scalar; a select between two doubles it does vectorize.
template <class T>
constexpr T out_of_range_flag(T n) noexcept {
    return out_of_range(n) ? T(1) : T(0);
}
template <class T>
constexpr T not_near_unit_flag(T n) noexcept {
    return is_near_unit(n) ? T(0) : T(1);
}
template <class T>
inline unsigned any_flag(const T* f, std::size_t m) noexcept {
    unsigned r = 0;
    for (std::size_t i = 0; i < m; ++i) r |= static_cast<unsigned>(f[i] > T(0));  // each 0 or 1
    return r;
}

// v[j] = std::sqrt(v[j]) for j < m, m a multiple of 16. std::sqrt is a library call that may set
// errno, which keeps g++ and clang 14 from vectorizing it unless the user passes -fno-math-errno;
// the vector instructions are correctly rounded like it, so the results are the same bits.
template <class T>
inline void sqrt_chunk(T* v, std::size_t m) noexcept {
#if defined(__SSE2__) || defined(_M_X64)
    if constexpr (std::is_same_v<T, float>) {
#if defined(__AVX__)
        for (std::size_t k = 0; k < m; k += 8) _mm256_storeu_ps(v + k, _mm256_sqrt_ps(_mm256_loadu_ps(v + k)));
#else
        for (std::size_t k = 0; k < m; k += 4) _mm_storeu_ps(v + k, _mm_sqrt_ps(_mm_loadu_ps(v + k)));
#endif
        return;
    } else if constexpr (std::is_same_v<T, double>) {
#if defined(__AVX__)
        for (std::size_t k = 0; k < m; k += 4) _mm256_storeu_pd(v + k, _mm256_sqrt_pd(_mm256_loadu_pd(v + k)));
#else
        for (std::size_t k = 0; k < m; k += 2) _mm_storeu_pd(v + k, _mm_sqrt_pd(_mm_loadu_pd(v + k)));
#endif
        return;
    }
#endif
    for (std::size_t j = 0; j < m; ++j) v[j] = std::sqrt(v[j]);
}

// Outputs of at least stream_bytes are written with non-temporal stores where the target has them:
// an ordinary store first reads the line it overwrites, a third memory stream next to the input and
// the output. The palettes stream from their own kernels (SSE2); the compose and SoA pairs kernels
// write each chunk to the stack and stream_chunk copies it out, with AVX only (measured at 4 Mi on
// Zen 5: with -O3 -march=native, float compose 1.14-1.21 -> 0.96-1.18 ns, SoA pairs 1.04-1.07 ->
// 0.71-0.83 ns, and double alike; with SSE2 only the same chunks ran slower, 1.20-1.25 -> 1.63-1.86
// ns for compose; normalize and nlerp ran slower with g++ native).
#if defined(__SSE2__) || defined(_M_X64)
// Orders the non-temporal stores before anything the caller does next (sfence).
inline void stream_fence_anim() noexcept { _mm_sfence(); }
#else
inline void stream_fence_anim() noexcept {}
#endif
#if defined(__AVX__)
inline constexpr bool anim_streams = true;
// The bytes of one chunk, computed into the stack, written out bypassing the cache (movntdq),
// with ordinary stores for the bytes before dst's first 16-byte boundary and after its last.
inline void stream_chunk(void* dst, const void* src, std::size_t bytes) noexcept {
    auto* d = static_cast<unsigned char*>(dst);
    const auto* s = static_cast<const unsigned char*>(src);
    std::size_t head = (16 - reinterpret_cast<std::uintptr_t>(dst) % 16) % 16;
    if (head > bytes) head = bytes;
    std::memcpy(d, s, head);
    std::size_t k = head;
    for (; k + 16 <= bytes; k += 16)
        _mm_stream_si128(reinterpret_cast<__m128i*>(d + k), _mm_loadu_si128(reinterpret_cast<const __m128i*>(s + k)));
    std::memcpy(d + k, s + k, bytes - k);
}
#else
inline constexpr bool anim_streams = false;
inline void stream_chunk(void* dst, const void* src, std::size_t bytes) noexcept { std::memcpy(dst, src, bytes); }
#endif
// Whether an output of n elements of `bytes` each is written through stream_chunk.
inline bool anim_stream(std::size_t n, std::size_t bytes) noexcept {
    return anim_streams && n >= stream_bytes / bytes;
}

template <class T>
inline quat<T> load(const quat<T>* p, std::size_t i) noexcept {
    // Component by component: a whole-struct copy is an aggregate load clang's vectorizer refuses.
    return {p[i].x, p[i].y, p[i].z, p[i].w};
}
template <class T>
inline void store(quat<T>* p, std::size_t i, const quat<T>& q) noexcept {
    p[i].x = q.x;
    p[i].y = q.y;
    p[i].z = q.z;
    p[i].w = q.w;
}

// The three quaternion kernels. m is a multiple of 16 and at most anim_chunk; t is read at
// t[i * TS] (TS = 0: one weight). Each returns non-zero when an element needs the cold path.
enum class quat_op { normalize, compose, nlerp };

// out[i] = q[i] / sqrt(n[i]), normalize()'s fast path, with n[i] = |q[i]|² given.
template <class T>
inline void divide_by_sqrt(const quat<T>* HAMILTON_DETAIL_ANIM_RESTRICT q, T* n, quat<T>* HAMILTON_DETAIL_ANIM_RESTRICT out,
                           std::size_t m) noexcept {
    sqrt_chunk(n, m);
    for (std::size_t i = 0; i < (m & ~std::size_t(15)); ++i) {
        const quat<T> e = load(q, i);
        const T len = n[i];
        store(out, i, quat<T>{e.x / len, e.y / len, e.z / len, e.w / len});
    }
}

// nlerp's kernel in GNU vectors of four lanes, four elements at a time: the four quaternions
// transposed into x, y, z, w vectors (8 shuffles), nlerp()'s expressions on them in the same
// shapes (so the same bits, FMA contraction included), the lengths by sqrt_chunk, and the
// quotients transposed back. The compilers' own vectorization of the plain loop moves each
// component through a scalar register and back (270 instructions per four elements with SSE2).
#if (defined(__GNUC__) || defined(__clang__)) && defined(__has_builtin) && HAMILTON_DETAIL_HAS_BIT_CAST && \
    !defined(HAMILTON_NO_GNU_VECTORS)
#if __has_builtin(__builtin_shufflevector)
#define HAMILTON_DETAIL_NLERP_LANES 1
#endif
#endif
#ifndef HAMILTON_DETAIL_NLERP_LANES
#define HAMILTON_DETAIL_NLERP_LANES 0
#endif
// Where the array-of-structs form pays (measured): float everywhere (with AVX in 8 or 16 lanes
// through transpose_groups; g++'s own loop was faster than four lanes, not than these), double with
// AVX (four or, with AVX-512, eight doubles in one register; in two SSE registers g++ spills them).
#if defined(__x86_64__) && defined(__AVX__)
#define HAMILTON_DETAIL_NLERP_LANES_FOR(T) (fp_format<T> == 1 || fp_format<T> == 2)
#elif defined(__x86_64__) && defined(__SSE2__)
#define HAMILTON_DETAIL_NLERP_LANES_FOR(T) (fp_format<T> == 1)
#else
#define HAMILTON_DETAIL_NLERP_LANES_FOR(T) false
#endif
template <class T>
inline constexpr bool nlerp_lanes = HAMILTON_DETAIL_NLERP_LANES && HAMILTON_DETAIL_NLERP_LANES_FOR(T);
template <class T>
inline constexpr bool nlerp_soa_lanes = HAMILTON_DETAIL_NLERP_LANES && (fp_format<T> == 1 || fp_format<T> == 2);

#if HAMILTON_DETAIL_NLERP_LANES
// Vectors of Bytes bytes of T, and of the signed integers of its width (comparison masks).
template <class T, std::size_t Bytes>
struct lanes {
    typedef T v4 __attribute__((vector_size(Bytes)));
    using U = same_width_int<T>;
    typedef U u4 __attribute__((vector_size(Bytes)));
    static constexpr std::size_t count = Bytes / sizeof(T);
};
// The structure-of-arrays form needs no transposes, so it takes the widest vectors there are.
#if defined(__AVX512F__)
inline constexpr std::size_t soa_vector_bytes = 64;
#elif defined(__AVX__)
inline constexpr std::size_t soa_vector_bytes = 32;
#else
inline constexpr std::size_t soa_vector_bytes = 16;
#endif

// v in every lane of a vector of the widest width.
template <class T>
HAMILTON_DETAIL_INLINE typename lanes<T, soa_vector_bytes>::v4 lane_splat(T v) noexcept {
    typename lanes<T, soa_vector_bytes>::v4 r{};
    for (std::size_t k = 0; k < lanes<T, soa_vector_bytes>::count; ++k) r[k] = v;
    return r;
}
// All ones in the lanes where squares_in_range(nn) (NaN: no), for the lane kernels' checks.
template <class T, class V>
HAMILTON_DETAIL_INLINE typename lanes<T, soa_vector_bytes>::u4 lanes_in_range(const V& nn) noexcept {
    using u4 = typename lanes<T, soa_vector_bytes>::u4;
    const V lo4 = lane_splat(square_range<T>::min_square), hi4 = lane_splat(square_range<T>::max_square);
    return __builtin_bit_cast(u4, nn >= lo4) & __builtin_bit_cast(u4, nn <= hi4);
}
template <class T, class U4>
HAMILTON_DETAIL_INLINE bool all_lanes(const U4& m) noexcept {
    using U = same_width_int<T>;
    U all = ~U(0);
    for (std::size_t k = 0; k < lanes<T, soa_vector_bytes>::count; ++k) all &= m[k];
    return all == ~U(0);
}

// A and Out: quaternion pointers (AoS) or quat_arrays views (SoA), already offset to the chunk.
// Nothing is stored when an element needs the cold path (the driver then recomputes the chunk from
// its inputs, which in place are the outputs).
template <class T, class A, class Out>
HAMILTON_DETAIL_INLINE unsigned nlerp_block(const A& a, const A& b, const T* t, const Out& out, std::size_t bulk,
                                            std::size_t ts) noexcept {
    constexpr bool soa = std::is_class_v<A>;  // (a __restrict pointer is no std::is_pointer for clang)
    // Array-of-structs in the widest vectors too, through transpose_groups: measured faster than four
    // lanes with AVX and AVX-512 for float, and with AVX-512 for double (eight lanes, two quaternions
    // a vector: 2.69 against 1.65 ns an element, g++ -O3 -march=native, Zen 5, 1 Ki).
    using L = lanes<T, soa_vector_bytes>;
    using v4 = typename L::v4;
    using u4 = typename L::u4;
    using U = typename L::U;
    constexpr std::size_t step = L::count;
    // Two passes, every load before the first store: stores to out that a later load of a or b
    // would have to wait for (4 KiB apart, as large allocations often are) cost g++'s AVX code 3x.
    alignas(64) T ex[anim_chunk], ey[anim_chunk], ez[anim_chunk], ew[anim_chunk], n[anim_chunk];
    const U sign = sign_bit_mask<T>;
    const v4 zero = lane_splat(T(0)), one = lane_splat(T(1));
    u4 in_range = ~u4{};  // all ones
    for (std::size_t i = 0; i < bulk; i += step) {
        v4 x, y, z, w, bx, by, bz, bw;
        if constexpr (soa) {
            std::memcpy(&x, a.x + i, sizeof x), std::memcpy(&y, a.y + i, sizeof y);
            std::memcpy(&z, a.z + i, sizeof z), std::memcpy(&w, a.w + i, sizeof w);
            std::memcpy(&bx, b.x + i, sizeof bx), std::memcpy(&by, b.y + i, sizeof by);
            std::memcpy(&bz, b.z + i, sizeof bz), std::memcpy(&bw, b.w + i, sizeof bw);
        } else {
            load_groups(a + i, x, y, z, w);
            load_groups(b + i, bx, by, bz, bw);
        }
        v4 s;
        if (ts) {
            std::memcpy(&s, t + i, sizeof s);
            if constexpr (!soa) s = in_group_order(s);
        } else {
            s = lane_splat(t[0]);
        }
        const v4 c = (x * bx + z * bz) + (y * by + w * bw) + zero;  // nlerp_shortest's c + 0
        const v4 sb = __builtin_bit_cast(v4, __builtin_bit_cast(u4, s) ^ (__builtin_bit_cast(u4, c) & sign));
        const v4 sa = one - s;
        const v4 xa = sa * x, ya = sa * y, za = sa * z, wa = sa * w;  // each product its own statement,
        const v4 xb = sb * bx, yb = sb * by, zb = sb * bz, wb = sb * bw;  // as nlerp()'s operators
        const v4 e0 = xa + xb, e1 = ya + yb, e2 = za + zb, e3 = wa + wb;
        const v4 nn = (e0 * e0 + e2 * e2) + (e1 * e1 + e3 * e3);  // |e|², summed as nlerp_shortest
        in_range &= lanes_in_range<T>(nn);
        std::memcpy(ex + i, &e0, sizeof e0);
        std::memcpy(ey + i, &e1, sizeof e1);
        std::memcpy(ez + i, &e2, sizeof e2);
        std::memcpy(ew + i, &e3, sizeof e3);
        std::memcpy(n + i, &nn, sizeof nn);
    }
    if (!all_lanes<T>(in_range)) return 1;
    sqrt_chunk(n, bulk);
    for (std::size_t i = 0; i < bulk; i += step) {
        v4 e0, e1, e2, e3, len;
        std::memcpy(&e0, ex + i, sizeof e0);
        std::memcpy(&e1, ey + i, sizeof e1);
        std::memcpy(&e2, ez + i, sizeof e2);
        std::memcpy(&e3, ew + i, sizeof e3);
        std::memcpy(&len, n + i, sizeof len);
        const v4 q0 = e0 / len, q1 = e1 / len, q2 = e2 / len, q3 = e3 / len;
        if constexpr (soa) {
            std::memcpy(out.x + i, &q0, sizeof q0), std::memcpy(out.y + i, &q1, sizeof q1);
            std::memcpy(out.z + i, &q2, sizeof q2), std::memcpy(out.w + i, &q3, sizeof q3);
        } else {
            store_groups(out + i, q0, q1, q2, q3);
        }
    }
    return 0;
}

// normalize's array-of-structs kernel in nlerp_block's lanes: the quaternions by load_groups,
// length_squared's sum (x x + y y + z z + w w, left to right) and its range check, the square
// roots (sqrt_chunk), then the quaternions loaded and transposed again (from L1) and divided:
// normalize()'s expressions, so its bits. Reloading measured as fast as keeping the transposed
// components on the stack, and a little faster at 1 Ki in all four bench builds. The compilers'
// own loops had de-interleaved the components with cross-lane permutes (g++ -O3 -march=native,
// double: 79 vpermt2pd a pass). The structure-of-arrays form keeps its plain loops
// (normalize_soa_kernel): through these lanes it was slower (g++ native float 0.45 -> 0.50 ns).
template <class T>
HAMILTON_DETAIL_INLINE unsigned normalize_block(const quat<T>* a, quat<T>* out, std::size_t bulk) noexcept {
    using L = lanes<T, soa_vector_bytes>;
    using v4 = typename L::v4;
    using u4 = typename L::u4;
    constexpr std::size_t step = L::count;
    alignas(64) T n[anim_chunk];
    u4 in_range = ~u4{};  // all ones
    for (std::size_t i = 0; i < bulk; i += step) {
        v4 x, y, z, w;
        load_groups(a + i, x, y, z, w);
        const v4 nn = x * x + y * y + z * z + w * w;  // length_squared: dot(q, q)'s order
        in_range &= lanes_in_range<T>(nn);
        std::memcpy(n + i, &nn, sizeof nn);
    }
    if (!all_lanes<T>(in_range)) return 1;
    sqrt_chunk(n, bulk);
    for (std::size_t i = 0; i < bulk; i += step) {
        v4 x, y, z, w, len;
        load_groups(a + i, x, y, z, w);
        std::memcpy(&len, n + i, sizeof len);
        store_groups(out + i, x / len, y / len, z / len, w / len);
    }
    return 0;
}
#endif

// m (a multiple of 4) array-of-structs quaternions to four component arrays, and back: four at a
// time through the 4x4 transpose where the quaternion is one 16-byte vector (float), which costs
// clang -O2 a third of what a component at a time does (1.7 ns an element for slerp's copies).
template <class T>
HAMILTON_DETAIL_INLINE void split_quats(const quat<T>* q, std::size_t m, T* x, T* y, T* z, T* w) noexcept {
#if HAMILTON_DETAIL_NLERP_LANES
    if constexpr (sizeof(quat<T>) == 16) {
        using v4 = typename lanes<T, 16>::v4;
        for (std::size_t j = 0; j < m; j += 4) {
            v4 r0, r1, r2, r3, c0, c1, c2, c3;
            std::memcpy(&r0, &q[j], sizeof r0), std::memcpy(&r1, &q[j + 1], sizeof r1);
            std::memcpy(&r2, &q[j + 2], sizeof r2), std::memcpy(&r3, &q[j + 3], sizeof r3);
            HAMILTON_DETAIL_TRANSPOSE4(r0, r1, r2, r3, c0, c1, c2, c3);
            std::memcpy(x + j, &c0, sizeof c0), std::memcpy(y + j, &c1, sizeof c1);
            std::memcpy(z + j, &c2, sizeof c2), std::memcpy(w + j, &c3, sizeof c3);
        }
        return;
    }
#endif
    for (std::size_t j = 0; j < m; ++j) x[j] = q[j].x, y[j] = q[j].y, z[j] = q[j].z, w[j] = q[j].w;
}
template <class T>
HAMILTON_DETAIL_INLINE void join_quats(const T* x, const T* y, const T* z, const T* w, std::size_t m, quat<T>* q) noexcept {
#if HAMILTON_DETAIL_NLERP_LANES
    if constexpr (sizeof(quat<T>) == 16) {
        using v4 = typename lanes<T, 16>::v4;
        for (std::size_t j = 0; j < m; j += 4) {
            v4 c0, c1, c2, c3, r0, r1, r2, r3;
            std::memcpy(&c0, x + j, sizeof c0), std::memcpy(&c1, y + j, sizeof c1);
            std::memcpy(&c2, z + j, sizeof c2), std::memcpy(&c3, w + j, sizeof c3);
            HAMILTON_DETAIL_TRANSPOSE4(c0, c1, c2, c3, r0, r1, r2, r3);
            std::memcpy(static_cast<void*>(&q[j]), &r0, sizeof r0), std::memcpy(static_cast<void*>(&q[j + 1]), &r1, sizeof r1);
            std::memcpy(static_cast<void*>(&q[j + 2]), &r2, sizeof r2), std::memcpy(static_cast<void*>(&q[j + 3]), &r3, sizeof r3);
        }
        return;
    }
#endif
    for (std::size_t j = 0; j < m; ++j) q[j] = quat<T>{x[j], y[j], z[j], w[j]};
}

#if HAMILTON_DETAIL_NLERP_LANES
// operator*'s statements on x, y, z, w vectors of T (the same bits, and the same contraction as the
// single product's; pairwise where product_pairwise<T>), for both compose kernels.
template <class T, class V>
HAMILTON_DETAIL_INLINE void product_terms(const V& px, const V& py, const V& pz, const V& pw, const V& qx, const V& qy,
                                          const V& qz, const V& qw, V& rx, V& ry, V& rz, V& rw) noexcept {
    if constexpr (product_pairwise<T>) {
        rw = (pw * qw - px * qx) + (py * -qy - pz * qz);
        rx = (pw * qx + px * qw) + (py * qz - pz * qy);
        ry = (pw * qy + py * qw) + (pz * qx - px * qz);
        rz = (pw * qz + pz * qw) + (px * qy - py * qx);
    } else {
        rw = pw * qw - px * qx - py * qy - pz * qz;
        rx = pw * qx + px * qw + py * qz - pz * qy;
        ry = pw * qy + py * qw + pz * qx - px * qz;
        rz = pw * qz + pz * qw + px * qy - py * qx;
    }
}
#endif

// compose's kernel for float on x86 in the widest vectors: four vectors of quaternions transposed
// in groups of four lanes (load_groups: 8 in-lane shuffles), operator*'s expressions on the
// x, y, z, w vectors (the same bits, and the same contraction as the single product's statements),
// and transposed back. The compilers' own loops multiply one quaternion per 16-byte lane with
// permutes and blends (g++ -O3 native 0.70, this 0.25 ns a product in a harness).
#if HAMILTON_DETAIL_NLERP_LANES && defined(__x86_64__)
template <class T>
inline constexpr bool compose_lanes = fp_format<T> == 1;
template <class T>
HAMILTON_DETAIL_INLINE void compose_block(const quat<T>* a, const quat<T>* b, quat<T>* out, std::size_t bulk) noexcept {
    using v4 = typename lanes<T, soa_vector_bytes>::v4;
    constexpr std::size_t step = lanes<T, soa_vector_bytes>::count;  // quaternions a pass: four vectors
    for (std::size_t i = 0; i < bulk; i += step) {
        v4 px, py, pz, pw, qx, qy, qz, qw;
        load_groups(a + i, px, py, pz, pw);
        load_groups(b + i, qx, qy, qz, qw);
        v4 rx, ry, rz, rw;
        product_terms<T>(px, py, pz, pw, qx, qy, qz, qw, rx, ry, rz, rw);
        store_groups(out + i, rx, ry, rz, rw);
    }
}
#else
template <class T>
inline constexpr bool compose_lanes = false;
template <class T>
void compose_block(const quat<T>*, const quat<T>*, quat<T>*, std::size_t) noexcept {}
#endif

template <quat_op Op, std::size_t TS, class T>
HAMILTON_DETAIL_ANIM_VECTORIZE HAMILTON_DETAIL_ANIM_NOINLINE unsigned quat_kernel(
    const quat<T>* HAMILTON_DETAIL_ANIM_RESTRICT a, const quat<T>* HAMILTON_DETAIL_ANIM_RESTRICT b,
    const T* HAMILTON_DETAIL_ANIM_RESTRICT t, quat<T>* HAMILTON_DETAIL_ANIM_RESTRICT out, std::size_t m) noexcept {
    const std::size_t bulk = m & ~std::size_t(15);
    unsigned bad = 0;
    if constexpr (Op == quat_op::compose && compose_lanes<T>) {
        compose_block(a, b, out, bulk);
    } else if constexpr (Op == quat_op::compose) {
#if defined(__GNUC__) && !defined(__clang__)
        // Whole quaternions: g++ then multiplies each in its lanes with in-lane permutes (its -O3
        // code for a plain loop), 0.66 against 0.74 ns with AVX-512; clang needs the components.
        for (std::size_t i = 0; i < bulk; ++i) out[i] = a[i] * b[i];
#else
        for (std::size_t i = 0; i < bulk; ++i) store(out, i, load(a, i) * load(b, i));
#endif
    } else if constexpr (Op == quat_op::normalize && nlerp_lanes<T>) {
        bad = normalize_block(a, out, bulk);
    } else if constexpr (Op == quat_op::normalize) {
        T n[anim_chunk];
        T f[anim_chunk];
        for (std::size_t i = 0; i < bulk; ++i) {
            n[i] = length_squared(load(a, i));
            f[i] = out_of_range_flag(n[i]);
        }
        bad = any_flag(f, bulk);
        divide_by_sqrt(a, n, out, m);
    } else if constexpr (nlerp_lanes<T>) {
        bad = nlerp_block(a, b, t, out, bulk, TS);
    } else {
        // nlerp()'s arithmetic, element by element (nlerp_shortest: the caller has checked that the
        // inputs are unit, so not again per element): its packed form ran double without AVX at
        // 4.5 ns an element against 7.1 for the blends and lengths in arrays, then divided (Zen 5,
        // 1 Ki, g++ -O2).
        for (std::size_t i = 0; i < bulk; ++i) store(out, i, nlerp_shortest(load(a, i), load(b, i), t[i * TS]));
    }
    return bad;
}

template <quat_op Op, class T>
quat<T> quat_cold(const quat<T>& a, const quat<T>& b, T t) noexcept {
    if constexpr (Op == quat_op::compose) {
        (void)t;
        return a * b;
    } else if constexpr (Op == quat_op::normalize) {
        (void)b, (void)t;
        return normalize(a);
    } else {
        return nlerp(a, b, t);
    }
}

// The arrays of one call: AoS (a, b, out pointers) or SoA (quat_arrays views), b unused for normalize.
template <class T>
struct aos_arrays {
    const quat<T>* a;
    const quat<T>* b;
    quat<T>* out;
};
template <class T>
struct soa_arrays {
    quat_arrays<const T> a, b;
    quat_arrays<T> out;
};

template <class T>
void gather(const quat_arrays<const T>& v, std::size_t i, std::size_t m, quat<T>* dst) noexcept {
    for (std::size_t j = 0; j < m; ++j) dst[j] = {v.x[i + j], v.y[i + j], v.z[i + j], v.w[i + j]};
}
template <class T>
void scatter(const quat<T>* src, std::size_t m, const quat_arrays<T>& v, std::size_t i) noexcept {
    for (std::size_t j = 0; j < m; ++j) {
        v.x[i + j] = src[j].x;
        v.y[i + j] = src[j].y;
        v.z[i + j] = src[j].z;
        v.w[i + j] = src[j].w;
    }
}

// normalize() of the structure-of-arrays form without leaving it: unit-stride loops on the four
// arrays (gathering a chunk into quaternions and scattering it back cost more than the arithmetic).
// The same expressions as quat_kernel's normalize.
template <class T>
HAMILTON_DETAIL_ANIM_VECTORIZE HAMILTON_DETAIL_ANIM_NOINLINE unsigned normalize_soa_kernel(
    const T* HAMILTON_DETAIL_ANIM_RESTRICT x, const T* HAMILTON_DETAIL_ANIM_RESTRICT y,
    const T* HAMILTON_DETAIL_ANIM_RESTRICT z, const T* HAMILTON_DETAIL_ANIM_RESTRICT w,
    T* HAMILTON_DETAIL_ANIM_RESTRICT ox, T* HAMILTON_DETAIL_ANIM_RESTRICT oy, T* HAMILTON_DETAIL_ANIM_RESTRICT oz,
    T* HAMILTON_DETAIL_ANIM_RESTRICT ow, std::size_t m) noexcept {
    const std::size_t bulk = m & ~std::size_t(15);
    alignas(64) T n[anim_chunk];
    alignas(64) T f[anim_chunk];
    for (std::size_t i = 0; i < bulk; ++i) {
        n[i] = length_squared(quat<T>{x[i], y[i], z[i], w[i]});
        f[i] = out_of_range_flag(n[i]);
    }
    sqrt_chunk(n, bulk);
    for (std::size_t i = 0; i < bulk; ++i) {
        const T len = n[i];
        ox[i] = x[i] / len, oy[i] = y[i] / len, oz[i] = z[i] / len, ow[i] = w[i] / len;
    }
    return any_flag(f, bulk);
}

template <class T>
void normalize_soa(const quat_arrays<const T>& in, const quat_arrays<T>& out, std::size_t n) noexcept {
    const bool in_place = out.x == in.x;  // otherwise disjoint (batch.hpp's precondition)
    alignas(64) T cx[anim_chunk], cy[anim_chunk], cz[anim_chunk], cw[anim_chunk];
    for (std::size_t i = 0; i < n; i += anim_chunk) {
        const std::size_t m = n - i < anim_chunk ? n - i : anim_chunk;
        const T *x = in.x + i, *y = in.y + i, *z = in.z + i, *w = in.w + i;
        if (in_place) {  // the kernel's pointers must not alias: read a copy of the chunk
            std::memcpy(cx, x, m * sizeof(T)), std::memcpy(cy, y, m * sizeof(T));
            std::memcpy(cz, z, m * sizeof(T)), std::memcpy(cw, w, m * sizeof(T));
            x = cx, y = cy, z = cz, w = cw;
        }
        std::size_t done = 0;
        if (normalize_soa_kernel(x, y, z, w, out.x + i, out.y + i, out.z + i, out.w + i, m) == 0)
            done = m & ~std::size_t(15);
        for (std::size_t j = done; j < m; ++j) {
            const quat<T> r = normalize(quat<T>{x[j], y[j], z[j], w[j]});
            out.x[i + j] = r.x, out.y[i + j] = r.y, out.z[i + j] = r.z, out.w[i + j] = r.w;
        }
    }
}

// Elements [0, n) of one quaternion operation, chunk by chunk (the tail and any flagged chunk by the
// single-element function). t: the weights (TS = 1) or the one weight (TS = 0).
// nlerp's structure-of-arrays form where nlerp_block runs: on the arrays themselves, no gather.
template <std::size_t TS, class T>
HAMILTON_DETAIL_ANIM_NOINLINE unsigned nlerp_soa_kernel(const soa_arrays<T>& arr, const T* t, std::size_t i,
                                                        std::size_t bulk) noexcept {
    const auto at = [i](auto v) { return decltype(v){v.x + i, v.y + i, v.z + i, v.w + i}; };
    return nlerp_block(at(arr.a), at(arr.b), t + i * TS, at(arr.out), bulk, TS);
}
template <std::size_t TS, class T>
void run_nlerp_soa(const soa_arrays<T>& arr, const T* t, std::size_t n) noexcept {
    for (std::size_t i = 0; i < n; i += anim_chunk) {
        const std::size_t m = n - i < anim_chunk ? n - i : anim_chunk;
        std::size_t done = 0;
        if (nlerp_soa_kernel<TS>(arr, t, i, m & ~std::size_t(15)) == 0) done = m & ~std::size_t(15);
        for (std::size_t j = i + done; j < i + m; ++j) {
            const quat<T> q = nlerp(quat<T>{arr.a.x[j], arr.a.y[j], arr.a.z[j], arr.a.w[j]},
                                    quat<T>{arr.b.x[j], arr.b.y[j], arr.b.z[j], arr.b.w[j]}, t[j * TS]);
            arr.out.x[j] = q.x, arr.out.y[j] = q.y, arr.out.z[j] = q.z, arr.out.w[j] = q.w;
        }
    }
}

// compose's structure-of-arrays form on the arrays themselves: operator*'s expressions on vectors
// of the widest width loaded straight from the eight arrays (the same bits and contraction as the
// single product), every load of a pass before its stores, so in place works. Gathering chunks into
// quaternions and scattering them back, as before, made it slower than the array-of-structs form
// and than GLM's loop (g++ -O2 float, 1 Ki: 2.99 ns a product against 1.17 for AoS). The rest, and
// every element without GNU vectors, one product at a time (its inputs read before its outputs).
#if HAMILTON_DETAIL_NLERP_LANES
template <class T>
HAMILTON_DETAIL_ANIM_NOINLINE std::size_t compose_soa_block(const soa_arrays<T>& arr, std::size_t n) noexcept {
    using v4 = typename lanes<T, soa_vector_bytes>::v4;
    constexpr std::size_t step = lanes<T, soa_vector_bytes>::count;
    const T *ax = arr.a.x, *ay = arr.a.y, *az = arr.a.z, *aw = arr.a.w;  // locals: the stores below are
    const T *bx = arr.b.x, *by = arr.b.y, *bz = arr.b.z, *bw = arr.b.w;  // memcpy, which may alias arr
    T *ox = arr.out.x, *oy = arr.out.y, *oz = arr.out.z, *ow = arr.out.w;
    const std::size_t bulk = n - n % step;
    for (std::size_t i = 0; i < bulk; i += step) {
        v4 px, py, pz, pw, qx, qy, qz, qw;
        std::memcpy(&px, ax + i, sizeof px), std::memcpy(&py, ay + i, sizeof py);
        std::memcpy(&pz, az + i, sizeof pz), std::memcpy(&pw, aw + i, sizeof pw);
        std::memcpy(&qx, bx + i, sizeof qx), std::memcpy(&qy, by + i, sizeof qy);
        std::memcpy(&qz, bz + i, sizeof qz), std::memcpy(&qw, bw + i, sizeof qw);
        // Pinned (as the pairs SoA kernel's): g++ otherwise folds each load into the four FMAs that use
        // it, and those 16 loads of 64 bytes took it from 0.24 to 0.57 ns a product with AVX-512.
        HAMILTON_DETAIL_PIN(px); HAMILTON_DETAIL_PIN(py); HAMILTON_DETAIL_PIN(pz); HAMILTON_DETAIL_PIN(pw);
        HAMILTON_DETAIL_PIN(qx); HAMILTON_DETAIL_PIN(qy); HAMILTON_DETAIL_PIN(qz); HAMILTON_DETAIL_PIN(qw);
        v4 rx, ry, rz, rw;
        product_terms<T>(px, py, pz, pw, qx, qy, qz, qw, rx, ry, rz, rw);
        std::memcpy(ox + i, &rx, sizeof rx), std::memcpy(oy + i, &ry, sizeof ry);
        std::memcpy(oz + i, &rz, sizeof rz), std::memcpy(ow + i, &rw, sizeof rw);
    }
    return bulk;
}
#endif
template <class T>
void compose_soa_run(const soa_arrays<T>& arr, std::size_t n) noexcept {
    std::size_t i = 0;
#if HAMILTON_DETAIL_NLERP_LANES
    if constexpr (fp_format<T> == 1 || fp_format<T> == 2) i = compose_soa_block(arr, n);
#endif
    for (; i < n; ++i) {
        const quat<T> r = quat<T>{arr.a.x[i], arr.a.y[i], arr.a.z[i], arr.a.w[i]} *
                          quat<T>{arr.b.x[i], arr.b.y[i], arr.b.z[i], arr.b.w[i]};
        arr.out.x[i] = r.x, arr.out.y[i] = r.y, arr.out.z[i] = r.z, arr.out.w[i] = r.w;
    }
}
// Streamed: chunk by chunk into the stack, then out with stream_chunk.
template <class T>
void compose_soa(const soa_arrays<T>& arr, std::size_t n) noexcept {
    if (!anim_stream(n, 4 * sizeof(T))) return compose_soa_run(arr, n);
    alignas(64) T c[4][anim_chunk];
    const auto at = [](auto v, std::size_t i) { return decltype(v){v.x + i, v.y + i, v.z + i, v.w + i}; };
    for (std::size_t i = 0; i < n; i += anim_chunk) {
        const std::size_t m = n - i < anim_chunk ? n - i : anim_chunk;
        compose_soa_run(soa_arrays<T>{at(arr.a, i), at(arr.b, i), quat_arrays<T>{c[0], c[1], c[2], c[3]}}, m);
        stream_chunk(arr.out.x + i, c[0], m * sizeof(T)), stream_chunk(arr.out.y + i, c[1], m * sizeof(T));
        stream_chunk(arr.out.z + i, c[2], m * sizeof(T)), stream_chunk(arr.out.w + i, c[3], m * sizeof(T));
    }
    stream_fence_anim();
}

template <quat_op Op, std::size_t TS, class T, class Arrays>
void run_quat_op(const Arrays& arr, const T* t, std::size_t n) noexcept {
    constexpr bool soa = std::is_same_v<Arrays, soa_arrays<T>>;
    if constexpr (soa && Op == quat_op::nlerp && nlerp_soa_lanes<T>) return run_nlerp_soa<TS>(arr, t, n);
    if constexpr (soa && Op == quat_op::compose) return compose_soa(arr, n);
    constexpr bool binary = Op != quat_op::normalize;
    if constexpr (soa && Op == quat_op::normalize) {
        (void)t;
        return normalize_soa<T>(arr.a, arr.out, n);
    }
    bool alias_a = true, alias_b = true, stream = false;
    if constexpr (!soa) {
        // Streamed (compose only, see stream_chunk), each chunk goes to the stack first, so in
        // place needs no copy of the inputs.
        stream = Op == quat_op::compose && anim_stream(n, sizeof(quat<T>));
        alias_a = !stream && arr.out == arr.a;
        alias_b = !stream && binary && arr.out == arr.b;
    }
    if constexpr (!soa && Op == quat_op::compose) {
        if (!alias_a && !alias_b && !stream) {  // no chunk copies and no local arrays: one call for all of it
            const std::size_t bulk = n & ~std::size_t(15);
            quat_kernel<Op, TS>(arr.a, arr.b, t, arr.out, bulk);
            for (std::size_t j = bulk; j < n; ++j) arr.out[j] = arr.a[j] * arr.b[j];
            return;
        }
    }
    quat<T> ca[anim_chunk], cb[anim_chunk], co[anim_chunk];
    for (std::size_t i = 0; i < n; i += anim_chunk) {
        const std::size_t m = n - i < anim_chunk ? n - i : anim_chunk;
        const quat<T>* pa;
        const quat<T>* pb = nullptr;
        quat<T>* po;
        if constexpr (soa) {
            gather(arr.a, i, m, ca);
            if constexpr (binary) gather(arr.b, i, m, cb);
            pa = ca;
            pb = cb;
            po = co;
        } else {
            pa = arr.a + i;
            if constexpr (binary) pb = arr.b + i;
            po = stream ? co : arr.out + i;
            if (alias_a) {
                std::memcpy(static_cast<void*>(ca), pa, m * sizeof(quat<T>));
                pa = ca;
            }
            if (alias_b) {
                std::memcpy(static_cast<void*>(cb), pb, m * sizeof(quat<T>));
                pb = cb;
            }
        }
        const T* pt = t + i * TS;
        std::size_t done = 0;
        if (quat_kernel<Op, TS>(pa, pb, pt, po, m) == 0) done = m & ~std::size_t(15);
        for (std::size_t j = done; j < m; ++j) po[j] = quat_cold<Op>(pa[j], binary ? pb[j] : pa[j], pt[j * TS]);
        if constexpr (soa) scatter(co, m, arr.out, i);
        else if (stream) stream_chunk(arr.out + i, co, m * sizeof(quat<T>));
    }
    if (stream) stream_fence_anim();
}

// A skinning palette entry: column j of to_mat3(q) times scale_j, translation t, in one of two
// layouts. The scale is none, uniform (one T) or per axis (a vec3).
enum class palette_scale { none, uniform, per_axis };
enum class palette_layout { mat4_columns, rows3x4 };

// Column c of m times s[c] (the entries spelled out: g++ -O2 does not unroll loops before vectorizing).
template <class T>
constexpr void scale_columns(mat3<T>& m, T s0, T s1, T s2) noexcept {
    T* d = m.data;
    d[0] = d[0] * s0, d[1] = d[1] * s0, d[2] = d[2] * s0;
    d[3] = d[3] * s1, d[4] = d[4] * s1, d[5] = d[5] * s1;
    d[6] = d[6] * s2, d[7] = d[7] * s2, d[8] = d[8] * s2;
}
template <palette_scale S, class T>
constexpr void scale_columns(mat3<T>& m, const T* uniform, const vec3<T>* axes, std::size_t i) noexcept {
    if constexpr (S == palette_scale::uniform) {
        scale_columns(m, uniform[i], uniform[i], uniform[i]);
    } else if constexpr (S == palette_scale::per_axis) {
        scale_columns(m, axes[i].x, axes[i].y, axes[i].z);
    } else {
        (void)m, (void)uniform, (void)axes, (void)i;
    }
}

template <palette_layout L, class T, class Out>
inline void write_palette(Out* out, std::size_t i, const mat3<T>& m, const vec3<T>& t) noexcept {
    if constexpr (L == palette_layout::mat4_columns) {
        T* d = out[i].data;
        d[0] = m.data[0], d[1] = m.data[1], d[2] = m.data[2], d[3] = T(0);
        d[4] = m.data[3], d[5] = m.data[4], d[6] = m.data[5], d[7] = T(0);
        d[8] = m.data[6], d[9] = m.data[7], d[10] = m.data[8], d[11] = T(0);
        d[12] = t.x, d[13] = t.y, d[14] = t.z, d[15] = T(1);
    } else {
        T* d = out + 12 * i;
        d[0] = m.data[0], d[1] = m.data[3], d[2] = m.data[6], d[3] = t.x;
        d[4] = m.data[1], d[5] = m.data[4], d[6] = m.data[7], d[7] = t.y;
        d[8] = m.data[2], d[9] = m.data[5], d[10] = m.data[8], d[11] = t.z;
    }
}

// The chunk of a palette kernel in the structure-of-arrays layout: e[k][i] is entry k of element i's
// 3x3 part (column-major, scaled), e[9 + c][i] its translation's component c.
template <class T>
struct palette_block {
    alignas(64) T e[12][anim_chunk];
};

// Element i of a block written out as write_palette does, one T at a time (the portable form).
template <palette_layout L, class T, class Out>
HAMILTON_DETAIL_INLINE void write_palette_plain(const palette_block<T>& b, Out* out, std::size_t m) noexcept {
    for (std::size_t i = 0; i < m; ++i) {
        mat3<T> r;
        for (std::size_t k = 0; k < 9; ++k) r.data[k] = b.e[k][i];
        write_palette<L>(out, i, r, vec3<T>{b.e[9][i], b.e[10][i], b.e[11][i]});
    }
}

#if defined(__SSE2__) || defined(_M_X64)
// palette_lanes' write-out as 4x4 (float) or 2x2 (double) transposes of the entries, so every store
// is a whole 16-byte row or column; Stream: non-temporal stores (out 16-byte aligned), for outputs
// far larger than the caches, where an ordinary store first reads the line it overwrites.
template <bool Stream>
inline void store_block(float* p, __m128 v) noexcept {
    if constexpr (Stream) _mm_stream_ps(p, v);
    else _mm_storeu_ps(p, v);
}
template <bool Stream>
inline void store_block(double* p, __m128d v) noexcept {
    if constexpr (Stream) _mm_stream_pd(p, v);
    else _mm_storeu_pd(p, v);
}
// Four vectors of four elements each into the four elements' 4-vectors: d + j * stride gets
// (a[j], b[j], c[j], e[j]).
template <bool Stream>
inline void transpose_store(__m128 a, __m128 b, __m128 c, __m128 e, float* d, std::size_t stride) noexcept {
    const __m128 t0 = _mm_unpacklo_ps(a, b), t1 = _mm_unpacklo_ps(c, e);
    const __m128 t2 = _mm_unpackhi_ps(a, b), t3 = _mm_unpackhi_ps(c, e);
    store_block<Stream>(d, _mm_movelh_ps(t0, t1));
    store_block<Stream>(d + stride, _mm_movehl_ps(t1, t0));
    store_block<Stream>(d + 2 * stride, _mm_movelh_ps(t2, t3));
    store_block<Stream>(d + 3 * stride, _mm_movehl_ps(t3, t2));
}
// Two elements: d + j * stride gets (a[j], b[j], c[j], e[j]) as two pairs.
template <bool Stream>
inline void transpose_store(__m128d a, __m128d b, __m128d c, __m128d e, double* d, std::size_t stride) noexcept {
    store_block<Stream>(d, _mm_unpacklo_pd(a, b));
    store_block<Stream>(d + 2, _mm_unpacklo_pd(c, e));
    store_block<Stream>(d + stride, _mm_unpackhi_pd(a, b));
    store_block<Stream>(d + stride + 2, _mm_unpackhi_pd(c, e));
}
#endif

// palette_lanes below runs on the lane operations of one of two sets: 1, float (4 lanes) and double
// (2 lanes) in 16-byte vectors, without AVX; 2, float (8 lanes) and double (4 lanes) in 32-byte
// vectors, with AVX, AVX-512 included (64-byte vectors not tried: each 16-byte piece of the output
// would be one more extract from them).
#if (defined(__SSE2__) || defined(_M_X64)) && !defined(__AVX__)
#define HAMILTON_DETAIL_PALETTE_LANES 1
inline __m128 lane_mul(__m128 a, __m128 b) noexcept { return _mm_mul_ps(a, b); }
inline __m128d lane_mul(__m128d a, __m128d b) noexcept { return _mm_mul_pd(a, b); }
inline __m128 lane_add(__m128 a, __m128 b) noexcept { return _mm_add_ps(a, b); }
inline __m128d lane_add(__m128d a, __m128d b) noexcept { return _mm_add_pd(a, b); }
inline __m128 lane_sub(__m128 a, __m128 b) noexcept { return _mm_sub_ps(a, b); }
inline __m128d lane_sub(__m128d a, __m128d b) noexcept { return _mm_sub_pd(a, b); }
// is_near_unit's two compares of d = n - 1, NaN failing both, ANDed into ok.
inline __m128 lane_near(__m128 ok, __m128 d, __m128 hi, __m128 lo) noexcept {
    return _mm_and_ps(ok, _mm_and_ps(_mm_cmple_ps(d, hi), _mm_cmpge_ps(d, lo)));
}
inline __m128d lane_near(__m128d ok, __m128d d, __m128d hi, __m128d lo) noexcept {
    return _mm_and_pd(ok, _mm_and_pd(_mm_cmple_pd(d, hi), _mm_cmpge_pd(d, lo)));
}
inline bool lane_all(__m128 ok) noexcept { return _mm_movemask_ps(ok) == 0xf; }
inline bool lane_all(__m128d ok) noexcept { return _mm_movemask_pd(ok) == 0x3; }
inline __m128 lane_true(const float*) noexcept { return _mm_castsi128_ps(_mm_set1_epi32(-1)); }
inline __m128d lane_true(const double*) noexcept { return _mm_castsi128_pd(_mm_set1_epi32(-1)); }
inline __m128 lane_loadu(const float* p) noexcept { return _mm_loadu_ps(p); }
inline __m128d lane_loadu(const double* p) noexcept { return _mm_loadu_pd(p); }
inline __m128 lane_set1(const float*, float v) noexcept { return _mm_set1_ps(v); }
inline __m128d lane_set1(const double*, double v) noexcept { return _mm_set1_pd(v); }

// The quaternions p[0..lanes) as their x, y, z, w lanes.
inline void load_quat_lanes(const float* p, __m128& x, __m128& y, __m128& z, __m128& w) noexcept {
    x = _mm_loadu_ps(p), y = _mm_loadu_ps(p + 4), z = _mm_loadu_ps(p + 8), w = _mm_loadu_ps(p + 12);
    _MM_TRANSPOSE4_PS(x, y, z, w);
}
inline void load_quat_lanes(const double* p, __m128d& x, __m128d& y, __m128d& z, __m128d& w) noexcept {
    const __m128d a = _mm_loadu_pd(p), b = _mm_loadu_pd(p + 2), c = _mm_loadu_pd(p + 4), e = _mm_loadu_pd(p + 6);
    x = _mm_unpacklo_pd(a, c), y = _mm_unpackhi_pd(a, c), z = _mm_unpacklo_pd(b, e), w = _mm_unpackhi_pd(b, e);
}
// The vec3 p[0..lanes), packed x y z x y z ...: 12 floats (x0 y0 z0 x1, y1 z1 x2 y2, z2 x3 y3 z3)
// or 6 doubles (x0 y0, z0 x1, y1 z1) in three loads. Two structs, not a template: g++ warns that
// a vector type as a template argument drops its attributes (-Wignored-attributes).
struct xyz_lanes_ps {
    __m128 a, b, c;
};
struct xyz_lanes_pd {
    __m128d a, b, c;
};
inline xyz_lanes_ps load_xyz(const float* p) noexcept {
    return {_mm_loadu_ps(p), _mm_loadu_ps(p + 4), _mm_loadu_ps(p + 8)};
}
inline xyz_lanes_pd load_xyz(const double* p) noexcept {
    return {_mm_loadu_pd(p), _mm_loadu_pd(p + 2), _mm_loadu_pd(p + 4)};
}
// Those vec3 as their x, y, z lanes.
inline void split_xyz(const xyz_lanes_ps& v, __m128& x, __m128& y, __m128& z) noexcept {
    const __m128 a = v.a, b = v.b, c = v.c;
    x = _mm_shuffle_ps(a, _mm_shuffle_ps(b, c, _MM_SHUFFLE(1, 1, 2, 2)), _MM_SHUFFLE(2, 0, 3, 0));
    y = _mm_shuffle_ps(_mm_shuffle_ps(a, b, _MM_SHUFFLE(0, 0, 1, 1)), _mm_shuffle_ps(b, c, _MM_SHUFFLE(2, 2, 3, 3)),
                       _MM_SHUFFLE(2, 0, 2, 0));
    z = _mm_shuffle_ps(_mm_shuffle_ps(a, b, _MM_SHUFFLE(1, 1, 2, 2)), _mm_shuffle_ps(c, c, _MM_SHUFFLE(3, 0, 3, 0)),
                       _MM_SHUFFLE(1, 0, 2, 0));
}
inline void split_xyz(const xyz_lanes_pd& v, __m128d& x, __m128d& y, __m128d& z) noexcept {
    x = _mm_shuffle_pd(v.a, v.b, 2), y = _mm_shuffle_pd(v.a, v.c, 1), z = _mm_shuffle_pd(v.b, v.c, 2);
}
// Those vec3 as column 3 of each lane's mat4, (t.x, t.y, t.z, 1), at o + 12 + 16 j.
template <bool Stream>
inline void store_translations(const xyz_lanes_ps& v, float* o) noexcept {
    const __m128 one = _mm_set1_ps(1.0f), a = v.a, b = v.b, c = v.c;
    store_block<Stream>(o + 12, _mm_shuffle_ps(a, _mm_shuffle_ps(a, one, _MM_SHUFFLE(0, 0, 2, 2)), _MM_SHUFFLE(2, 0, 1, 0)));
    store_block<Stream>(o + 28, _mm_shuffle_ps(_mm_shuffle_ps(a, b, _MM_SHUFFLE(0, 0, 3, 3)),
                                               _mm_shuffle_ps(b, one, _MM_SHUFFLE(0, 0, 1, 1)), _MM_SHUFFLE(2, 0, 2, 0)));
    store_block<Stream>(o + 44, _mm_shuffle_ps(b, _mm_shuffle_ps(c, one, _MM_SHUFFLE(0, 0, 0, 0)), _MM_SHUFFLE(2, 0, 3, 2)));
    store_block<Stream>(o + 60, _mm_shuffle_ps(c, _mm_shuffle_ps(c, one, _MM_SHUFFLE(0, 0, 3, 3)), _MM_SHUFFLE(2, 0, 2, 1)));
}
template <bool Stream>
inline void store_translations(const xyz_lanes_pd& v, double* o) noexcept {
    const __m128d one = _mm_set1_pd(1.0);
    store_block<Stream>(o + 12, v.a);                          // x0 y0
    store_block<Stream>(o + 14, _mm_move_sd(one, v.b));        // z0 1
    store_block<Stream>(o + 28, _mm_shuffle_pd(v.b, v.c, 1));  // x1 y1
    store_block<Stream>(o + 30, _mm_unpackhi_pd(v.c, one));    // z1 1
}

#elif defined(__AVX__)
#define HAMILTON_DETAIL_PALETTE_LANES 2
// The lane operations for float (8 lanes) and double (4 lanes).
inline __m256 lane_mul(__m256 a, __m256 b) noexcept { return _mm256_mul_ps(a, b); }
inline __m256d lane_mul(__m256d a, __m256d b) noexcept { return _mm256_mul_pd(a, b); }
inline __m256 lane_add(__m256 a, __m256 b) noexcept { return _mm256_add_ps(a, b); }
inline __m256d lane_add(__m256d a, __m256d b) noexcept { return _mm256_add_pd(a, b); }
inline __m256 lane_sub(__m256 a, __m256 b) noexcept { return _mm256_sub_ps(a, b); }
inline __m256d lane_sub(__m256d a, __m256d b) noexcept { return _mm256_sub_pd(a, b); }
// is_near_unit's two compares (ordered: NaN fails both), ANDed into ok.
inline __m256 lane_near(__m256 ok, __m256 d, __m256 hi, __m256 lo) noexcept {
    return _mm256_and_ps(ok, _mm256_and_ps(_mm256_cmp_ps(d, hi, _CMP_LE_OQ), _mm256_cmp_ps(d, lo, _CMP_GE_OQ)));
}
inline __m256d lane_near(__m256d ok, __m256d d, __m256d hi, __m256d lo) noexcept {
    return _mm256_and_pd(ok, _mm256_and_pd(_mm256_cmp_pd(d, hi, _CMP_LE_OQ), _mm256_cmp_pd(d, lo, _CMP_GE_OQ)));
}
inline bool lane_all(__m256 ok) noexcept { return _mm256_movemask_ps(ok) == 0xff; }
inline bool lane_all(__m256d ok) noexcept { return _mm256_movemask_pd(ok) == 0xf; }
inline __m256 lane_true(const float*) noexcept { return _mm256_castsi256_ps(_mm256_set1_epi32(-1)); }
inline __m256d lane_true(const double*) noexcept { return _mm256_castsi256_pd(_mm256_set1_epi32(-1)); }
inline __m256 lane_loadu(const float* p) noexcept { return _mm256_loadu_ps(p); }
inline __m256d lane_loadu(const double* p) noexcept { return _mm256_loadu_pd(p); }
inline __m256 lane_set1(const float*, float v) noexcept { return _mm256_set1_ps(v); }
inline __m256d lane_set1(const double*, double v) noexcept { return _mm256_set1_pd(v); }
// A whole 32-byte store, or streamed as two 16-byte halves: the output need only be 16-byte
// aligned to stream, as with SSE2 (a 16-byte aligned mat4<double> array is not always 32-byte aligned).
template <bool Stream>
inline void store_block(double* p, __m256d v) noexcept {
    if constexpr (Stream) {
        _mm_stream_pd(p, _mm256_castpd256_pd128(v));
        _mm_stream_pd(p + 2, _mm256_extractf128_pd(v, 1));
    } else {
        _mm256_storeu_pd(p, v);
    }
}
// Four elements: d + j * stride gets (a[j], b[j], c[j], e[j]) (unpacks in each 16-byte half,
// then the halves exchanged).
template <bool Stream>
inline void transpose_store(__m256d a, __m256d b, __m256d c, __m256d e, double* d, std::size_t stride) noexcept {
    const __m256d t0 = _mm256_unpacklo_pd(a, b), t1 = _mm256_unpackhi_pd(a, b);  // a0 b0 a2 b2, a1 b1 a3 b3
    const __m256d t2 = _mm256_unpacklo_pd(c, e), t3 = _mm256_unpackhi_pd(c, e);
    store_block<Stream>(d, _mm256_permute2f128_pd(t0, t2, 0x20));
    store_block<Stream>(d + stride, _mm256_permute2f128_pd(t1, t3, 0x20));
    store_block<Stream>(d + 2 * stride, _mm256_permute2f128_pd(t0, t2, 0x31));
    store_block<Stream>(d + 3 * stride, _mm256_permute2f128_pd(t1, t3, 0x31));
}
// The quaternions p[0..4) as their x, y, z, w lanes: 16-byte halves paired by loads (x0 y0 | x2 y2),
// (x1 y1 | x3 y3), and the same for z, w, then one unpack for each component.
inline __m256d load_pair(const double* lo, const double* hi) noexcept {
    return _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(lo)), _mm_loadu_pd(hi), 1);
}
inline void load_quat_lanes(const double* p, __m256d& x, __m256d& y, __m256d& z, __m256d& w) noexcept {
    const __m256d a = load_pair(p, p + 8), b = load_pair(p + 4, p + 12);
    const __m256d c = load_pair(p + 2, p + 10), e = load_pair(p + 6, p + 14);
    x = _mm256_unpacklo_pd(a, b), y = _mm256_unpackhi_pd(a, b), z = _mm256_unpacklo_pd(c, e), w = _mm256_unpackhi_pd(c, e);
}
// The vec3 p[0..4): a = (x0 y0 z0 x1), b = (y1 z1 x2 y2), c = (z2 x3 y3 z3), and the loads at p + 3
// and p + 6, (x1 y1 z1 x2) and (x2 y2 z2 x3), for the mat4 translation columns (unused ones are
// dropped by the compiler).
struct xyz_lanes_pd4 {
    __m256d a, b, c, a1, a2;
};
inline xyz_lanes_pd4 load_xyz(const double* p) noexcept {
    return {_mm256_loadu_pd(p), _mm256_loadu_pd(p + 4), _mm256_loadu_pd(p + 8), _mm256_loadu_pd(p + 3),
            _mm256_loadu_pd(p + 6)};
}
inline void split_xyz(const xyz_lanes_pd4& v, __m256d& x, __m256d& y, __m256d& z) noexcept {
    const __m256d u = _mm256_blend_pd(v.a, v.b, 0xc);            // x0 y0 | x2 y2
    const __m256d s = _mm256_permute2f128_pd(v.a, v.c, 0x21);    // z0 x1 | z2 x3
    const __m256d r = _mm256_blend_pd(v.b, v.c, 0xc);            // y1 z1 | y3 z3
    x = _mm256_shuffle_pd(u, s, 0xa), y = _mm256_shuffle_pd(u, r, 0x5), z = _mm256_shuffle_pd(s, r, 0xa);
}
// Column 3 of each lane's mat4, (t.x, t.y, t.z, 1), at o + 12 + 16 j.
template <bool Stream>
inline void store_translations(const xyz_lanes_pd4& v, double* o) noexcept {
    const __m256d one = _mm256_set1_pd(1.0);
    const __m256d last = _mm256_shuffle_pd(v.c, _mm256_permute2f128_pd(v.c, v.c, 0x01), 0x5);  // x3 y3 z3 z2
    store_block<Stream>(o + 12, _mm256_blend_pd(v.a, one, 0x8));
    store_block<Stream>(o + 28, _mm256_blend_pd(v.a1, one, 0x8));
    store_block<Stream>(o + 44, _mm256_blend_pd(v.a2, one, 0x8));
    store_block<Stream>(o + 60, _mm256_blend_pd(last, one, 0x8));
}
// float in 32-byte vectors: eight quaternions as two groups of four, one in each 16-byte half
// (lanes 0-3 elements 0-3, lanes 4-7 elements 4-7), so every transpose is SSE's 4 x 4 one in both
// halves at once, and each half is stored where its element goes.
// (p[0..4) | p[hi..hi + 4)).
inline __m256 load_pair(const float* lo, const float* hi) noexcept {
    return _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(lo)), _mm_loadu_ps(hi), 1);
}
template <bool Stream>
inline void store_halves(float* lo, float* hi, __m256 v) noexcept {
    store_block<Stream>(lo, _mm256_castps256_ps128(v));
    store_block<Stream>(hi, _mm256_extractf128_ps(v, 1));
}
// _MM_TRANSPOSE4_PS in each half.
inline void transpose_halves(__m256& a, __m256& b, __m256& c, __m256& e) noexcept {
    const __m256 t0 = _mm256_unpacklo_ps(a, b), t1 = _mm256_unpacklo_ps(c, e);
    const __m256 t2 = _mm256_unpackhi_ps(a, b), t3 = _mm256_unpackhi_ps(c, e);
    a = _mm256_shuffle_ps(t0, t1, _MM_SHUFFLE(1, 0, 1, 0)), b = _mm256_shuffle_ps(t0, t1, _MM_SHUFFLE(3, 2, 3, 2));
    c = _mm256_shuffle_ps(t2, t3, _MM_SHUFFLE(1, 0, 1, 0)), e = _mm256_shuffle_ps(t2, t3, _MM_SHUFFLE(3, 2, 3, 2));
}
// Eight elements: d + j * stride gets (a[j], b[j], c[j], e[j]).
template <bool Stream>
inline void transpose_store(__m256 a, __m256 b, __m256 c, __m256 e, float* d, std::size_t stride) noexcept {
    transpose_halves(a, b, c, e);
    store_halves<Stream>(d, d + 4 * stride, a);
    store_halves<Stream>(d + stride, d + 5 * stride, b);
    store_halves<Stream>(d + 2 * stride, d + 6 * stride, c);
    store_halves<Stream>(d + 3 * stride, d + 7 * stride, e);
}
inline void load_quat_lanes(const float* p, __m256& x, __m256& y, __m256& z, __m256& w) noexcept {
    x = load_pair(p, p + 16), y = load_pair(p + 4, p + 20), z = load_pair(p + 8, p + 24), w = load_pair(p + 12, p + 28);
    transpose_halves(x, y, z, w);
}
// The vec3 p[0..8) as SSE's three loads of four in each half: (p[0..4) | p[12..16)), and so on.
struct xyz_lanes_ps8 {
    __m256 a, b, c;
};
inline xyz_lanes_ps8 load_xyz(const float* p) noexcept {
    return {load_pair(p, p + 12), load_pair(p + 4, p + 16), load_pair(p + 8, p + 20)};
}
// SSE's shuffles in both halves.
inline void split_xyz(const xyz_lanes_ps8& v, __m256& x, __m256& y, __m256& z) noexcept {
    const __m256 a = v.a, b = v.b, c = v.c;
    x = _mm256_shuffle_ps(a, _mm256_shuffle_ps(b, c, _MM_SHUFFLE(1, 1, 2, 2)), _MM_SHUFFLE(2, 0, 3, 0));
    y = _mm256_shuffle_ps(_mm256_shuffle_ps(a, b, _MM_SHUFFLE(0, 0, 1, 1)), _mm256_shuffle_ps(b, c, _MM_SHUFFLE(2, 2, 3, 3)),
                          _MM_SHUFFLE(2, 0, 2, 0));
    z = _mm256_shuffle_ps(_mm256_shuffle_ps(a, b, _MM_SHUFFLE(1, 1, 2, 2)), _mm256_shuffle_ps(c, c, _MM_SHUFFLE(3, 0, 3, 0)),
                          _MM_SHUFFLE(1, 0, 2, 0));
}
template <bool Stream>
inline void store_translations(const xyz_lanes_ps8& v, float* o) noexcept {
    const __m256 one = _mm256_set1_ps(1.0f), a = v.a, b = v.b, c = v.c;
    store_halves<Stream>(o + 12, o + 76, _mm256_shuffle_ps(a, _mm256_shuffle_ps(a, one, _MM_SHUFFLE(0, 0, 2, 2)), _MM_SHUFFLE(2, 0, 1, 0)));
    store_halves<Stream>(o + 28, o + 92,
                         _mm256_shuffle_ps(_mm256_shuffle_ps(a, b, _MM_SHUFFLE(0, 0, 3, 3)),
                                           _mm256_shuffle_ps(b, one, _MM_SHUFFLE(0, 0, 1, 1)), _MM_SHUFFLE(2, 0, 2, 0)));
    store_halves<Stream>(o + 44, o + 108, _mm256_shuffle_ps(b, _mm256_shuffle_ps(c, one, _MM_SHUFFLE(0, 0, 0, 0)), _MM_SHUFFLE(2, 0, 3, 2)));
    store_halves<Stream>(o + 60, o + 124, _mm256_shuffle_ps(c, _mm256_shuffle_ps(c, one, _MM_SHUFFLE(0, 0, 3, 3)), _MM_SHUFFLE(2, 0, 2, 1)));
}
#else
#define HAMILTON_DETAIL_PALETTE_LANES 0
#endif

#if HAMILTON_DETAIL_PALETTE_LANES
// The palette in vectors, in one pass: 4 (float) or 2 (double) quaternions in 16-byte vectors, 8 or
// 4 in 32-byte ones, split into x, y, z, w lanes, to_mat3's fast path on them
// (scaled_rotation_matrix's operations in its order, so the same bits), and the entries transposed
// straight into the output. The three-pass form below spent more on its passes' loads and stores
// than on the arithmetic (Zen 5, 1 Ki mat4: float 2.60 against 2.04 ns with g++ -O2, 1.39 against
// 1.25 with g++ -O3 -march=native; double 2.84 against 1.76 with g++ native), and double element by
// element left the vector units half idle (mat4: 3.98 ns with g++ -O2 against GLM's 3.18).
// Returns the cold-path flags as palette_kernel does.
template <palette_scale S, palette_layout L, bool Stream, class T>
HAMILTON_DETAIL_ANIM_NOINLINE inline unsigned palette_lanes(const quat<T>* q, const vec3<T>* t, const T* uniform,
                                                            const vec3<T>* axes, T* out, std::size_t m) noexcept {
    static_assert(sizeof(quat<T>) == 4 * sizeof(T) && sizeof(vec3<T>) == 3 * sizeof(T), "packed x, y, z(, w)");
    const T* qf = &q->x;
    const T* tf = &t->x;
    const auto one = lane_set1(qf, T(1)), two = lane_set1(qf, T(2)), zero = lane_set1(qf, T(0));
    const auto hi = lane_set1(qf, near_unit<T>), lo = lane_set1(qf, -near_unit<T>);
    auto ok = lane_true(qf);
    constexpr std::size_t w = sizeof(ok) / sizeof(T);  // elements per vector
    for (std::size_t i = 0; i < m; i += w) {
        decltype(ok) x, y, z, qw;
        load_quat_lanes(qf + 4 * i, x, y, z, qw);
        const auto xx = lane_mul(x, x), yy = lane_mul(y, y), zz = lane_mul(z, z);
        const auto n = lane_add(lane_add(xx, yy), lane_add(zz, lane_mul(qw, qw)));  // rotation_norm
        ok = lane_near(ok, lane_sub(n, one), hi, lo);
        const auto s = lane_mul(two, lane_sub(two, n));  // near_unit_two_over
        const auto xy = lane_mul(x, y), xz = lane_mul(x, z), yz = lane_mul(y, z);
        const auto wx = lane_mul(qw, x), wy = lane_mul(qw, y), wz = lane_mul(qw, z);
        auto e0 = lane_sub(one, lane_mul(s, lane_add(yy, zz))), e1 = lane_mul(s, lane_add(xy, wz)),
             e2 = lane_mul(s, lane_sub(xz, wy));
        auto e3 = lane_mul(s, lane_sub(xy, wz)), e4 = lane_sub(one, lane_mul(s, lane_add(xx, zz))),
             e5 = lane_mul(s, lane_add(yz, wx));
        auto e6 = lane_mul(s, lane_add(xz, wy)), e7 = lane_mul(s, lane_sub(yz, wx)),
             e8 = lane_sub(one, lane_mul(s, lane_add(xx, yy)));
        if constexpr (S != palette_scale::none) {  // scale_columns: entry * scale
            decltype(ok) s0, s1, s2;
            if constexpr (S == palette_scale::uniform) s0 = s1 = s2 = lane_loadu(uniform + i);
            else split_xyz(load_xyz(&axes->x + 3 * i), s0, s1, s2);
            e0 = lane_mul(e0, s0), e1 = lane_mul(e1, s0), e2 = lane_mul(e2, s0);
            e3 = lane_mul(e3, s1), e4 = lane_mul(e4, s1), e5 = lane_mul(e5, s1);
            e6 = lane_mul(e6, s2), e7 = lane_mul(e7, s2), e8 = lane_mul(e8, s2);
        }
        const auto tl = load_xyz(tf + 3 * i);
        if constexpr (L == palette_layout::mat4_columns) {
            T* o = out + 16 * i;
            transpose_store<Stream>(e0, e1, e2, zero, o, 16);
            transpose_store<Stream>(e3, e4, e5, zero, o + 4, 16);
            transpose_store<Stream>(e6, e7, e8, zero, o + 8, 16);
            store_translations<Stream>(tl, o);
        } else {
            decltype(ok) tx, ty, tz;
            split_xyz(tl, tx, ty, tz);
            T* o = out + 12 * i;
            transpose_store<Stream>(e0, e3, e6, tx, o, 12);
            transpose_store<Stream>(e1, e4, e7, ty, o + 4, 12);
            transpose_store<Stream>(e2, e5, e8, tz, o + 8, 12);
        }
    }
    return static_cast<unsigned>(!lane_all(ok));
}
#endif

// Out is mat4<T> (mat4_columns) or T (rows3x4, 12 per entry). Returns the cold-path flags. Float
// and double on x86 take palette_lanes; the rest (long double, targets without SSE2) three
// passes over the chunk: the inputs split into component arrays, to_mat3's fast path on those (a
// unit-stride loop every compiler vectorizes), and the write-out. One loop doing all three makes
// the compilers gather and scatter 16 strided streams (clang -O3 -march=native: 64 vscatterqps a
// chunk, 5x slower than this).
template <palette_scale S, palette_layout L, bool Stream, class T, class Out>
HAMILTON_DETAIL_ANIM_VECTORIZE HAMILTON_DETAIL_ANIM_NOINLINE unsigned palette_kernel(
    const quat<T>* HAMILTON_DETAIL_ANIM_RESTRICT q, const vec3<T>* HAMILTON_DETAIL_ANIM_RESTRICT t,
    const T* HAMILTON_DETAIL_ANIM_RESTRICT uniform, const vec3<T>* HAMILTON_DETAIL_ANIM_RESTRICT axes,
    Out* HAMILTON_DETAIL_ANIM_RESTRICT out, std::size_t m) noexcept {
    const std::size_t bulk = m & ~std::size_t(15);
#if HAMILTON_DETAIL_PALETTE_LANES
    if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) {
        T* d;
        if constexpr (L == palette_layout::mat4_columns) d = out->data;
        else d = out;
        return palette_lanes<S, L, Stream>(q, t, uniform, axes, d, bulk);
    }
#endif
#if !HAMILTON_DETAIL_PALETTE_LANES
    // double without palette_lanes (no SSE2 intrinsics): the three passes cost more than the
    // arithmetic they let the compiler vectorize in 16-byte vectors (measured, g++ -O2: 5.1 ns
    // against 4.1 ns a matrix); one pass, element by element.
    if constexpr (std::is_same_v<T, double>) {
        unsigned bad = 0;
        for (std::size_t i = 0; i < bulk; ++i) {
            const quat<T> e = load(q, i);
            const T n = rotation_norm(e);
            bad |= static_cast<unsigned>(!is_near_unit(n));
            mat3<T> r = scaled_rotation_matrix(e, near_unit_two_over(n));
            scale_columns<S>(r, uniform, axes, i);
            write_palette<L>(out, i, r, vec3<T>{t[i].x, t[i].y, t[i].z});
        }
        return bad;
    }
#endif
    alignas(64) T qx[anim_chunk], qy[anim_chunk], qz[anim_chunk], qw[anim_chunk];
    palette_block<T> b;
    for (std::size_t i = 0; i < bulk; ++i) qx[i] = q[i].x, qy[i] = q[i].y, qz[i] = q[i].z, qw[i] = q[i].w;
    for (std::size_t i = 0; i < bulk; ++i) b.e[9][i] = t[i].x, b.e[10][i] = t[i].y, b.e[11][i] = t[i].z;
    // The per-axis scales split the same way (a loop of strided loads of its own, so that the
    // arithmetic below stays unit-stride); they go through the rotation's entries' arrays first.
    alignas(64) T sx[anim_chunk], sy[anim_chunk], sz[anim_chunk];
    if constexpr (S == palette_scale::per_axis)
        for (std::size_t i = 0; i < bulk; ++i) sx[i] = axes[i].x, sy[i] = axes[i].y, sz[i] = axes[i].z;
    alignas(64) T f[anim_chunk];
    for (std::size_t i = 0; i < bulk; ++i) {
        const quat<T> e{qx[i], qy[i], qz[i], qw[i]};
        const T n = rotation_norm(e);  // to_mat3's fast path
        f[i] = not_near_unit_flag(n);
        mat3<T> r = scaled_rotation_matrix(e, near_unit_two_over(n));
        if constexpr (S == palette_scale::uniform) scale_columns(r, uniform[i], uniform[i], uniform[i]);
        if constexpr (S == palette_scale::per_axis) scale_columns(r, sx[i], sy[i], sz[i]);
        // Spelled out: g++ -O2 does not unroll a loop over k before vectorizing the loop over i.
        b.e[0][i] = r.data[0], b.e[1][i] = r.data[1], b.e[2][i] = r.data[2];
        b.e[3][i] = r.data[3], b.e[4][i] = r.data[4], b.e[5][i] = r.data[5];
        b.e[6][i] = r.data[6], b.e[7][i] = r.data[7], b.e[8][i] = r.data[8];
    }
    write_palette_plain<L>(b, out, bulk);
    return any_flag(f, bulk);
}

template <palette_scale S, palette_layout L, class T, class Out>
void palette(const quat<T>* q, const vec3<T>* t, const T* uniform, const vec3<T>* axes, Out* out,
             std::size_t n) noexcept {
    bool stream = false;
#if defined(__SSE2__) || defined(_M_X64)
    constexpr std::size_t out_size = L == palette_layout::mat4_columns ? sizeof(Out) : 12 * sizeof(T);
    stream = (std::is_same_v<T, float> || std::is_same_v<T, double>) && n * out_size > stream_bytes &&
             reinterpret_cast<std::uintptr_t>(static_cast<const void*>(out)) % 16 == 0;
#endif
    for (std::size_t i = 0; i < n; i += anim_chunk) {
        const std::size_t m = n - i < anim_chunk ? n - i : anim_chunk;
        const T* u = S == palette_scale::uniform ? uniform + i : nullptr;
        const vec3<T>* ax = S == palette_scale::per_axis ? axes + i : nullptr;
        Out* o = L == palette_layout::mat4_columns ? out + i : out + 12 * i;
        std::size_t done = 0;
        const unsigned bad = stream ? palette_kernel<S, L, true>(q + i, t + i, u, ax, o, m)
                                    : palette_kernel<S, L, false>(q + i, t + i, u, ax, o, m);
        if (bad == 0) done = m & ~std::size_t(15);
        for (std::size_t j = done; j < m; ++j) {
            mat3<T> r = to_mat3(q[i + j]);
            scale_columns<S>(r, u, ax, j);
            write_palette<L>(o, j, r, t[i + j]);
        }
    }
    if (stream) stream_fence_anim();
}

// slerp's fast path for float over one chunk, in passes over arrays (unit-stride loops the
// compilers vectorize, float and double lanes alike): the arc's start p and q - p, the orthogonal
// part e and |e|², the square roots, the angle, its weights, and the point. Short passes, because
// one loop body of 250 instructions and a 70-cycle dependency chain leaves the out-of-order core
// one iteration to overlap: six passes instead of three took the chunk from 7.5 to 6.2 ns an
// element with g++ -O2 and from 7.2 to 5.9 with clang -O2 (Zen 5). The same expressions as slerp() (its
// flip, the evaluation from the nearer end, arc_point_near with polynomial_arc), so the same bits.
// Flags an element that slerp() sends elsewhere: NaN (which makes |e|² or s NaN), |e|² out of
// squares_in_range (p = q, or an extreme component), |s| > 1 (t outside [-1, 2]).
struct slerp_block {
    alignas(64) float ax[anim_chunk], ay[anim_chunk], az[anim_chunk], aw[anim_chunk];
    alignas(64) float bx[anim_chunk], by[anim_chunk], bz[anim_chunk], bw[anim_chunk], t[anim_chunk];
};
HAMILTON_DETAIL_ANIM_VECTORIZE HAMILTON_DETAIL_ANIM_NOINLINE inline unsigned slerp_chunk(
    const slerp_block* HAMILTON_DETAIL_ANIM_RESTRICT in, slerp_block* HAMILTON_DETAIL_ANIM_RESTRICT out,
    std::size_t m) noexcept {
    alignas(64) float px[anim_chunk], py[anim_chunk], pz[anim_chunk], pw[anim_chunk];
    alignas(64) float ex[anim_chunk], ey[anim_chunk], ez[anim_chunk], ew[anim_chunk];
    alignas(64) float n[anim_chunk], root[anim_chunk], cs[anim_chunk], ss[anim_chunk], f[anim_chunk];
    for (std::size_t i = 0; i < m; ++i) {
        const quat<float> a{in->ax[i], in->ay[i], in->az[i], in->aw[i]}, b0{in->bx[i], in->by[i], in->bz[i], in->bw[i]};
        const float c0 = dot(a, b0);
        const float sign = flip_sign(c0);
        const quat<float> b = b0 * sign;
        const float c = c0 * sign, t = in->t[i];
        const bool from_b = t > 0.5f;
        const quat<float> p{from_b ? b.x : a.x, from_b ? b.y : a.y, from_b ? b.z : a.z, from_b ? b.w : a.w};
        const quat<float> q{from_b ? a.x : b.x, from_b ? a.y : b.y, from_b ? a.z : b.z, from_b ? a.w : b.w};
        const float s = select_bits(from_b, 1.0f - t, t);
        const quat<float> d = q - p;
        f[i] = std::fabs(s) <= sin_cos_poly_s_max ? 0.0f : 1.0f;
        px[i] = p.x, py[i] = p.y, pz[i] = p.z, pw[i] = p.w;
        ex[i] = d.x, ey[i] = d.y, ez[i] = d.z, ew[i] = d.w;
        cs[i] = c, ss[i] = s;
    }
    for (std::size_t i = 0; i < m; ++i) {
        const quat<float> p{px[i], py[i], pz[i], pw[i]}, d{ex[i], ey[i], ez[i], ew[i]};
        const quat<float> e = d - dot(p, d) * p;
        const float nn = length_squared(e);
        f[i] += out_of_range_flag(nn);
        ex[i] = e.x, ey[i] = e.y, ez[i] = e.z, ew[i] = e.w;
        n[i] = nn, root[i] = nn;
    }
    if (any_flag(f, m)) return 1;
    sqrt_chunk(root, m);
    alignas(64) double omega[anim_chunk];
    for (std::size_t i = 0; i < m; ++i) omega[i] = arc_angle_select(n[i], cs[i], root[i]);
    for (std::size_t i = 0; i < m; ++i) arc_weights_poly(omega[i], ss[i], root[i], cs[i], ss[i]);
    for (std::size_t i = 0; i < m; ++i) {
        const float cos_h = cs[i], k = ss[i];
        const quat<float> r = cos_h * quat<float>{px[i], py[i], pz[i], pw[i]} + k * quat<float>{ex[i], ey[i], ez[i], ew[i]};
        out->ax[i] = r.x, out->ay[i] = r.y, out->az[i] = r.z, out->aw[i] = r.w;
    }
    return 0;
}

// slerp_kernel's accessors: element i, and (copy, store) m elements from i as component arrays.
template <class T>
struct aos_in {
    const quat<T>* p;
    quat<T> operator()(std::size_t i) const noexcept { return p[i]; }
    void copy(std::size_t i, std::size_t m, T* x, T* y, T* z, T* w) const noexcept { split_quats(p + i, m, x, y, z, w); }
};
template <class T>
struct soa_in {
    quat_arrays<const T> a;
    quat<T> operator()(std::size_t i) const noexcept { return {a.x[i], a.y[i], a.z[i], a.w[i]}; }
    void copy(std::size_t i, std::size_t m, T* x, T* y, T* z, T* w) const noexcept {
        std::memcpy(x, a.x + i, m * sizeof(T)), std::memcpy(y, a.y + i, m * sizeof(T));
        std::memcpy(z, a.z + i, m * sizeof(T)), std::memcpy(w, a.w + i, m * sizeof(T));
    }
};
template <class T>
struct aos_out {
    quat<T>* p;
    void operator()(std::size_t i, const quat<T>& q) const noexcept { p[i] = q; }
    void store(std::size_t i, std::size_t m, const T* x, const T* y, const T* z, const T* w) const noexcept {
        join_quats(x, y, z, w, m, p + i);
    }
};
template <class T>
struct soa_out {
    quat_arrays<T> a;
    void operator()(std::size_t i, const quat<T>& q) const noexcept {
        a.x[i] = q.x;
        a.y[i] = q.y;
        a.z[i] = q.z;
        a.w[i] = q.w;
    }
    void store(std::size_t i, std::size_t m, const T* x, const T* y, const T* z, const T* w) const noexcept {
        std::memcpy(a.x + i, x, m * sizeof(T)), std::memcpy(a.y + i, y, m * sizeof(T));
        std::memcpy(a.z + i, z, m * sizeof(T)), std::memcpy(a.w + i, w, m * sizeof(T));
    }
};
template <class T>
struct one_weight {
    T t;
    T operator()(std::size_t) const noexcept { return t; }
    void copy(std::size_t, std::size_t m, T* dst) const noexcept {
        for (std::size_t j = 0; j < m; ++j) dst[j] = t;
    }
};
template <class T>
struct weights {
    const T* t;
    T operator()(std::size_t i) const noexcept { return t[i]; }
    void copy(std::size_t i, std::size_t m, T* dst) const noexcept { std::memcpy(dst, t + i, m * sizeof(T)); }
};

// slerp() element by element where its arc angle, sine and cosine are calls into <cmath> (double,
// long double: no compiler vectorizes those without -ffast-math, whose vector versions would change
// the results); float by chunks through slerp_chunk, copied in first (so in place is safe) by the
// accessors' copy and store (four quaternions through one transpose, array-of-structs).
template <class T, class A, class B, class W, class Out>
HAMILTON_DETAIL_ANIM_NOINLINE void slerp_kernel(const A a, const B b, const W t, const Out out,
                                                std::size_t n) noexcept {
    if constexpr (polynomial_arc<T>) {
        slerp_block in, res;
        for (std::size_t i = 0; i < n; i += anim_chunk) {
            const std::size_t m = n - i < anim_chunk ? n - i : anim_chunk;
            const std::size_t bulk = m & ~std::size_t(15);
            std::size_t done = 0;
            a.copy(i, bulk, in.ax, in.ay, in.az, in.aw);
            b.copy(i, bulk, in.bx, in.by, in.bz, in.bw);
            t.copy(i, bulk, in.t);
            if (bulk != 0 && slerp_chunk(&in, &res, bulk) == 0) {
                out.store(i, bulk, res.ax, res.ay, res.az, res.aw);
                done = bulk;
            }
            for (std::size_t j = done; j < m; ++j) out(i + j, slerp(a(i + j), b(i + j), t(i + j)));
        }
    } else {
        for (std::size_t i = 0; i < n; ++i) out(i, slerp(a(i), b(i), t(i)));
    }
}

// rotate(q[i], v[i]) with every array separate (structure of arrays): rotate_terms
// (the same bits), in the widest GNU vectors where there are, else per element. Each input vector
// is pinned: g++'s znver3 tuning (what -march=native picks on Zen 3 to 5) otherwise re-reads it at
// every use, 23 loads per 16 pairs instead of 7 (2.8x slower where the loads split cache lines).
template <class T>
HAMILTON_DETAIL_ANIM_NOINLINE void rotate_pairs_soa_kernel(
    const T* HAMILTON_DETAIL_ANIM_RESTRICT qx, const T* HAMILTON_DETAIL_ANIM_RESTRICT qy,
    const T* HAMILTON_DETAIL_ANIM_RESTRICT qz, const T* HAMILTON_DETAIL_ANIM_RESTRICT qw,
    const T* HAMILTON_DETAIL_ANIM_RESTRICT ix, const T* HAMILTON_DETAIL_ANIM_RESTRICT iy,
    const T* HAMILTON_DETAIL_ANIM_RESTRICT iz, T* HAMILTON_DETAIL_ANIM_RESTRICT ox, T* HAMILTON_DETAIL_ANIM_RESTRICT oy,
    T* HAMILTON_DETAIL_ANIM_RESTRICT oz, std::size_t m) noexcept {
    std::size_t i = 0;
#if HAMILTON_DETAIL_NLERP_LANES
    if constexpr (nlerp_soa_lanes<T>) {
        using v4 = typename lanes<T, soa_vector_bytes>::v4;
        constexpr std::size_t step = lanes<T, soa_vector_bytes>::count;
        const auto get = [](const T* p) {
            v4 r;
            std::memcpy(&r, p, sizeof r);
            HAMILTON_DETAIL_PIN(r);
            return r;
        };
        for (; i + step <= m; i += step) {
            const v4 x = get(qx + i), y = get(qy + i), z = get(qz + i), w = get(qw + i);
            const v4 vx = get(ix + i), vy = get(iy + i), vz = get(iz + i);
            v4 rx, ry, rz;
            rotate_terms<T>(x, y, z, w, vx, vy, vz, rx, ry, rz);
            std::memcpy(ox + i, &rx, sizeof rx);
            std::memcpy(oy + i, &ry, sizeof ry);
            std::memcpy(oz + i, &rz, sizeof rz);
        }
    }
#endif
    for (const std::size_t bulk = m & ~std::size_t(15); i < bulk; ++i)
        rotate_pair(quat<T>{qx[i], qy[i], qz[i], qw[i]}, ix[i], iy[i], iz[i], ox[i], oy[i], oz[i]);
    for (; i < m; ++i) rotate_pair(quat<T>{qx[i], qy[i], qz[i], qw[i]}, ix[i], iy[i], iz[i], ox[i], oy[i], oz[i]);
}

// In place (an output array is its input array), one chunk at a time from a stack copy of the points.
// Streamed (anim_stream), the chunk's results go to the stack and out by stream_chunk instead.
template <class T>
void rotate_pairs_soa(const quat_arrays<const T> q, const T* ix, const T* iy, const T* iz, T* ox, T* oy, T* oz,
                      std::size_t n) noexcept {
    const bool stream = anim_stream(n, 3 * sizeof(T));
    if (!stream && ox != ix && oy != iy && oz != iz)
        return rotate_pairs_soa_kernel(q.x, q.y, q.z, q.w, ix, iy, iz, ox, oy, oz, n);
    alignas(64) T c[3][anim_chunk];
    for (std::size_t i = 0; i < n; i += anim_chunk) {
        const std::size_t m = n - i < anim_chunk ? n - i : anim_chunk;
        if (stream) {
            rotate_pairs_soa_kernel(q.x + i, q.y + i, q.z + i, q.w + i, ix + i, iy + i, iz + i, c[0], c[1], c[2], m);
            stream_chunk(ox + i, c[0], m * sizeof(T)), stream_chunk(oy + i, c[1], m * sizeof(T));
            stream_chunk(oz + i, c[2], m * sizeof(T));
            continue;
        }
        std::memcpy(c[0], ix + i, m * sizeof(T));
        std::memcpy(c[1], iy + i, m * sizeof(T));
        std::memcpy(c[2], iz + i, m * sizeof(T));
        rotate_pairs_soa_kernel(q.x + i, q.y + i, q.z + i, q.w + i, c[0], c[1], c[2], ox + i, oy + i, oz + i, m);
    }
    if (stream) stream_fence_anim();
}

// The four arrays of one structure-of-arrays view are distinct, and the output overlaps an input
// only as that same input (in place).
template <class T>
bool soa_distinct(const quat_arrays<const T>& a, std::size_t n) noexcept {
    const T* p[4] = {a.x, a.y, a.z, a.w};
    for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j)
            if (ranges_overlap(p[i], n, p[j], n)) return false;
    return true;
}
template <class T>
bool soa_in_place_or_disjoint(const quat_arrays<const T>& out, const quat_arrays<const T>& in,
                              std::size_t n) noexcept {
    if (out.x == in.x && out.y == in.y && out.z == in.z && out.w == in.w) return true;
    const T* o[4] = {out.x, out.y, out.z, out.w};
    const T* p[4] = {in.x, in.y, in.z, in.w};
    for (const T* a : o)
        for (const T* b : p)
            if (ranges_overlap(a, n, b, n)) return false;
    return true;
}
// rotate()'s SoA pairs form: each output array is its own input array or overlaps no input, and
// the output arrays are disjoint.
template <class T>
bool soa_pairs_aliasing_ok(const quat_arrays<const T>& q, const T* ix, const T* iy, const T* iz, const T* ox,
                           const T* oy, const T* oz, std::size_t n) noexcept {
    const T* const qs[4] = {q.x, q.y, q.z, q.w};
    const T* const ins[3] = {ix, iy, iz};
    const T* const outs[3] = {ox, oy, oz};
    for (int k = 0; k < 3; ++k) {
        for (const T* a : qs)
            if (ranges_overlap(outs[k], n, a, n)) return false;
        for (int j = 0; j < 3; ++j)
            if (outs[k] == ins[j] ? j != k : ranges_overlap(outs[k], n, ins[j], n)) return false;
        for (int j = k + 1; j < 3; ++j)
            if (ranges_overlap(outs[k], n, outs[j], n)) return false;
    }
    return true;
}
// Every element unit (detail::is_unit_quat), for the unit_* preconditions (only in assertions).
template <class T>
bool all_unit(const quat<T>* q, std::size_t n) noexcept {
    for (std::size_t i = 0; i < n; ++i)
        if (!is_unit_quat(q[i])) return false;
    return true;
}
template <class T>
bool all_unit(const quat_arrays<const T>& q, std::size_t n) noexcept {
    for (std::size_t i = 0; i < n; ++i)
        if (!is_unit_quat(quat<T>{q.x[i], q.y[i], q.z[i], q.w[i]})) return false;
    return true;
}
template <class T>
bool aos_in_place_or_disjoint(const quat<T>* out, const quat<T>* in, std::size_t n) noexcept {
    return out == in || !ranges_overlap(out, n, in, n);
}

}  // namespace detail
}  // namespace hamilton
