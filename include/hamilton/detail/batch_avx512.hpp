// SPDX-License-Identifier: MIT
// Internal to batch.hpp: the g++ AVX-512 path (GNU vector types and streaming stores), the only
// hamilton code that is specific to an instruction set (no <immintrin.h>: see stream_store).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <utility>

#include "../config.hpp"
#include "../vec3.hpp"
#include "batch_point_map.hpp"
#include "fp.hpp"

// g++ on x86 with AVX-512 gets the batch loops written in GNU vector types (see map_soa_vectors and
// map_aos_vectors); measured, they pay there and nowhere else (with SSE2 an unaligned load cannot be
// folded into arithmetic, so plain -O2 code loads once anyway; with AVX2 the plain loops are as fast
// or faster). Define HAMILTON_NO_GNU_VECTORS to use the plain loops everywhere.
#if defined(__GNUC__) && !defined(__clang__) && (defined(__x86_64__) || defined(__i386__)) && \
    defined(__AVX512F__) && !defined(HAMILTON_NO_GNU_VECTORS)
#define HAMILTON_DETAIL_GNU_VECTORS 1
#define HAMILTON_DETAIL_VECTOR_BYTES 64
#else
#define HAMILTON_DETAIL_GNU_VECTORS 0
#endif
// An empty asm that keeps v, a vector just loaded, in a register: g++'s generic and znver tunings
// otherwise fold the load into every arithmetic use of v (see map_soa_vectors below, and the pairs
// SoA kernel in batch_anim.hpp). Nothing for other compilers, which load once anyway.
#if defined(__GNUC__) && !defined(__clang__) && defined(__SSE2__)
#define HAMILTON_DETAIL_PIN(v) __asm__("" : "+v"(v))
#else
#define HAMILTON_DETAIL_PIN(v) static_cast<void>(0)
#endif

namespace hamilton {

namespace detail {

// Outputs of at least this many bytes (far more than the caches) are written with non-temporal
// stores where a kernel has them (here: stream_store; batch_anim.hpp: the palettes, stream_chunk).
inline constexpr std::size_t stream_bytes = std::size_t(8) << 20;

#if HAMILTON_DETAIL_GNU_VECTORS
// g++ 12 with its generic and znver tunings (so -O3 -march=native on AMD) folds each vector load of
// the structure-of-arrays loop into every FMA that uses it: 9 loads per vector of points instead of
// 3, and 6 of them after the first store. When an output array lies a multiple of 4 KiB from an
// input (any two large allocations, which are page-aligned), those loads wait on the store (4K
// aliasing) and the loop runs at half speed (bench: 0.24 against 0.11 ns per float point). The same
// loop in GNU vector types, with an empty asm that keeps each loaded vector in a register, loads
// once. Not intrinsics: the arithmetic is the same expressions on vectors; other compilers take the
// plain loops, which clang already compiles this way.
template <class T>
inline constexpr bool gnu_vectors_for = std::is_same_v<T, float> || std::is_same_v<T, double>;

template <class T>
struct gnu_vector {
    typedef T type __attribute__((vector_size(HAMILTON_DETAIL_VECTOR_BYTES)));
    static constexpr std::size_t lanes = HAMILTON_DETAIL_VECTOR_BYTES / sizeof(T);
};

// Stores that bypass the cache (movntps): for an output far larger than the caches they save the
// read of each output line before it is written (4 Mi float points: 0.59 -> 0.37 ns, below a copy).
// Written with the builtins that _mm512_stream_ps/pd and _mm_sfence wrap: the same instructions,
// without <immintrin.h>, which alone costs more to compile than all of hamilton.
template <class T, class V>
void stream_store(T* p, const V& v) noexcept {
    if constexpr (sizeof(T) == 4)
        __builtin_ia32_movntps512(p, v);
    else
        __builtin_ia32_movntpd512(p, v);
}
// Orders the streaming stores before anything that follows (sfence).
inline void stream_fence() noexcept { __builtin_ia32_sfence(); }
inline bool aligned64(const void* p) noexcept { return reinterpret_cast<std::uintptr_t>(p) % 64 == 0; }

// Runs f over whole vectors of elements [start, n) and returns where it stopped.
template <bool Stream, class F, class T>
std::size_t map_soa_vectors(const F& f, const T* ix, const T* iy, const T* iz, T* ox, T* oy, T* oz,
                            std::size_t start, std::size_t n) noexcept {
    using V = typename gnu_vector<T>::type;
    constexpr std::size_t lanes = gnu_vector<T>::lanes;
    std::size_t i = start;
    for (; i + lanes <= n; i += lanes) {
        V x, y, z, rx, ry, rz;
        std::memcpy(&x, ix + i, sizeof(V));
        std::memcpy(&y, iy + i, sizeof(V));
        std::memcpy(&z, iz + i, sizeof(V));
        HAMILTON_DETAIL_PIN(x);
        HAMILTON_DETAIL_PIN(y);
        HAMILTON_DETAIL_PIN(z);
        f(x, y, z, rx, ry, rz);
        if constexpr (Stream) {
            stream_store(ox + i, rx);
            stream_store(oy + i, ry);
            stream_store(oz + i, rz);
        } else {
            std::memcpy(ox + i, &rx, sizeof(V));
            std::memcpy(oy + i, &ry, sizeof(V));
            std::memcpy(oz + i, &rz, sizeof(V));
        }
    }
    return i;
}

// The array-of-structs loop in the same vector types: `lanes` points are 3 vectors a0 a1 a2 of the
// flat x y z x y z ... sequence. Lane l of output vector k is component r = (k lanes + l) % 3 of
// point p = (k lanes + l) / 3, so out_k = CX_k X_k + CY_k Y_k + CZ_k Z_k, where X_k (Y_k, Z_k) holds
// the x (y, z) of each lane's point, gathered from at most three input vectors by constant
// shuffles, and CX_k lane l = M(r, 0) etc. That is 9 shuffles and 9 multiply-adds per `lanes`
// points and each input vector loaded once (g++'s own vectorization of map_aos loads them up to
// four times each, and at 4 Mi points runs at half the speed of a copy).
template <class T>
struct aos_shuffle {
    using V = typename gnu_vector<T>::type;
    static constexpr std::size_t lanes = gnu_vector<T>::lanes;
    // A same-size integer vector, the mask type __builtin_shuffle takes.
    using I = same_width_int<T>;
    typedef I M __attribute__((vector_size(HAMILTON_DETAIL_VECTOR_BYTES)));

