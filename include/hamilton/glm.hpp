// SPDX-License-Identifier: MIT
// Opt-in interop with GLM (with detail/glm_impl.hpp, the only hamilton header that includes GLM;
// hamilton.hpp does not include it). Conversions copy named fields: never GLM's quaternion constructor, whose argument order is
// w, x, y, z (storage is x, y, z, w unless GLM_FORCE_QUAT_DATA_WXYZ), so these stay right under either
// GLM storage setting. Both libraries' matrices are column-major, so element (row, col) maps to
// glm m[col][row]. Works for float, double and long double, and GLM values of any qualifier.
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "detail/glm_impl.hpp"
#include "mat3.hpp"
#include "mat4.hpp"
#include "quat.hpp"
#include "vec3.hpp"

namespace hamilton {

/// The same quaternion as a glm::qua (glm::quat for float, glm::dquat for double), field by field.
template <class T>
glm::qua<T, glm::defaultp> to_glm(const quat<T>& q) noexcept {
    glm::qua<T, glm::defaultp> g;
    g.x = q.x;
    g.y = q.y;
    g.z = q.z;
    g.w = q.w;
    return g;
}

/// The same quaternion from a glm::qua, field by field.
template <class T, glm::qualifier Q>
quat<T> from_glm(const glm::qua<T, Q>& g) noexcept {
    return {g.x, g.y, g.z, g.w};
}

/// The same vector as a glm::vec3 / glm::dvec3.
template <class T>
glm::vec<3, T, glm::defaultp> to_glm(const vec3<T>& v) noexcept {
    return {v.x, v.y, v.z};
}

/// The same vector from a glm::vec<3>.
template <class T, glm::qualifier Q>
vec3<T> from_glm(const glm::vec<3, T, Q>& v) noexcept {
    return {v.x, v.y, v.z};
}

/// The same matrix as a glm::mat3 / glm::dmat3: element (row, col) is g[col][row].
template <class T>
glm::mat<3, 3, T, glm::defaultp> to_glm(const mat3<T>& m) noexcept {
    glm::mat<3, 3, T, glm::defaultp> g;
    detail::copy_to_glm(g, m);
    return g;
}

/// The same matrix from a glm::mat<3, 3>.
template <class T, glm::qualifier Q>
mat3<T> from_glm(const glm::mat<3, 3, T, Q>& g) noexcept {
    mat3<T> m;
    detail::copy_from_glm(m, g);
    return m;
}

/// The same matrix as a glm::mat4 / glm::dmat4: element (row, col) is g[col][row].
template <class T>
glm::mat<4, 4, T, glm::defaultp> to_glm(const mat4<T>& m) noexcept {
    glm::mat<4, 4, T, glm::defaultp> g;
    detail::copy_to_glm(g, m);
    return g;
}

/// The same matrix from a glm::mat<4, 4> (any bottom row: nothing is assumed affine).
template <class T, glm::qualifier Q>
mat4<T> from_glm(const glm::mat<4, 4, T, Q>& g) noexcept {
    mat4<T> m;
    detail::copy_from_glm(m, g);
    return m;
}

}  // namespace hamilton
