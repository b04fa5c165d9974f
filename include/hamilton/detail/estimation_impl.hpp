// SPDX-License-Identifier: MIT
// Internal: shared steps of average_rotation and align_vectors (estimation.hpp): weight checks and
// the dominant unit eigenvector of a symmetric 4×4 matrix with the stated tie rule.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>

#include "../quat.hpp"
#include "../rotation.hpp"
#include "fp.hpp"
#include "sym_eigen4.hpp"

namespace hamilton::detail {

// T in a non-deduced context, so a weights argument of nullptr (or of another pointer type that
// converts) does not take part in deducing T (C++20's std::type_identity_t).
template <class T>
struct non_deduced {
    using type = T;
};
template <class T>
using non_deduced_t = typename non_deduced<T>::type;

// Two powers of two whose product brings the largest weight into [1/2, 1) (1 and 1 for null or
// all-zero weights), or NaN when a weight is negative, infinite or NaN. Weights only matter
// relatively, so the exact rescaling keeps huge weights from overflowing the sums and subnormal
// ones from underflowing; two factors, because 2^-ilogb of a subnormal weight is itself out of range.
template <class T>
struct weight_scaling {
    T a, b;
    constexpr T operator()(T w) const noexcept { return barrier(w * a) * b; }  // never w · (a b): subnormal
};
template <class T>
weight_scaling<T> weight_scale(const T* weights, std::size_t n) noexcept {
    if (weights == nullptr) return {T(1), T(1)};
    T m(0);
    for (std::size_t i = 0; i < n; ++i) {
        const T w = weights[i];
        if (is_nan(w) || w < T(0) || is_inf(w)) return {quiet_nan<T>(), quiet_nan<T>()};
        if (w > m) m = w;
    }
    if (!greater(m, T(0))) return {T(1), T(1)};
    const int e = -(std::ilogb(m) + 1);
    return {std::ldexp(T(1), e / 2), std::ldexp(T(1), e - e / 2)};
}

// The relative gap below which two eigenvalues of the estimation matrices count as tied:
// 2^(-digits/2) (float 2.4e-4, double 1.5e-8) of the largest matrix entry. Rounding in the sums
// and in Jacobi leaves exactly tied eigenvalues a few ε · n apart, far below this.
template <class T>
inline constexpr T tie_tolerance = pow2<T>(-std::numeric_limits<T>::digits / 2);

// The quaternion of the dominant eigenvector of the symmetric m, indexed w, x, y, z. When
// eigenvalues tie with the largest (within tie_tolerance of m's largest entry), every unit vector of
// their eigenspace is optimal; the one returned is the one nearest the identity: the normalized
// projection of (w = 1) onto that space (the first eigenvector if the identity is orthogonal to it).
// The result is canonical() (w >= 0). A non-finite m gives NaN.
template <class T>
quat<T> dominant_rotation(const T (&m)[4][4]) noexcept {
    const sym_eigen4_result<T> e = sym_eigen4(m);
    if (is_nan(e.values[0])) return nan_quat<T>();
    T largest(0);
    for (std::size_t i = 0; i < 4; ++i)
        for (std::size_t j = 0; j < 4; ++j) largest = abs(m[i][j]) > largest ? abs(m[i][j]) : largest;
    const T tol = tie_tolerance<T> * largest;
    auto vec = [&e](std::size_t k) {
        return quat<T>{e.vectors[k][1], e.vectors[k][2], e.vectors[k][3], e.vectors[k][0]};
    };
    quat<T> q = vec(0);
    if (e.values[0] - e.values[1] <= tol) {
        quat<T> p{0, 0, 0, 0};
        for (std::size_t k = 0; k < 4; ++k)
            if (e.values[0] - e.values[k] <= tol) p += e.vectors[k][0] * vec(k);
        q = try_normalize(p).value_or(q);
    }
    return hamilton::canonical(q);
}

}  // namespace hamilton::detail