    // Flat input index of component c of the point in lane l of output vector k.
    static constexpr std::size_t source(std::size_t k, std::size_t l, std::size_t c) noexcept {
        return 3 * ((k * lanes + l) / 3) + c;
    }
    static constexpr std::size_t first(std::size_t k, std::size_t c) noexcept { return source(k, 0, c) / lanes; }
    static constexpr std::size_t last(std::size_t k, std::size_t c) noexcept { return source(k, lanes - 1, c) / lanes; }

    // Mask over (a_first, a_first+1): lanes whose source lies beyond take index 0 (fixed by pass 2).
    template <std::size_t K, std::size_t C, std::size_t... L>
    static constexpr M mask1(std::index_sequence<L...>) noexcept {
        return M{static_cast<I>(source(K, L, C) < (first(K, C) + 2) * lanes ? source(K, L, C) - first(K, C) * lanes : 0)...};
    }
    // Mask over (pass-1 result, a_first+2): lanes sourced from a_first+2 take lanes + their index.
    template <std::size_t K, std::size_t C, std::size_t... L>
    static constexpr M mask2(std::index_sequence<L...>) noexcept {
        return M{static_cast<I>(source(K, L, C) >= (first(K, C) + 2) * lanes
                                    ? lanes + source(K, L, C) - (first(K, C) + 2) * lanes
                                    : L)...};
    }

