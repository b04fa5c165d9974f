// SPDX-License-Identifier: MIT
// Splitting an affine 4×4 matrix into translation, rotation and scale, m = T · R · S, and building
// it back. Conventions as in quat.hpp and mat4.hpp (column-major, column vectors, m * p).
#pragma once

#include <cmath>
#include <limits>
#include <optional>

#include "detail/decompose_impl.hpp"
#include "detail/fp.hpp"
#include "detail/traits.hpp"
#include "mat3.hpp"
#include "mat4.hpp"
#include "quat.hpp"
#include "rotation.hpp"
#include "vec3.hpp"

namespace hamilton {

/// A transform as translation, rotation and per-axis scale: m = T · R · S, scale applied first.
template <class T>
struct trs {
    vec3<T> translation{};          ///< applied last
    quat<T> rotation{};             ///< unit, w >= 0
    vec3<T> scale{T(1), T(1), T(1)};  ///< at most scale.x negative (a reflection), see try_decompose_trs
};

/// The matrix T · R · S of p: translate(p.translation) * to_mat3(p.rotation) * diag(p.scale).
template <class T>
constexpr mat4<T> to_mat4(const trs<T>& p) noexcept {
    const mat3<T> r = to_mat3(p.rotation);
    return mat4<T>(mat3<T>{r.column(0) * p.scale.x, r.column(1) * p.scale.y, r.column(2) * p.scale.z},
                   p.translation);
}

/// m as T · R · S, or nothing when m is not such a product. translation = m's last column; scale =
/// the lengths of the linear part's columns, rotation = the rotation of the normalized columns
/// (Shepperd, w >= 0). A reflection (det < 0) is carried by scale.x alone, negative, and its column
/// negated, so R is always proper. nullopt for: a non-finite entry; a bottom row other than exactly
/// 0 0 0 1 (projective; affine products keep it exact); a zero column or a column length that
/// overflows (singular or unrepresentable); axes whose normalized dot product exceeds
/// tolerance_cos in magnitude (shear, including the shear a non-uniform parent scale gives a rotated
/// child). Any scale magnitude from the smallest subnormal up works: columns are normalized with exact
/// rescaling. With the default tolerance, m built from T · R · S in T decomposes to within a few
/// ulps of the parts (scale signs: see above). tolerance_cos of any arithmetic type.
template <class T, class S = T, detail::if_arithmetic<S> = 0>
std::optional<trs<T>> try_decompose_trs(const mat4<T>& m,
                                        S tolerance_cos_any = static_cast<S>(detail::trs_tolerance<T>)) noexcept {
    const T tolerance_cos = static_cast<T>(tolerance_cos_any);
    for (T e : m.data)
        if (detail::is_nan(e) || detail::is_inf(e)) return std::nullopt;
    if (!detail::equal(m(3, 0), T(0)) || !detail::equal(m(3, 1), T(0)) || !detail::equal(m(3, 2), T(0)) ||
        !detail::equal(m(3, 3), T(1)))
        return std::nullopt;
    const mat3<T> l = m.linear();
    vec3<T> u[3];
    T s[3];
    for (std::size_t c = 0; c < 3; ++c) {
        const vec3<T> col = l.column(c);
        s[c] = length(col);
        if (!detail::greater(s[c], T(0)) || detail::is_inf(s[c])) return std::nullopt;
        u[c] = normalize(col);
    }
    if (!(detail::less_equal(detail::abs(dot(u[0], u[1])), tolerance_cos) &&
          detail::less_equal(detail::abs(dot(u[0], u[2])), tolerance_cos) &&
          detail::less_equal(detail::abs(dot(u[1], u[2])), tolerance_cos)))
        return std::nullopt;
    if (dot(u[0], cross(u[1], u[2])) < T(0)) {
        u[0] = -u[0];
        s[0] = -s[0];
    }
    const std::optional<quat<T>> r = try_from_mat3(mat3<T>{u[0], u[1], u[2]});
    if (!r) return std::nullopt;
    return trs<T>{m.translation(), *r, vec3<T>{s[0], s[1], s[2]}};
}

}  // namespace hamilton
