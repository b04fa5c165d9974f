// SPDX-License-Identifier: MIT
// Internal: the machinery behind quat.hpp: the scalar-operand trait, max_abs/has_nan/nan_quat, the guarded normalize paths.
// (fwd.hpp: how it meets the public header.)
#pragma once

#include <cmath>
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