    template <std::size_t I>
    static const V& pick(const V& a0, const V& a1, const V& a2) noexcept {
        if constexpr (I == 0) return a0;
        else if constexpr (I == 1) return a1;
        else return a2;
    }
    template <std::size_t K, std::size_t C>
    static V gather(const V& a0, const V& a1, const V& a2) noexcept {
        constexpr std::size_t lo = first(K, C), hi = last(K, C);
        constexpr M m1 = mask1<K, C>(std::make_index_sequence<lanes>{});
        if constexpr (lo == hi) {
            return __builtin_shuffle(pick<lo>(a0, a1, a2), m1);
        } else if constexpr (hi == lo + 1) {
            return __builtin_shuffle(pick<lo>(a0, a1, a2), pick<hi>(a0, a1, a2), m1);
        } else {
            constexpr M m2 = mask2<K, C>(std::make_index_sequence<lanes>{});
            return __builtin_shuffle(__builtin_shuffle(a0, a1, m1), a2, m2);
        }
    }
};

template <class V, class T, std::size_t N>
V pattern(const T (&values)[N], std::size_t start) noexcept {  // lane l = values[(start + l) % N]
    constexpr std::size_t lanes = sizeof(V) / sizeof(T);
    T lane_values[lanes];
    for (std::size_t l = 0; l < lanes; ++l) lane_values[l] = values[(start + l) % N];
    V v;
    std::memcpy(&v, lane_values, sizeof v);
    return v;
}

// Points [start, n) in whole vectors; returns where it stopped. Stream: out + start is 64-byte aligned.
template <bool Stream, batch_op Op, class T>
std::size_t map_aos_vectors(const point_map<Op, T>& f, const vec3<T>* in, vec3<T>* out, std::size_t start,
                            std::size_t n) noexcept {
    using S = aos_shuffle<T>;
    using V = typename S::V;
    constexpr std::size_t lanes = S::lanes;
    const T cx[3] = {f.m0, f.m1, f.m2}, cy[3] = {f.m3, f.m4, f.m5}, cz[3] = {f.m6, f.m7, f.m8};
    const T c[3] = {f.cx, f.cy, f.cz};
    const V kx0 = pattern<V>(cx, 0), kx1 = pattern<V>(cx, lanes), kx2 = pattern<V>(cx, 2 * lanes);
    const V ky0 = pattern<V>(cy, 0), ky1 = pattern<V>(cy, lanes), ky2 = pattern<V>(cy, 2 * lanes);
    const V kz0 = pattern<V>(cz, 0), kz1 = pattern<V>(cz, lanes), kz2 = pattern<V>(cz, 2 * lanes);
    const V kc0 = pattern<V>(c, 0), kc1 = pattern<V>(c, lanes), kc2 = pattern<V>(c, 2 * lanes);
    std::size_t i = start;
    for (; i + lanes <= n; i += lanes) {
        const T* src = &in[i].x;  // three packed T per point (static_assert in dispatch_aos)
        V a0, a1, a2;
        std::memcpy(&a0, src, sizeof(V));
        std::memcpy(&a1, src + lanes, sizeof(V));
        std::memcpy(&a2, src + 2 * lanes, sizeof(V));
        HAMILTON_DETAIL_PIN(a0);
        HAMILTON_DETAIL_PIN(a1);
        HAMILTON_DETAIL_PIN(a2);
        if constexpr (Op == batch_op::rotate_about) {
            a0 = a0 - kc0;
            a1 = a1 - kc1;
            a2 = a2 - kc2;
        }
        V r0 = kx0 * S::template gather<0, 0>(a0, a1, a2) + ky0 * S::template gather<0, 1>(a0, a1, a2) +
               kz0 * S::template gather<0, 2>(a0, a1, a2);
        V r1 = kx1 * S::template gather<1, 0>(a0, a1, a2) + ky1 * S::template gather<1, 1>(a0, a1, a2) +
               kz1 * S::template gather<1, 2>(a0, a1, a2);
        V r2 = kx2 * S::template gather<2, 0>(a0, a1, a2) + ky2 * S::template gather<2, 1>(a0, a1, a2) +
               kz2 * S::template gather<2, 2>(a0, a1, a2);
        if constexpr (Op != batch_op::rotate) {
            r0 = r0 + kc0;
            r1 = r1 + kc1;
            r2 = r2 + kc2;
        }
        T* dst = &out[i].x;
        if constexpr (Stream) {
            stream_store(dst, r0);
            stream_store(dst + lanes, r1);
            stream_store(dst + 2 * lanes, r2);
        } else {
            std::memcpy(dst, &r0, sizeof(V));
            std::memcpy(dst + lanes, &r1, sizeof(V));
            std::memcpy(dst + 2 * lanes, &r2, sizeof(V));
        }
    }
    return i;
}
#endif

}  // namespace detail

}  // namespace hamilton
