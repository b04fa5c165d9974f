// SPDX-License-Identifier: MIT
// Estimating a rotation from data: the weighted mean of orientations (Markley's quaternion average)
// and the rotation that best aligns two sets of vectors (Wahba's problem, Horn's quaternion method).
// Conventions as in quat.hpp. No heap: each is one pass over the data and a 4×4 symmetric
// eigen-solve (cyclic Jacobi, detail/sym_eigen4.hpp).
#pragma once

#include <cmath>
#include <cstddef>

#include "detail/fp.hpp"
#include "detail/estimation_impl.hpp"
#include "quat.hpp"
#include "rotation.hpp"
#include "vec3.hpp"

namespace hamilton {

/// The weighted mean orientation of q[0..n) (Markley et al. 2007, as scipy's Rotation.mean): the unit
/// eigenvector of the largest eigenvalue of M = Σ wᵢ qᵢ qᵢᵀ, which maximizes Σ wᵢ (qᵢ · q)², so each
/// qᵢ may have either sign. weights may be null or nullptr (all 1); weights must be >= 0 and finite: a negative,
/// infinite or NaN weight gives a NaN quaternion. qᵢ should be unit: a non-unit qᵢ counts with
/// weight wᵢ |qᵢ|² (a zero qᵢ not at all). n = 0 or all-zero weights give the identity. When the
/// largest eigenvalue is not unique (to 2^(-digits/2) of M's largest entry, e.g. two rotations a
/// half turn apart with equal weights), every unit vector of its eigenspace is a mean; the one
/// nearest the identity is returned. The result is canonical() (w >= 0). NaN in, NaN out; a sum
/// Σ wᵢ |qᵢ|² that overflows (after the weights' exact rescaling) gives NaN.
template <class T>
quat<T> average_rotation(const quat<T>* q, const detail::non_deduced_t<T>* weights_or_null, std::size_t n) noexcept {
    const detail::weight_scaling<T> ws = detail::weight_scale(weights_or_null, n);
    if (detail::is_nan(ws.a)) return detail::nan_quat<T>();
    T m[4][4] = {};
    for (std::size_t i = 0; i < n; ++i) {
        const T w = weights_or_null ? ws(weights_or_null[i]) : T(1);
        const T c[4] = {q[i].w, q[i].x, q[i].y, q[i].z};
        for (std::size_t r = 0; r < 4; ++r)
            for (std::size_t k = r; k < 4; ++k) m[r][k] += w * c[r] * c[k];
    }
    for (std::size_t r = 0; r < 4; ++r)
        for (std::size_t k = 0; k < r; ++k) m[r][k] = m[k][r];
    return detail::dominant_rotation(m);
}

/// The result of align_vectors.
template <class T>
struct alignment {
    quat<T> rotation;  ///< unit, canonical() (w >= 0)
    T rssd{0};         ///< sqrt(Σ wᵢ |aᵢ - rotate(rotation, bᵢ)|²), as scipy's rssd
};

/// The rotation R minimizing Σ wᵢ |aᵢ - R bᵢ|² (Wahba's problem in scipy's convention: rotate(R, bᵢ)
/// ≈ aᵢ, R takes b's frame to a's), by Horn's method: the dominant eigenvector of the 4×4 matrix of
/// Σ wᵢ bᵢ aᵢᵀ. Vector lengths act as weights (as in scipy); weights may be null (all 1), must be >= 0
/// and finite: a negative, infinite or NaN weight gives a NaN rotation and rssd. rssd is computed
/// from the residuals directly (no cancellation). When the optimum is not unique (n = 1, all pairs
/// collinear, all weights or vectors zero, n = 0: the top eigenvalues tie to 2^(-digits/2)) the
/// optimal rotation nearest the identity is returned, which for one pair (or parallel pairs) is the
/// shortest arc from b to a, as scipy returns for a single pair. A zero vector only adds its
/// length² to the rssd. Non-finite vectors, or products wᵢ |aᵢ| |bᵢ| whose sum overflows, give NaN.
template <class T>
alignment<T> align_vectors(const vec3<T>* a, const vec3<T>* b, const detail::non_deduced_t<T>* weights_or_null,
                           std::size_t n) noexcept {
    const detail::weight_scaling<T> ws = detail::weight_scale(weights_or_null, n);
    if (detail::is_nan(ws.a)) return {detail::nan_quat<T>(), detail::quiet_nan<T>()};
    // s[i][j] = Σ w b_i a_j (Horn's S_xy, with b the "left" and a the "right" point set).
    T s[3][3] = {};
    for (std::size_t k = 0; k < n; ++k) {
        const T w = weights_or_null ? ws(weights_or_null[k]) : T(1);
        const T bb[3] = {b[k].x * w, b[k].y * w, b[k].z * w}, aa[3] = {a[k].x, a[k].y, a[k].z};
        for (std::size_t i = 0; i < 3; ++i)
            for (std::size_t j = 0; j < 3; ++j) s[i][j] += bb[i] * aa[j];
    }
    const T sxx = s[0][0], sxy = s[0][1], sxz = s[0][2], syx = s[1][0], syy = s[1][1], syz = s[1][2],
            szx = s[2][0], szy = s[2][1], szz = s[2][2];
    // qᵀ N q = Σ w aᵢ · R(q) bᵢ for unit q = (w, x, y, z) (Horn 1987, eq. 4.20 ff.).
    const T nm[4][4] = {{sxx + syy + szz, syz - szy, szx - sxz, sxy - syx},
                        {syz - szy, sxx - syy - szz, sxy + syx, szx + sxz},
                        {szx - sxz, sxy + syx, syy - sxx - szz, syz + szy},
                        {sxy - syx, szx + sxz, syz + szy, szz - sxx - syy}};
    const quat<T> r = detail::dominant_rotation(nm);
    T sum(0);
    for (std::size_t k = 0; k < n; ++k) {
        const T w = weights_or_null ? weights_or_null[k] : T(1);
        sum += w * length_squared(a[k] - rotate(r, b[k]));
    }
    return {r, std::sqrt(sum)};
}

}  // namespace hamilton
