// SPDX-License-Identifier: MIT
// Internal: the machinery behind quat.hpp: the scalar-operand trait, max_abs/has_nan/nan_quat, the guarded normalize paths.
// (fwd.hpp: how it meets the public header.)
#pragma once

#include <cmath>
#include <cstring>
#include <optional>
#include <type_traits>

#include "fp.hpp"
#include "fwd.hpp"
#include "traits.hpp"
#include "vec3_impl.hpp"

namespace hamilton {

namespace detail {
template <class T>
constexpr T max_abs(const quat<T>& q) noexcept {
    T m = max_abs(q.x, q.y, q.z), n = abs(q.w);
    return is_nan(n) ? n : (n > m ? n : m);
}
template <class T>
constexpr bool has_nan(const quat<T>& q) noexcept {
    return is_nan(q.x) || is_nan(q.y) || is_nan(q.z) || is_nan(q.w);
}
template <class T>
constexpr quat<T> nan_quat() noexcept {
    return {quiet_nan<T>(), quiet_nan<T>(), quiet_nan<T>(), quiet_nan<T>()};
}
}  // namespace detail

namespace detail {
// The Hamilton product's four terms per component, t1 + t2 + t3 - t4 (section 7's order), are summed
// pairwise, (t1 + t2) + (t3 - t4), for float under clang, and left to right, GLM's order, elsewhere.
// With clang the pairwise form runs as one SSE vector product (below): 1.7-2.0x GLM's a[i] * b[i]
// loop and 1.4-1.5x its product chain in float (Zen 5), where the left-to-right scalar form was
// 0.92-1.01x. With g++ the vector form is slower (its own -O3 loop vectorizes across elements, and
// a chain of products round-trips through scalars: 0.77x), and in double the pairwise scalar form
// slows a[i] * b[i] (g++ -O2 0.81x). The pairwise sum's error bound is the smaller; each order gives
// the same bits in every path of its build (constant evaluation, the vector form, the batch kernels)
// wherever nothing contracts.
#if defined(__clang__)
template <class T>
inline constexpr bool product_pairwise = std::is_same_v<T, float>;
#else
template <class T>
inline constexpr bool product_pairwise = false;
#endif

#if defined(__GNUC__) || defined(__clang__)
// A quaternion's lanes (x, y, z, w) as one GNU vector of T (float or double).
template <class T>
struct quat_lanes_of {
    typedef T type __attribute__((vector_size(4 * sizeof(T))));
};
template <class T>
using quat_v4 = typename quat_lanes_of<T>::type;
// r = q / s lane by lane: the four correctly rounded quotients q.x / s, ..., as one packed
// division. Through a reference: returning a 32-byte vector changes the ABI without AVX (-Wpsabi).
template <class T>  // a template, so that quat need only be complete where it is used
HAMILTON_DETAIL_INLINE void quotient_lanes(const quat<T>& q, T s, quat_v4<T>& r) noexcept {
    r = quat_v4<T>{q.x, q.y, q.z, q.w} / quat_v4<T>{s, s, s, s};
}
#endif
#if defined(__clang__)
// The quaternion Q of lanes r, copied whole: {r[0], r[1], r[2], r[3]} cost clang two shuffles to
// reassemble the lanes. clang only: copied out whole, g++ 12 -O3 -march=native contracted the
// products of p / q and right_divide(p, q) differently (double: no longer the same bits), and
// folded a constant normalize to a wrong vector (normalize_lanes, below).
template <class Q, class V>
HAMILTON_DETAIL_INLINE Q quat_from_lanes(const V& r) noexcept {
    static_assert(sizeof(Q) == sizeof(V), "packed x, y, z, w");
    Q out;
    std::memcpy(static_cast<void*>(&out), &r, sizeof r);
    return out;
}
#endif

#if defined(__clang__) && defined(__SSE2__) && !defined(HAMILTON_NO_GNU_VECTORS) && defined(__has_builtin) && \
    HAMILTON_DETAIL_HAS_BIT_CAST
#if __has_builtin(__builtin_shufflevector)
#define HAMILTON_DETAIL_PRODUCT_LANES 1
#endif
#endif
#ifndef HAMILTON_DETAIL_PRODUCT_LANES
#define HAMILTON_DETAIL_PRODUCT_LANES 0
#endif
#if HAMILTON_DETAIL_PRODUCT_LANES
// The float product in lanes (x, y, z, w): each lane is the pairwise scalar expression, operand for
// operand (t - u as t + (-u), with the sign flipped on q's copy: exact), written as one expression
// so that contraction fuses it as it fuses the scalar form and the compose kernels' product_terms.
template <class Q>  // quat<float>; a template, so that quat need only be complete where it is used
HAMILTON_DETAIL_INLINE Q product_lanes(const Q& p, const Q& q) noexcept {
    typedef float v4 __attribute__((vector_size(16)));
    typedef int i4 __attribute__((vector_size(16)));
    static_assert(sizeof(Q) == sizeof(v4), "packed x, y, z, w");
    v4 a, b;  // loaded whole: built from the four components, clang assembled them in 5 shuffles
    std::memcpy(&a, &p.x, sizeof a);
    std::memcpy(&b, &q.x, sizeof b);
    const i4 neg3 = {0, 0, 0, sign_bit_mask<float>};  // the sign bit of lane w
    const v4 b3330 = __builtin_bit_cast(v4, __builtin_bit_cast(i4, __builtin_shufflevector(b, b, 3, 3, 3, 0)) ^ neg3);
    const v4 b2011 = __builtin_bit_cast(v4, __builtin_bit_cast(i4, __builtin_shufflevector(b, b, 2, 0, 1, 1)) ^ neg3);
    const v4 r = (__builtin_shufflevector(a, a, 3, 3, 3, 3) * b + __builtin_shufflevector(a, a, 0, 1, 2, 0) * b3330) +
                 (__builtin_shufflevector(a, a, 1, 2, 0, 1) * b2011 -
                  __builtin_shufflevector(a, a, 2, 0, 1, 2) * __builtin_shufflevector(b, b, 1, 2, 0, 2));
    return quat_from_lanes<Q>(r);
}
#endif
}  // namespace detail

namespace detail {
// q / s component by component: the four correctly rounded quotients q.x / s, ..., the same bits,
// as one packed division (two for double without AVX) where the compiler has GNU vector types.
// Divisions are the cost of normalize, nlerp and from_mat3, and neither compiler packs four scalar
// divisions of a quaternion into one by itself.
template <class T>
HAMILTON_DETAIL_INLINE quat<T> divided(const quat<T>& q, T s) noexcept {
#if defined(__GNUC__) || defined(__clang__)
    if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) {
        quat_v4<T> r;
        quotient_lanes(q, s, r);
#if defined(__clang__)
        return quat_from_lanes<quat<T>>(r);
#else
        return {r[0], r[1], r[2], r[3]};  // g++ does not repack the lanes (quat_from_lanes)
#endif
    } else
#endif
    {
        return {q.x / s, q.y / s, q.z / s, q.w / s};
    }
}

// try_normalize where |q|² is out of squares_in_range: NaN, zero, infinite or extreme components.
// Out of line and cold, so the common-case fast path stays small enough to inline.
template <class T>
HAMILTON_DETAIL_COLD std::optional<quat<T>> try_normalize_guarded(const quat<T>& q) noexcept {
    if (has_nan(q)) return std::nullopt;
    const T m = max_abs(q);
    if (is_zero(m)) return std::nullopt;
    if (is_inf(m)) {
        auto unit = [](T c) { return is_inf(c) ? std::copysign(T(1), c) : T(0); };
        return try_normalize_guarded(quat<T>{unit(q.x), unit(q.y), unit(q.z), unit(q.w)});
    }
    const quat<T> u = scaled(q, square_scale(m));
    return divided(u, std::sqrt(length_squared(u)));
}
// normalize where |q|² is out of squares_in_range (out of line and cold, as above).
template <class T>
HAMILTON_DETAIL_COLD quat<T> normalize_guarded(const quat<T>& q) noexcept {
    if (has_nan(q)) return nan_quat<T>();
    return try_normalize_guarded(q).value_or(quat<T>{});
}

#if defined(__clang__)
// normalize for float and double with |q|² = n given, the quotient and the cold path's result
// joined as one vector (the operations and bits of divided() and normalize_guarded()). Joined as
// quats, clang split both into the two 8-byte halves a quat<float> is returned in and put the
// common path's quotient back together after the join: two shuffles a call (Zen 5, float, 1 Ki,
// clang -O2 and -O3 -march=native: normalize 2.13 ns against 1.98). clang only: g++ does not repack
// there, and g++ 12 -O3 -march=native folded a constant normalize in this form to a wrong vector
// (double nlerp((1, 0, 0, 0), (0, 1, 0, 0), 0.5): 0.7071 in all four lanes).
template <class T>  // float or double
HAMILTON_DETAIL_INLINE quat<T> normalize_lanes(const quat<T>& q, T n) noexcept {
    quat_v4<T> r;
    if (squares_in_range(n)) {  // the common case
        quotient_lanes(q, std::sqrt(n), r);
    } else {
        const quat<T> g = normalize_guarded(q);
        std::memcpy(&r, &g, sizeof r);
    }
    return quat_from_lanes<quat<T>>(r);
}
#endif
}  // namespace detail

}  // namespace hamilton
