// SPDX-License-Identifier: MIT
// Internal: the machinery behind glm.hpp: element-by-element matrix copies. Includes only the GLM
// headers glm.hpp includes.
#pragma once

#include <cstddef>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

namespace hamilton::detail {

// Copies an N×N column-major matrix element by element: hamilton m(row, col) <-> glm g[col][row].
template <glm::length_t N, class T, glm::qualifier Q, class M>
void copy_to_glm(glm::mat<N, N, T, Q>& g, const M& m) noexcept {
    for (glm::length_t c = 0; c < N; ++c)
        for (glm::length_t r = 0; r < N; ++r) g[c][r] = m(static_cast<std::size_t>(r), static_cast<std::size_t>(c));
}
template <glm::length_t N, class T, glm::qualifier Q, class M>
void copy_from_glm(M& m, const glm::mat<N, N, T, Q>& g) noexcept {
    for (glm::length_t c = 0; c < N; ++c)
        for (glm::length_t r = 0; r < N; ++r) m(static_cast<std::size_t>(r), static_cast<std::size_t>(c)) = g[c][r];
}

}  // namespace hamilton::detail
