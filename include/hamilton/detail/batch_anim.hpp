// SPDX-License-Identifier: MIT
// Internal: the kernels of batch.hpp's animation and skinning functions (pose blending, compose,
// normalize, skinning palettes, pairs in the structure-of-arrays layout).
//
// Every kernel computes, per element, the same expressions as the single-element function it
// mirrors, so its results are the same bits (where the compiler does not contract a * b + c
// differently in the two loops). Those functions have a fast path for the common case (|q|² in
// squares_in_range) and an out-of-line cold path for the rest. The kernels run the fast path
// branch-free over blocks of batch_block elements into a local buffer, OR together "this element
// needed the cold path", and then either copy the block out or recompute it element by element with
// the single-element function. So the hot loop has no branch and no call (it vectorizes at -O2 and
// at -O3 -march=native), the rare block with a degenerate element gets the documented answer, and,
// since nothing is written until the block has been read, out == in (in place) needs no second
// kernel and no __restrict. Included by batch.hpp after its own internals (ranges_overlap,
// rotate_pair) and its quat_arrays view.
#pragma once

#include <cstddef>
#include <cstdint>

#include "../interpolation.hpp"
#include "../mat3.hpp"
#include "../mat4.hpp"
#include "../quat.hpp"
#include "../rotation.hpp"
#include "../vec3.hpp"
#include "config.hpp"

#if defined(__SSE2__) || defined(_M_X64)
#include <immintrin.h>  // sqrt of a block only (see sqrt_block)
#endif

#if defined(__GNUC__) || defined(__clang__)
#define HAMILTON_DETAIL_ANIM_NOINLINE __attribute__((noinline))
#elif defined(_MSC_VER)
#define HAMILTON_DETAIL_ANIM_NOINLINE __declspec(noinline)
#else
#define HAMILTON_DETAIL_ANIM_NOINLINE
#endif
// As batch.hpp's pairs kernels: g++ compiles rotate_pair without contraction (see rotate_pair).
#if defined(__GNUC__) && !defined(__clang__)
#define HAMILTON_DETAIL_ANIM_NO_CONTRACT __attribute__((optimize("fp-contract=off")))
#else
#define HAMILTON_DETAIL_ANIM_NO_CONTRACT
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

inline constexpr std::size_t anim_block = 16;

// !squares_in_range(n) without a branch (both compares evaluated), so the loop stays vectorizable.
template <class T>
constexpr unsigned out_of_range(T n) noexcept {
    return static_cast<unsigned>(!(n >= T(4) / (square_range<T>::limit * square_range<T>::limit))) |
           static_cast<unsigned>(!(n <= square_range<T>::limit * square_range<T>::limit));
}

// v[j] = std::sqrt(v[j]) for the anim_block values of v. std::sqrt is a library call that may set
// errno, which keeps g++ and clang 14 from vectorizing it unless the user passes -fno-math-errno;
// the vector instructions are correctly rounded like it, so the results are the same bits.
template <class T>
inline void sqrt_block(T* v) noexcept {
#if defined(__SSE2__) || defined(_M_X64)
    if constexpr (std::is_same_v<T, float>) {
#if defined(__AVX__)
        for (std::size_t k = 0; k < anim_block; k += 8) _mm256_storeu_ps(v + k, _mm256_sqrt_ps(_mm256_loadu_ps(v + k)));
#else
        for (std::size_t k = 0; k < anim_block; k += 4) _mm_storeu_ps(v + k, _mm_sqrt_ps(_mm_loadu_ps(v + k)));
#endif
        return;
    } else if constexpr (std::is_same_v<T, double>) {
#if defined(__AVX__)
        for (std::size_t k = 0; k < anim_block; k += 4) _mm256_storeu_pd(v + k, _mm256_sqrt_pd(_mm256_loadu_pd(v + k)));
#else
        for (std::size_t k = 0; k < anim_block; k += 2) _mm_storeu_pd(v + k, _mm_sqrt_pd(_mm_loadu_pd(v + k)));
#endif
        return;
    }
#endif
    for (std::size_t j = 0; j < anim_block; ++j) v[j] = std::sqrt(v[j]);
}

