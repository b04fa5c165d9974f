// SPDX-License-Identifier: MIT
// Batch rotation: one rotation applied to many points (array of structs or structure of arrays),
// and many (rotation, point) pairs. Conventions as in quat.hpp.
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
#include <utility>

#include "detail/config.hpp"
#include "mat3.hpp"
#include "quat.hpp"
#include "rotation.hpp"
#include "vec3.hpp"

// __restrict is honoured on a function's own parameters; g++ forgets it once the function is inlined
// into a caller whose pointers are not restrict, so the kernels are kept out of line (one call per
// batch).
#if defined(__GNUC__) || defined(__clang__)
#define HAMILTON_RESTRICT __restrict
#define HAMILTON_NOINLINE __attribute__((noinline))
#elif defined(_MSC_VER)
#define HAMILTON_RESTRICT __restrict
#define HAMILTON_NOINLINE __declspec(noinline)
#else
#define HAMILTON_RESTRICT
#define HAMILTON_NOINLINE
#endif
// The many-pairs kernels compute rotate()'s rounded, never fused products (see detail::rounded in
// vec3.hpp) without its per-value asm, which would keep g++ from vectorizing them: g++ compiles
// them with -ffp-contract=off (clang's default contraction stays within one statement).
#if defined(__GNUC__) && !defined(__clang__)
#define HAMILTON_NO_CONTRACT __attribute__((optimize("fp-contract=off")))
#else
#define HAMILTON_NO_CONTRACT
#endif

// g++ on x86 with AVX-512 gets the batch loops written in GNU vector types (see map_soa_vectors and
// map_aos_vectors); measured, they pay there and nowhere else (with SSE2 an unaligned load cannot be
// folded into arithmetic, so plain -O2 code loads once anyway; with AVX2 the plain loops are as fast
// or faster). Define HAMILTON_NO_GNU_VECTORS to use the plain loops everywhere.
#if defined(__GNUC__) && !defined(__clang__) && (defined(__x86_64__) || defined(__i386__)) && \
    defined(__AVX512F__) && !defined(HAMILTON_NO_GNU_VECTORS)
#define HAMILTON_DETAIL_GNU_VECTORS 1
#define HAMILTON_DETAIL_VECTOR_BYTES 64
#define HAMILTON_DETAIL_PIN(a, b, c) __asm__("" : "+v"(a), "+v"(b), "+v"(c))
#include <immintrin.h>  // _mm512_stream_ps/pd and _mm_sfence only
#else
#define HAMILTON_DETAIL_GNU_VECTORS 0
#endif

namespace hamilton {

namespace detail {

// The bulk of every loop runs to a count the compiler can see is a multiple of 16 (the widest
// vector: 16 floats in 512 bits), then a scalar tail does the rest.
inline constexpr std::size_t batch_block = 16;
constexpr std::size_t whole_blocks(std::size_t n) noexcept { return n & ~(batch_block - 1); }

// True when [a, a + na) and [b, b + nb) share a byte (addresses compared as integers, which is
// what every flat-memory target does; used only in assertions).
template <class A, class B>
bool ranges_overlap(const A* a, std::size_t na, const B* b, std::size_t nb) noexcept {
    const auto pa = reinterpret_cast<std::uintptr_t>(a), pb = reinterpret_cast<std::uintptr_t>(b);
    return na != 0 && nb != 0 && pa < pb + nb * sizeof(B) && pb < pa + na * sizeof(A);
}

enum class batch_op { rotate, transform, rotate_about };

// The per-point map x -> M x (rotate), M x + t (transform) or M (x - c) + c (rotate_about), with
// the matrix and vector held in scalars so no store through an output pointer can alias them.
template <batch_op Op, class T>
struct point_map {
    T m0, m1, m2, m3, m4, m5, m6, m7, m8;  // column-major, as mat3::data
    T cx, cy, cz;                          // the translation (transform) or the centre (rotate_about)

    point_map(const mat3<T>& m, const vec3<T>& c) noexcept
        : m0(m.data[0]), m1(m.data[1]), m2(m.data[2]), m3(m.data[3]), m4(m.data[4]), m5(m.data[5]),
          m6(m.data[6]), m7(m.data[7]), m8(m.data[8]), cx(c.x), cy(c.y), cz(c.z) {}

