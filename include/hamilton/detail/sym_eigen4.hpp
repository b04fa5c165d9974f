// SPDX-License-Identifier: MIT
// Internal: eigenvalues and eigenvectors of a real symmetric 4×4 matrix by the cyclic Jacobi method,
// for the estimation functions (average_rotation, align_vectors). No heap, no dependency.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>

#include "fp.hpp"

namespace hamilton::detail {

/// The eigen-decomposition A = V diag(values) V^T of a symmetric 4×4 matrix: values in descending
/// order, vectors[k] the unit eigenvector of values[k] (so the rows of `vectors` are V's columns).
template <class T>
struct sym_eigen4_result {
    T values[4];
    T vectors[4][4];
};

// Cyclic Jacobi (Golub and Van Loan, section 8.5): each rotation zeroes one off-diagonal pair, with
// t = tan of the rotation angle taken as the smaller root, t = sgn(θ) / (|θ| + sqrt(θ² + 1)),
// θ = (a_qq - a_pp) / (2 a_pq), so |angle| <= π/4 and the diagonal converges to the eigenvalues
// in their natural pairing. Converges quadratically; a 4×4 needs 4 to 6 sweeps in double. The
// matrix is first scaled by a power of two (exact) so its largest entry is near 1: no product in a
// sweep overflows or underflows. An entry is dropped once it is below ε/2 of its two diagonal
// neighbours' magnitudes (it can no longer change them), or exactly zero. Only the upper triangle
// of `a` is read. A NaN or infinite entry gives all-NaN values and vectors.
template <class T>
sym_eigen4_result<T> sym_eigen4(const T (&a_in)[4][4]) noexcept {
    sym_eigen4_result<T> r{};
    T a[4][4];
    T m(0);
    bool bad = false;
    for (std::size_t i = 0; i < 4; ++i)
        for (std::size_t j = i; j < 4; ++j) {
            const T e = a_in[i][j];
            if (is_nan(e) || is_inf(e)) bad = true;
            if (abs(e) > m) m = abs(e);
        }
    if (bad) {
        for (std::size_t i = 0; i < 4; ++i) {
            r.values[i] = quiet_nan<T>();
            for (std::size_t j = 0; j < 4; ++j) r.vectors[i][j] = quiet_nan<T>();
        }
        return r;
    }
    // Exact power-of-two scaling: the largest entry into [1, 2), or no scaling for the zero matrix.
    const int e = m > T(0) ? std::ilogb(m) : 0;
    for (std::size_t i = 0; i < 4; ++i)
        for (std::size_t j = i; j < 4; ++j) a[i][j] = a[j][i] = std::ldexp(a_in[i][j], -e);
    T v[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};  // v[row][col], columns = vectors

    const T half_eps = std::numeric_limits<T>::epsilon() / T(2);
    for (int sweep = 0; sweep < 64; ++sweep) {
        bool rotated = false;
        for (std::size_t p = 0; p < 3; ++p)
            for (std::size_t q = p + 1; q < 4; ++q) {
                const T apq = a[p][q];
                if (is_zero(apq)) continue;
                if (abs(apq) <= half_eps * abs(a[p][p]) && abs(apq) <= half_eps * abs(a[q][q])) {
                    a[p][q] = a[q][p] = T(0);
                    continue;
                }
                rotated = true;
                const T theta = (a[q][q] - a[p][p]) / (T(2) * apq);
                // For huge θ, θ² overflows: t = 1 / (2θ) to rounding there.
                const T t = abs(theta) > T(1) / half_eps
                                ? T(1) / (T(2) * theta)
                                : (theta >= T(0) ? T(1) : T(-1)) / (abs(theta) + std::sqrt(theta * theta + T(1)));
                const T c = T(1) / std::sqrt(t * t + T(1));
                const T s = t * c;
                const T tau = s / (T(1) + c);
                // The diagonal update in the form a_pp - t a_pq, a_qq + t a_pq (exact zeroing of a_pq).
                a[p][p] -= t * apq;
                a[q][q] += t * apq;
                a[p][q] = a[q][p] = T(0);
                for (std::size_t k = 0; k < 4; ++k) {
                    if (k == p || k == q) continue;
                    const T akp = a[k][p], akq = a[k][q];
                    a[k][p] = a[p][k] = akp - s * (akq + tau * akp);
                    a[k][q] = a[q][k] = akq + s * (akp - tau * akq);
                }
                for (std::size_t k = 0; k < 4; ++k) {
                    const T vkp = v[k][p], vkq = v[k][q];
                    v[k][p] = vkp - s * (vkq + tau * vkp);
                    v[k][q] = vkq + s * (vkp - tau * vkq);
                }
            }
        if (!rotated) break;
    }
    // Descending order; a stable insertion sort, so equal eigenvalues keep the column order of the
    // rotations (for a matrix that is already diagonal, the order of the coordinates).
    std::size_t order[4] = {0, 1, 2, 3};
    for (std::size_t i = 1; i < 4; ++i)
        for (std::size_t j = i; j > 0 && a[order[j]][order[j]] > a[order[j - 1]][order[j - 1]]; --j) {
            const std::size_t tmp = order[j];
            order[j] = order[j - 1];
            order[j - 1] = tmp;
        }
    for (std::size_t k = 0; k < 4; ++k) {
        const std::size_t c = order[k];
        r.values[k] = std::ldexp(a[c][c], e);
        for (std::size_t i = 0; i < 4; ++i) r.vectors[k][i] = v[i][c];
    }
    return r;
}

}  // namespace hamilton::detail