// The block driver. Op has K (components of one result), block(i, r) computing elements
// [i, i + anim_block) into the local structure of arrays r and returning non-zero when one of them
// needs the cold path, store(i, r, j) writing element i from r[.][j], and cold(i) computing and
// writing element i with the single-element function. Loops over j with fixed bounds and local
// outputs are what both compilers vectorize at -O2 (no aliasing to prove), and nothing is stored
// until the whole block has been read, so an output may be an input.
template <class T, class Op>
HAMILTON_DETAIL_ANIM_NOINLINE void map_blocks(const Op op, std::size_t n) noexcept {
    std::size_t i = 0;
    for (const std::size_t bulk = n & ~(anim_block - 1); i < bulk; i += anim_block) {
        T r[Op::K][anim_block];
        if (op.block(i, r) == 0) {
            for (std::size_t j = 0; j < anim_block; ++j) op.store(i + j, r, j);
        } else {
            for (std::size_t j = 0; j < anim_block; ++j) op.cold(i + j);
        }
    }
    for (; i < n; ++i) op.cold(i);
}

// r[0..3][j] = normalize(r[0..3][j])'s fast path (q / sqrt(|q|²)); returns the cold-path flags.
template <class T>
inline unsigned normalize_block(T (&r)[4][anim_block]) noexcept {
    T len[anim_block];
    unsigned bad = 0;
    for (std::size_t j = 0; j < anim_block; ++j) {
        len[j] = length_squared(quat<T>{r[0][j], r[1][j], r[2][j], r[3][j]});
        bad |= out_of_range(len[j]);
    }
    sqrt_block(len);
    for (std::size_t j = 0; j < anim_block; ++j) {
        r[0][j] = r[0][j] / len[j];
        r[1][j] = r[1][j] / len[j];
        r[2][j] = r[2][j] / len[j];
        r[3][j] = r[3][j] / len[j];
    }
    return bad;
}

template <class T>
inline void put(T (&r)[4][anim_block], std::size_t j, const quat<T>& q) noexcept {
    r[0][j] = q.x;
    r[1][j] = q.y;
    r[2][j] = q.z;
    r[3][j] = q.w;
}
template <class T>
inline quat<T> get(const T (&r)[4][anim_block], std::size_t j) noexcept {
    return {r[0][j], r[1][j], r[2][j], r[3][j]};
}

template <class T, class In, class Out>
struct normalize_op {
    static constexpr std::size_t K = 4;
    In in;
    Out out;
    unsigned block(std::size_t i, T (&r)[4][anim_block]) const noexcept {
        for (std::size_t j = 0; j < anim_block; ++j) put(r, j, in(i + j));
        return normalize_block(r);
    }
    void store(std::size_t i, const T (&r)[4][anim_block], std::size_t j) const noexcept { out(i, get(r, j)); }
    void cold(std::size_t i) const noexcept { out(i, normalize(in(i))); }
};

template <class T, class A, class B, class Out>
struct compose_op {
    static constexpr std::size_t K = 4;
    A a;
    B b;
    Out out;
    unsigned block(std::size_t i, T (&r)[4][anim_block]) const noexcept {
        for (std::size_t j = 0; j < anim_block; ++j) put(r, j, a(i + j) * b(i + j));
        return 0;
    }
    void store(std::size_t i, const T (&r)[4][anim_block], std::size_t j) const noexcept { out(i, get(r, j)); }
    void cold(std::size_t i) const noexcept { out(i, a(i) * b(i)); }
};

// nlerp(): the blend (1 - t) a + t b' (b' = the sign of b nearest a, as detail::align), normalized.
template <class T, class A, class B, class W, class Out>
struct nlerp_op {
    static constexpr std::size_t K = 4;
    A a;
    B b;
    W t;
    Out out;
    unsigned block(std::size_t i, T (&r)[4][anim_block]) const noexcept {
        for (std::size_t j = 0; j < anim_block; ++j) {
            const quat<T> p = a(i + j), q = b(i + j);
            const T s = t(i + j);
            put(r, j, (T(1) - s) * p + s * (dot(p, q) < T(0) ? -q : q));
        }
        return normalize_block(r);
    }
    void store(std::size_t i, const T (&r)[4][anim_block], std::size_t j) const noexcept { out(i, get(r, j)); }
    void cold(std::size_t i) const noexcept { out(i, nlerp(a(i), b(i), t(i))); }
};