    // Same association as mat3 * vec3: (m0 x + m3 y) + m6 z. V is T, or a vector of T (below).
    template <class V>
    void operator()(V x, V y, V z, V& ox, V& oy, V& oz) const noexcept {
        if constexpr (Op == batch_op::rotate_about) {
            x = x - cx;
            y = y - cy;
            z = z - cz;
        }
        V rx = m0 * x + m3 * y + m6 * z;
        V ry = m1 * x + m4 * y + m7 * z;
        V rz = m2 * x + m5 * y + m8 * z;
        if constexpr (Op != batch_op::rotate) {
            rx = rx + cx;
            ry = ry + cy;
            rz = rz + cz;
        }
        ox = rx;
        oy = ry;
        oz = rz;
    }
};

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
template <class T, class V>
void stream_store(T* p, const V& v) noexcept {
    if constexpr (sizeof(T) == 4)
        _mm512_stream_ps(p, v);
    else
        _mm512_stream_pd(p, v);
}
// Outputs of at least this many bytes are written with stream_store.
inline constexpr std::size_t stream_bytes = std::size_t(8) << 20;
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
        HAMILTON_DETAIL_PIN(x, y, z);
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
    using I = std::conditional_t<sizeof(T) == 4, std::int32_t, std::int64_t>;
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
        HAMILTON_DETAIL_PIN(a0, a1, a2);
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

// Array of structs, out-of-place: in and out do not overlap.
template <class F, class T>
HAMILTON_NOINLINE void map_aos(const F f, const vec3<T>* HAMILTON_RESTRICT in, vec3<T>* HAMILTON_RESTRICT out,
             std::size_t n) noexcept {
    std::size_t i = 0;
#if HAMILTON_DETAIL_GNU_VECTORS
    if constexpr (gnu_vectors_for<T>) {
        if (n * sizeof(vec3<T>) >= stream_bytes) {
            for (; i < n && !aligned64(out + i); ++i) f(in[i].x, in[i].y, in[i].z, out[i].x, out[i].y, out[i].z);
            i = map_aos_vectors<true>(f, in, out, i, n);
            _mm_sfence();  // order the streaming stores before anything the caller does next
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
HAMILTON_NOINLINE void map_aos_inplace(const F f, vec3<T>* p, std::size_t n) noexcept {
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
HAMILTON_NOINLINE void map_soa(const F f, const T* HAMILTON_RESTRICT ix, const T* HAMILTON_RESTRICT iy,
             const T* HAMILTON_RESTRICT iz, T* HAMILTON_RESTRICT ox, T* HAMILTON_RESTRICT oy,
             T* HAMILTON_RESTRICT oz, std::size_t n) noexcept {
    std::size_t i = 0;
#if HAMILTON_DETAIL_GNU_VECTORS
    if constexpr (gnu_vectors_for<T>) {
        const auto misalignment = [](const T* p) { return reinterpret_cast<std::uintptr_t>(p) % 64; };
        if (3 * n * sizeof(T) >= stream_bytes && misalignment(ox) == misalignment(oy) &&
            misalignment(ox) == misalignment(oz)) {
            for (; i < n && !aligned64(ox + i); ++i) f(ix[i], iy[i], iz[i], ox[i], oy[i], oz[i]);
            i = map_soa_vectors<true>(f, ix, iy, iz, ox, oy, oz, i, n);
            _mm_sfence();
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
HAMILTON_NOINLINE void map_soa_inplace(const F f, T* HAMILTON_RESTRICT x, T* HAMILTON_RESTRICT y, T* HAMILTON_RESTRICT z,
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
    if (disjoint && !ranges_overlap(ox, n, oy, n) && !ranges_overlap(ox, n, oz, n) &&
        !ranges_overlap(oy, n, oz, n))
        return map_soa(f, ix, iy, iz, ox, oy, oz, n);
    map_soa_general(f, ix, iy, iz, ox, oy, oz, n);
}

// Many pairs: out[i] = rotate(q[i], in[i]), the quaternion fast form written out component by
// component in the same association as rotate() so that the results are the same.
template <class T>
HAMILTON_NO_CONTRACT inline void rotate_pair(const quat<T>& q, T vx, T vy, T vz, T& ox, T& oy, T& oz) noexcept {
    // t = 2 (u × v); v' = v + w t + u × t, as rotation.hpp's rotate(), with its rounded (never
    // fused) products, one per statement, so the results agree also where the target has FMA.
    const T ax = q.y * vz, bx = q.z * vy, ay = q.z * vx, by = q.x * vz, az = q.x * vy, bz = q.y * vx;
    const T tx = T(2) * (ax - bx), ty = T(2) * (ay - by), tz = T(2) * (az - bz);
    const T wx = q.w * tx, wy = q.w * ty, wz = q.w * tz;
    const T cx = q.y * tz, dx = q.z * ty, cy = q.z * tx, dy = q.x * tz, cz = q.x * ty, dz = q.y * tx;
    ox = vx + wx + (cx - dx);
    oy = vy + wy + (cy - dy);
    oz = vz + wz + (cz - dz);
}

template <class T>
HAMILTON_NO_CONTRACT
HAMILTON_NOINLINE void rotate_pairs(const quat<T>* HAMILTON_RESTRICT q, const vec3<T>* HAMILTON_RESTRICT in,
                  vec3<T>* HAMILTON_RESTRICT out, std::size_t n) noexcept {
    std::size_t i = 0;
    for (const std::size_t bulk = whole_blocks(n); i < bulk; ++i)
        rotate_pair(q[i], in[i].x, in[i].y, in[i].z, out[i].x, out[i].y, out[i].z);
    for (; i < n; ++i) rotate_pair(q[i], in[i].x, in[i].y, in[i].z, out[i].x, out[i].y, out[i].z);
}

template <class T>
HAMILTON_NO_CONTRACT
HAMILTON_NOINLINE void rotate_pairs_inplace(const quat<T>* HAMILTON_RESTRICT q, vec3<T>* HAMILTON_RESTRICT p,
                          std::size_t n) noexcept {
    std::size_t i = 0;
    for (const std::size_t bulk = whole_blocks(n); i < bulk; ++i)
        rotate_pair(q[i], p[i].x, p[i].y, p[i].z, p[i].x, p[i].y, p[i].z);
    for (; i < n; ++i) rotate_pair(q[i], p[i].x, p[i].y, p[i].z, p[i].x, p[i].y, p[i].z);
}

}  // namespace detail

/// out[i] = to_mat3(q) * in[i] for i < n: every point rotated by q (q p q^-1). in == out is allowed;
/// otherwise the arrays must not overlap. q need not be unit: to_mat3 divides by |q|², so this is the
/// rotation of q / |q| (the single-point rotate(q, v) assumes a unit q); zero q gives NaN. Agrees
/// with rotate(unit_q, in[i]) to a few ulps (the matrix and the quaternion form round differently).
template <class T>
void rotate(const quat<T>& q, const vec3<T>* in, vec3<T>* out, std::size_t n) noexcept {
    detail::dispatch_aos(detail::point_map<detail::batch_op::rotate, T>(to_mat3(q), {}), in, out, n);
}

/// The structure-of-arrays form of rotate(q, in, out, n): (out_x[i], out_y[i], out_z[i]) =
/// to_mat3(q) * (in_x[i], in_y[i], in_z[i]). Each output array may be the same array as its input
/// (in place); otherwise an output must not overlap an input. The three arrays of one side are distinct.
template <class T>
void rotate(const quat<T>& q, const T* in_x, const T* in_y, const T* in_z, T* out_x, T* out_y, T* out_z,
            std::size_t n) noexcept {
    detail::dispatch_soa(detail::point_map<detail::batch_op::rotate, T>(to_mat3(q), {}), in_x, in_y, in_z,
                         out_x, out_y, out_z, n);
}

/// out[i] = to_mat3(q) * in[i] + translation: the rigid transform "rotate by q, then translate"
/// (as transform_point(to_mat4(q, translation), p)). Aliasing as rotate(q, in, out, n).
template <class T>
void transform(const quat<T>& q, const vec3<T>& translation, const vec3<T>* in, vec3<T>* out,
               std::size_t n) noexcept {
    detail::dispatch_aos(detail::point_map<detail::batch_op::transform, T>(to_mat3(q), translation), in,
                         out, n);
}

/// The structure-of-arrays form of transform(q, translation, in, out, n).
template <class T>
void transform(const quat<T>& q, const vec3<T>& translation, const T* in_x, const T* in_y, const T* in_z,
               T* out_x, T* out_y, T* out_z, std::size_t n) noexcept {
    detail::dispatch_soa(detail::point_map<detail::batch_op::transform, T>(to_mat3(q), translation), in_x,
                         in_y, in_z, out_x, out_y, out_z, n);
}

/// out[i] = center + to_mat3(q) * (in[i] - center): every point rotated about center (section 13),
/// as rotate_about(q, in[i], center). Aliasing as rotate(q, in, out, n).
template <class T>
void rotate_about(const quat<T>& q, const vec3<T>& center, const vec3<T>* in, vec3<T>* out,
                  std::size_t n) noexcept {
    detail::dispatch_aos(detail::point_map<detail::batch_op::rotate_about, T>(to_mat3(q), center), in,
                         out, n);
}

/// The structure-of-arrays form of rotate_about(q, center, in, out, n).
template <class T>
void rotate_about(const quat<T>& q, const vec3<T>& center, const T* in_x, const T* in_y, const T* in_z,
                  T* out_x, T* out_y, T* out_z, std::size_t n) noexcept {
    detail::dispatch_soa(detail::point_map<detail::batch_op::rotate_about, T>(to_mat3(q), center), in_x,
                         in_y, in_z, out_x, out_y, out_z, n);
}

/// out[i] = rotate(unit_q[i], in[i]) for i < n, the same formula and so the same results as the
/// single-point rotate(). in == out is allowed; otherwise out overlaps neither in nor unit_q.
template <class T>
void rotate(const quat<T>* unit_q, const vec3<T>* in, vec3<T>* out, std::size_t n) noexcept {
    HAMILTON_ASSERT(!detail::ranges_overlap(unit_q, n, out, n));
    if (in == out) return detail::rotate_pairs_inplace(unit_q, out, n);
    HAMILTON_ASSERT(!detail::ranges_overlap(in, n, out, n));
    detail::rotate_pairs(unit_q, in, out, n);
}

/// Four arrays holding the x, y, z and w components of quaternions (structure of arrays): element i
/// is {x[i], y[i], z[i], w[i]}, the four arrays distinct. T may be const (an input view); a view of
/// T converts to one of const T.
template <class T>
struct quat_arrays {
    T* x;
    T* y;
    T* z;
    T* w;
    template <class U = T, class = std::enable_if_t<!std::is_const_v<U>>>
    constexpr operator quat_arrays<const U>() const noexcept {
        return {x, y, z, w};
    }
};

}  // namespace hamilton

// Animation and skinning (pose blending, compose, normalize, palettes, pairs SoA): the kernels.
#include "detail/batch_anim.hpp"

namespace hamilton {

// Arrays of quaternions, element by element. Aliasing: each output may be one of its inputs exactly
// (in place); otherwise it must not overlap any input. Each result has the same bits as the
// single-element function (except where the compiler contracts a * b + c differently in the two
// loops: g++'s default once the target has FMA), degenerate elements included.

/// out[i] = normalize(in[i]) for i < n.
template <class T>
void normalize(const quat<T>* in, quat<T>* out, std::size_t n) noexcept {
    HAMILTON_ASSERT(detail::aos_in_place_or_disjoint(out, in, n));
    const T unused(0);
    detail::run_quat_op<detail::quat_op::normalize, 0>(detail::aos_arrays<T>{in, nullptr, out}, &unused, n);
}

/// The structure-of-arrays form of normalize(in, out, n).
template <class T>
void normalize(detail::anim_nondeduced<quat_arrays<const T>> in, quat_arrays<T> out, std::size_t n) noexcept {
    HAMILTON_ASSERT(detail::soa_distinct(in, n) && detail::soa_distinct<T>(out, n));
    HAMILTON_ASSERT(detail::soa_in_place_or_disjoint<T>(out, in, n));
    const T unused(0);
    detail::run_quat_op<detail::quat_op::normalize, 0>(detail::soa_arrays<T>{in, in, out}, &unused, n);
}

/// out[i] = a[i] * b[i] for i < n: the rotation b[i] followed by a[i] (a parent's pose times a
/// child's local pose gives the child's pose).
template <class T>
void compose(const quat<T>* a, const quat<T>* b, quat<T>* out, std::size_t n) noexcept {
    HAMILTON_ASSERT(detail::aos_in_place_or_disjoint(out, a, n) && detail::aos_in_place_or_disjoint(out, b, n));
    const T unused(0);
    detail::run_quat_op<detail::quat_op::compose, 0>(detail::aos_arrays<T>{a, b, out}, &unused, n);
}

/// The structure-of-arrays form of compose(a, b, out, n).
template <class T>
void compose(detail::anim_nondeduced<quat_arrays<const T>> a, detail::anim_nondeduced<quat_arrays<const T>> b,
             quat_arrays<T> out, std::size_t n) noexcept {
    HAMILTON_ASSERT(detail::soa_distinct(a, n) && detail::soa_distinct(b, n) && detail::soa_distinct<T>(out, n));
    HAMILTON_ASSERT(detail::soa_in_place_or_disjoint<T>(out, a, n) && detail::soa_in_place_or_disjoint<T>(out, b, n));
    const T unused(0);
    detail::run_quat_op<detail::quat_op::compose, 0>(detail::soa_arrays<T>{a, b, out}, &unused, n);
}

/// Pose blending: out[i] = nlerp(a[i], b[i], t) for i < n (shortest arc, renormalized).
template <class T>
void nlerp(const quat<T>* a, const quat<T>* b, detail::anim_nondeduced<T> t, quat<T>* out, std::size_t n) noexcept {
    HAMILTON_ASSERT(detail::aos_in_place_or_disjoint(out, a, n) && detail::aos_in_place_or_disjoint(out, b, n));
    detail::run_quat_op<detail::quat_op::nlerp, 0>(detail::aos_arrays<T>{a, b, out}, &t, n);
}

/// Pose blending with a weight per element: out[i] = nlerp(a[i], b[i], t[i]). out must not overlap t.
template <class T>
void nlerp(const quat<T>* a, const quat<T>* b, const detail::anim_nondeduced<T>* t, quat<T>* out,
           std::size_t n) noexcept {
    HAMILTON_ASSERT(detail::aos_in_place_or_disjoint(out, a, n) && detail::aos_in_place_or_disjoint(out, b, n));
    HAMILTON_ASSERT(!detail::ranges_overlap(out, n, t, n));
    detail::run_quat_op<detail::quat_op::nlerp, 1>(detail::aos_arrays<T>{a, b, out}, t, n);
}

/// The structure-of-arrays form of nlerp(a, b, t, out, n).
template <class T>
void nlerp(detail::anim_nondeduced<quat_arrays<const T>> a, detail::anim_nondeduced<quat_arrays<const T>> b,
           detail::anim_nondeduced<T> t, quat_arrays<T> out, std::size_t n) noexcept {
    HAMILTON_ASSERT(detail::soa_distinct(a, n) && detail::soa_distinct(b, n) && detail::soa_distinct<T>(out, n));
    HAMILTON_ASSERT(detail::soa_in_place_or_disjoint<T>(out, a, n) && detail::soa_in_place_or_disjoint<T>(out, b, n));
    detail::run_quat_op<detail::quat_op::nlerp, 0>(detail::soa_arrays<T>{a, b, out}, &t, n);
}

/// The structure-of-arrays form of nlerp(a, b, t, out, n) with a weight per element.
template <class T>
void nlerp(detail::anim_nondeduced<quat_arrays<const T>> a, detail::anim_nondeduced<quat_arrays<const T>> b,
           const detail::anim_nondeduced<T>* t, quat_arrays<T> out, std::size_t n) noexcept {
    HAMILTON_ASSERT(detail::soa_distinct(a, n) && detail::soa_distinct(b, n) && detail::soa_distinct<T>(out, n));
    HAMILTON_ASSERT(detail::soa_in_place_or_disjoint<T>(out, a, n) && detail::soa_in_place_or_disjoint<T>(out, b, n));
    detail::run_quat_op<detail::quat_op::nlerp, 1>(detail::soa_arrays<T>{a, b, out}, t, n);
}

/// Pose blending at constant angular speed: out[i] = slerp(a[i], b[i], t) for i < n.
template <class T>
void slerp(const quat<T>* a, const quat<T>* b, detail::anim_nondeduced<T> t, quat<T>* out, std::size_t n) noexcept {
    HAMILTON_ASSERT(detail::aos_in_place_or_disjoint(out, a, n) && detail::aos_in_place_or_disjoint(out, b, n));
    detail::slerp_kernel<T>(detail::aos_in<T>{a}, detail::aos_in<T>{b}, detail::one_weight<T>{t},
                            detail::aos_out<T>{out}, n);
}

/// out[i] = slerp(a[i], b[i], t[i]): a weight per element. out must not overlap t.
template <class T>
void slerp(const quat<T>* a, const quat<T>* b, const detail::anim_nondeduced<T>* t, quat<T>* out,
           std::size_t n) noexcept {
    HAMILTON_ASSERT(detail::aos_in_place_or_disjoint(out, a, n) && detail::aos_in_place_or_disjoint(out, b, n));
    HAMILTON_ASSERT(!detail::ranges_overlap(out, n, t, n));
    detail::slerp_kernel<T>(detail::aos_in<T>{a}, detail::aos_in<T>{b}, detail::weights<T>{t},
                            detail::aos_out<T>{out}, n);
}

/// The structure-of-arrays form of slerp(a, b, t, out, n).
template <class T>
void slerp(detail::anim_nondeduced<quat_arrays<const T>> a, detail::anim_nondeduced<quat_arrays<const T>> b,
           detail::anim_nondeduced<T> t, quat_arrays<T> out, std::size_t n) noexcept {
    HAMILTON_ASSERT(detail::soa_distinct(a, n) && detail::soa_distinct(b, n) && detail::soa_distinct<T>(out, n));
    HAMILTON_ASSERT(detail::soa_in_place_or_disjoint<T>(out, a, n) && detail::soa_in_place_or_disjoint<T>(out, b, n));
    detail::slerp_kernel<T>(detail::soa_in<T>{a}, detail::soa_in<T>{b}, detail::one_weight<T>{t},
                            detail::soa_out<T>{out}, n);
}

/// The structure-of-arrays form of slerp(a, b, t, out, n) with a weight per element.
template <class T>
void slerp(detail::anim_nondeduced<quat_arrays<const T>> a, detail::anim_nondeduced<quat_arrays<const T>> b,
           const detail::anim_nondeduced<T>* t, quat_arrays<T> out, std::size_t n) noexcept {
    HAMILTON_ASSERT(detail::soa_distinct(a, n) && detail::soa_distinct(b, n) && detail::soa_distinct<T>(out, n));
    HAMILTON_ASSERT(detail::soa_in_place_or_disjoint<T>(out, a, n) && detail::soa_in_place_or_disjoint<T>(out, b, n));
    detail::slerp_kernel<T>(detail::soa_in<T>{a}, detail::soa_in<T>{b}, detail::weights<T>{t},
                            detail::soa_out<T>{out}, n);
}

// Skinning palettes: bone i's rotation q[i] (any non-zero q: to_mat3 divides by |q|²),
// translation t[i] and optional scale, as the matrix M = [R S | t] with R = to_mat3(q[i]) and
// S = diag(scale): column j of R times scale_j, one rounding per entry, so the same bits as
// to_mat3(q[i]) with each column scaled (and, without scale, as to_mat4(q[i], t[i])). The output
// must not overlap the inputs.

/// out[i] = to_mat4(q[i], t[i]) for i < n: column-major 4×4 (glm::mat4's and a GLSL mat4's layout).
template <class T>
void to_mat4(const quat<T>* q, const vec3<T>* t, mat4<T>* out, std::size_t n) noexcept {
    HAMILTON_ASSERT(!detail::ranges_overlap(out, n, q, n) && !detail::ranges_overlap(out, n, t, n));
    detail::palette<detail::palette_scale::none, detail::palette_layout::mat4_columns, T>(q, t, nullptr, nullptr, out, n);
}

/// As to_mat4(q, t, out, n) with a uniform scale per bone: R * scale[i], then t[i].
template <class T>
void to_mat4(const quat<T>* q, const vec3<T>* t, const detail::anim_nondeduced<T>* scale, mat4<T>* out,
             std::size_t n) noexcept {
    HAMILTON_ASSERT(!detail::ranges_overlap(out, n, q, n) && !detail::ranges_overlap(out, n, t, n) &&
                    !detail::ranges_overlap(out, n, scale, n));
    detail::palette<detail::palette_scale::uniform, detail::palette_layout::mat4_columns, T>(q, t, scale,  nullptr, out, n);
}

/// As to_mat4(q, t, out, n) with a per-axis scale per bone: R * diag(scale[i]), then t[i].
template <class T>
void to_mat4(const quat<T>* q, const vec3<T>* t, const detail::anim_nondeduced<vec3<T>>* scale, mat4<T>* out,
             std::size_t n) noexcept {
    HAMILTON_ASSERT(!detail::ranges_overlap(out, n, q, n) && !detail::ranges_overlap(out, n, t, n) &&
                    !detail::ranges_overlap(out, n, scale, n));
    detail::palette<detail::palette_scale::per_axis, detail::palette_layout::mat4_columns, T>(q, t, nullptr, scale, out, n);
}

/// The 3×4 row-major palette a GPU skinning buffer takes (three vec4 rows per bone, as a std140 or
/// std430 `vec4 rows[3]` or an HLSL float3x4; the constant bottom row 0 0 0 1 left out):
/// out[12 i + 4 r + c] = M(r, c) of [to_mat3(q[i]) | t[i]], c = 3 the translation. out holds 12 n T.
template <class T>
void to_rows3x4(const quat<T>* q, const vec3<T>* t, T* out, std::size_t n) noexcept {
    HAMILTON_ASSERT(!detail::ranges_overlap(out, 12 * n, q, n) && !detail::ranges_overlap(out, 12 * n, t, n));
    detail::palette<detail::palette_scale::none, detail::palette_layout::rows3x4, T>(q, t, nullptr, nullptr, out, n);
}

/// to_rows3x4(q, t, out, n) with a uniform scale per bone: [R * scale[i] | t[i]].
template <class T>
void to_rows3x4(const quat<T>* q, const vec3<T>* t, const detail::anim_nondeduced<T>* scale, T* out,
                std::size_t n) noexcept {
    HAMILTON_ASSERT(!detail::ranges_overlap(out, 12 * n, q, n) && !detail::ranges_overlap(out, 12 * n, t, n) &&
                    !detail::ranges_overlap(out, 12 * n, scale, n));
    detail::palette<detail::palette_scale::uniform, detail::palette_layout::rows3x4, T>(q, t, scale, nullptr, out, n);
}

/// to_rows3x4(q, t, out, n) with a per-axis scale per bone: [R * diag(scale[i]) | t[i]].
template <class T>
void to_rows3x4(const quat<T>* q, const vec3<T>* t, const detail::anim_nondeduced<vec3<T>>* scale, T* out,
                std::size_t n) noexcept {
    HAMILTON_ASSERT(!detail::ranges_overlap(out, 12 * n, q, n) && !detail::ranges_overlap(out, 12 * n, t, n) &&
                    !detail::ranges_overlap(out, 12 * n, scale, n));
    detail::palette<detail::palette_scale::per_axis, detail::palette_layout::rows3x4, T>(q, t, nullptr, scale, out, n);
}

/// out[i] = rotate(unit_q[i], in[i]) for i < n in the structure-of-arrays layout: quaternion i is
/// {q.x[i], q.y[i], q.z[i], q.w[i]}, point i is (in_x[i], in_y[i], in_z[i]). The same bits as the
/// array-of-structs rotate(unit_q, in, out, n). Each output array may be its input array (in place);
/// otherwise an output overlaps no input; the arrays of one side are distinct.
template <class T>
void rotate(detail::anim_nondeduced<quat_arrays<const T>> unit_q, const T* in_x, const T* in_y, const T* in_z,
            T* out_x, T* out_y, T* out_z, std::size_t n) noexcept {
    HAMILTON_ASSERT(detail::soa_distinct(unit_q, n));
    HAMILTON_ASSERT(detail::soa_pairs_aliasing_ok(unit_q, in_x, in_y, in_z, out_x, out_y, out_z, n));
    detail::rotate_pairs_soa<T>(unit_q, in_x, in_y, in_z, out_x, out_y, out_z, n);
}

}  // namespace hamilton
