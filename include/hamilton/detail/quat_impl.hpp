// SPDX-License-Identifier: MIT
// Internal: the machinery behind quat.hpp: the scalar-operand trait, max_abs/has_nan/nan_quat, the guarded normalize paths.
// (fwd.hpp: how it meets the public header.)
#pragma once

#include <cmath>
#include <cstdint>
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
// q / s component by component: the four correctly rounded quotients q.x / s, ..., the same bits,
// as one packed division (two for double without AVX) where the compiler has GNU vector types.
// Divisions are the cost of normalize, nlerp and from_mat3, and neither compiler packs four scalar
// divisions of a quaternion into one by itself.
template <class T>
HAMILTON_DETAIL_INLINE quat<T> divided(const quat<T>& q, T s) noexcept {
#if defined(__GNUC__) || defined(__clang__)
    if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) {
        typedef T v4 __attribute__((vector_size(4 * sizeof(T))));
        const v4 r = v4{q.x, q.y, q.z, q.w} / v4{s, s, s, s};
        return {r[0], r[1], r[2], r[3]};
    } else
#endif
    {
        return {q.x / s, q.y / s, q.z / s, q.w / s};
    }
}

// k ? a : b for T or quat<T>, chosen by masking the bits (no branch: where k varies from element to
// element a branch mispredicts half the time, and g++ turns a floating-point ?: into one).
template <class T>
HAMILTON_DETAIL_INLINE T select_bits(bool k, T a, T b) noexcept {
#if HAMILTON_DETAIL_HAS_BIT_CAST
    if constexpr (fp_format<T> == 1 || fp_format<T> == 2) {
        using U = std::conditional_t<fp_format<T> == 1, std::uint32_t, std::uint64_t>;
        const U mask = U(0) - U(k);
        return __builtin_bit_cast(T, (__builtin_bit_cast(U, a) & mask) | (__builtin_bit_cast(U, b) & ~mask));
    } else
#endif
    {
        return k ? a : b;
    }
}
template <class T>
HAMILTON_DETAIL_INLINE quat<T> select_bits(bool k, const quat<T>& a, const quat<T>& b) noexcept {
#if (defined(__GNUC__) || defined(__clang__)) && HAMILTON_DETAIL_HAS_BIT_CAST
    if constexpr (fp_format<T> == 1 || fp_format<T> == 2) {
        using U = std::conditional_t<fp_format<T> == 1, std::uint32_t, std::uint64_t>;
        typedef T v4 __attribute__((vector_size(4 * sizeof(T))));
        typedef U u4 __attribute__((vector_size(4 * sizeof(T))));
        const U k_mask = U(0) - U(k);
        const u4 mask = {k_mask, k_mask, k_mask, k_mask};
        const u4 r = (__builtin_bit_cast(u4, v4{a.x, a.y, a.z, a.w}) & mask) |
                     (__builtin_bit_cast(u4, v4{b.x, b.y, b.z, b.w}) & ~mask);
        const v4 f = __builtin_bit_cast(v4, r);
        return {f[0], f[1], f[2], f[3]};
    } else
#endif
    {
        return {select_bits(k, a.x, b.x), select_bits(k, a.y, b.y), select_bits(k, a.z, b.z), select_bits(k, a.w, b.w)};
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
}  // namespace detail

}  // namespace hamilton