// A skinning palette entry: column j of to_mat3(q) times scale_j, translation t, in one of two
// layouts. The scale is none, uniform (one T) or per axis (a vec3).
enum class palette_scale { none, uniform, per_axis };
enum class palette_layout { mat4_columns, rows3x4 };

template <palette_scale S, class T>
constexpr void scale_columns(mat3<T>& m, const T* uniform, const vec3<T>* axes, std::size_t i) noexcept {
    if constexpr (S == palette_scale::uniform) {
        const T s = uniform[i];
        for (T& e : m.data) e = e * s;
    } else if constexpr (S == palette_scale::per_axis) {
        const T s[3] = {axes[i].x, axes[i].y, axes[i].z};
        for (std::size_t c = 0; c < 3; ++c)
            for (std::size_t r = 0; r < 3; ++r) m.data[3 * c + r] = m.data[3 * c + r] * s[c];
    } else {
        (void)m, (void)uniform, (void)axes, (void)i;
    }
}

// Out is mat4<T> (mat4_columns) or T (rows3x4, 12 per entry).
template <palette_scale S, palette_layout L, class T, class Out>
struct palette_op {
    static constexpr std::size_t K = 12;  // the nine linear entries column-major, then t
    const quat<T>* q;
    const vec3<T>* t;
    const T* uniform;
    const vec3<T>* axes;
    Out* out;
    unsigned block(std::size_t i, T (&r)[12][anim_block]) const noexcept {
        unsigned bad = 0;
        for (std::size_t j = 0; j < anim_block; ++j) {
            const quat<T> e{q[i + j].x, q[i + j].y, q[i + j].z, q[i + j].w};
            const T n = length_squared(e);  // to_mat3's fast path: rotation_matrix(q, 2 / |q|²)
            bad |= out_of_range(n);
            mat3<T> m = rotation_matrix(e, T(2) / n);
            scale_columns<S>(m, uniform, axes, i + j);
            for (std::size_t k = 0; k < 9; ++k) r[k][j] = m.data[k];
            r[9][j] = t[i + j].x;
            r[10][j] = t[i + j].y;
            r[11][j] = t[i + j].z;
        }
        return bad;
    }
    void write(std::size_t i, const T (&e)[12]) const noexcept {
        if constexpr (L == palette_layout::mat4_columns) {
            T* d = out[i].data;
            const T v[16] = {e[0], e[1], e[2], T(0), e[3], e[4], e[5], T(0),
                             e[6], e[7], e[8], T(0), e[9], e[10], e[11], T(1)};
            for (std::size_t k = 0; k < 16; ++k) d[k] = v[k];
        } else {
            T* d = out + 12 * i;
            const T v[12] = {e[0], e[3], e[6], e[9], e[1], e[4], e[7], e[10], e[2], e[5], e[8], e[11]};
            for (std::size_t k = 0; k < 12; ++k) d[k] = v[k];
        }
    }
    void store(std::size_t i, const T (&r)[12][anim_block], std::size_t j) const noexcept {
        T e[12];
        for (std::size_t k = 0; k < 12; ++k) e[k] = r[k][j];
        write(i, e);
    }
    void cold(std::size_t i) const noexcept {
        mat3<T> m = to_mat3(q[i]);
        scale_columns<S>(m, uniform, axes, i);
        T e[12];
        for (std::size_t k = 0; k < 9; ++k) e[k] = m.data[k];
        e[9] = t[i].x;
        e[10] = t[i].y;
        e[11] = t[i].z;
        write(i, e);
    }
};

template <palette_scale S, palette_layout L, class T, class Out>
void palette(const quat<T>* q, const vec3<T>* t, const T* uniform, const vec3<T>* axes, Out* out,
             std::size_t n) noexcept {
    map_blocks<T>(palette_op<S, L, T, Out>{q, t, uniform, axes, out}, n);
}

template <class T>
quat<T> load(const quat_arrays<const T>& a, std::size_t i) noexcept {
    return {a.x[i], a.y[i], a.z[i], a.w[i]};
}
template <class T>
void store(const quat_arrays<T>& a, std::size_t i, const quat<T>& q) noexcept {
    a.x[i] = q.x;
    a.y[i] = q.y;
    a.z[i] = q.z;
    a.w[i] = q.w;
}

// Element access for the two layouts: an array of quat<T>, or a quat_arrays<const T> view.
template <class T>
struct aos_in {
    const quat<T>* p;
    // Component by component: a whole-struct copy is an aggregate load clang's vectorizer refuses.
    quat<T> operator()(std::size_t i) const noexcept { return {p[i].x, p[i].y, p[i].z, p[i].w}; }
};
template <class T>
struct soa_in {
    quat_arrays<const T> a;
    quat<T> operator()(std::size_t i) const noexcept { return load(a, i); }
};
template <class T>
struct aos_out {
    quat<T>* p;
    void operator()(std::size_t i, const quat<T>& q) const noexcept {
        p[i].x = q.x;
        p[i].y = q.y;
        p[i].z = q.z;
        p[i].w = q.w;
    }
};
template <class T>
struct soa_out {
    quat_arrays<T> a;
    void operator()(std::size_t i, const quat<T>& q) const noexcept { store(a, i, q); }
};
// A blend weight: one for every element, or one per element.
template <class T>
struct one_weight {
    T t;
    T operator()(std::size_t) const noexcept { return t; }
};
template <class T>
struct weights {
    const T* t;
    T operator()(std::size_t i) const noexcept { return t[i]; }
};

template <class T, class In, class Out>
void normalize_kernel(const In in, const Out out, std::size_t n) noexcept {
    map_blocks<T>(normalize_op<T, In, Out>{in, out}, n);
}

template <class T, class A, class B, class Out>
void compose_kernel(const A a, const B b, const Out out, std::size_t n) noexcept {
    map_blocks<T>(compose_op<T, A, B, Out>{a, b, out}, n);
}

template <class T, class A, class B, class W, class Out>
void nlerp_kernel(const A a, const B b, const W t, const Out out, std::size_t n) noexcept {
    map_blocks<T>(nlerp_op<T, A, B, W, Out>{a, b, t, out}, n);
}

// slerp() element by element: its arc angle, sine and cosine are calls into <cmath>, which no
// compiler vectorizes without -ffast-math (whose vector versions would change the results).
template <class T, class A, class B, class W, class Out>
HAMILTON_DETAIL_ANIM_NOINLINE void slerp_kernel(const A a, const B b, const W t, const Out out,
                                                std::size_t n) noexcept {
    for (std::size_t i = 0; i < n; ++i) out(i, slerp(a(i), b(i), t(i)));
}

// rotate(q[i], v[i]) with every array separate (structure of arrays): rotate_pair per element, into
// a local block first so that in place needs no second kernel.
template <class T>
HAMILTON_DETAIL_ANIM_NO_CONTRACT HAMILTON_DETAIL_ANIM_NOINLINE void rotate_pairs_soa(
    const quat_arrays<const T> q, const T* ix, const T* iy, const T* iz, T* ox, T* oy, T* oz,
    std::size_t n) noexcept {
    std::size_t i = 0;
    for (const std::size_t bulk = n & ~(anim_block - 1); i < bulk; i += anim_block) {
        T rx[anim_block], ry[anim_block], rz[anim_block];
        for (std::size_t j = 0; j < anim_block; ++j)
            rotate_pair(load(q, i + j), ix[i + j], iy[i + j], iz[i + j], rx[j], ry[j], rz[j]);
        for (std::size_t j = 0; j < anim_block; ++j) {
            ox[i + j] = rx[j];
            oy[i + j] = ry[j];
            oz[i + j] = rz[j];
        }
    }
    for (; i < n; ++i) {
        T rx, ry, rz;
        rotate_pair(load(q, i), ix[i], iy[i], iz[i], rx, ry, rz);
        ox[i] = rx;
        oy[i] = ry;
        oz[i] = rz;
    }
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
template <class T>
bool aos_in_place_or_disjoint(const quat<T>* out, const quat<T>* in, std::size_t n) noexcept {
    return out == in || !ranges_overlap(out, n, in, n);
}

}  // namespace detail
}  // namespace hamilton
