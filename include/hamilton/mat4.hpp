// SPDX-License-Identifier: MIT
// mat4<T>: a 4×4 matrix stored column-major like GLM and OpenGL; m(row, col) reads an element.
// Default-constructed = identity. hamilton only builds and applies rigid transforms with it.
#pragma once

#include <cstddef>

#include "detail/fp.hpp"
#include "mat3.hpp"
#include "vec3.hpp"

namespace hamilton {

template <class T>
struct mat4 {
    static_assert(detail::is_real_v<T>, "hamilton::mat4<T> needs T = float, double or long double");
    using value_type = T;

    /// Column-major: data[col * 4 + row]. Same layout as glm::mat4 and a GLSL mat4 upload.
    T data[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

    constexpr mat4() noexcept = default;
    /// The affine transform with linear part m and translation t (bottom row 0 0 0 1).
    constexpr explicit mat4(const mat3<T>& m, const vec3<T>& t = {}) noexcept
        : data{m.data[0], m.data[1], m.data[2], 0, m.data[3], m.data[4], m.data[5], 0,
               m.data[6], m.data[7], m.data[8], 0, t.x,       t.y,       t.z,       1} {}

    /// Converts between precisions (explicit: it may round).
    template <class U>
    constexpr explicit mat4(const mat4<U>& m) noexcept : data{} {
        for (std::size_t i = 0; i < 16; ++i) data[i] = static_cast<T>(m.data[i]);
    }

    constexpr T& operator()(std::size_t row, std::size_t col) noexcept { return data[col * 4 + row]; }
    constexpr const T& operator()(std::size_t row, std::size_t col) const noexcept { return data[col * 4 + row]; }

    /// The upper-left 3×3 block.
    constexpr mat3<T> linear() const noexcept {
        return {vec3<T>{data[0], data[1], data[2]}, vec3<T>{data[4], data[5], data[6]},
                vec3<T>{data[8], data[9], data[10]}};
    }
    /// The translation column.
    constexpr vec3<T> translation() const noexcept { return {data[12], data[13], data[14]}; }

    friend constexpr mat4 operator*(const mat4& a, const mat4& b) noexcept {
        mat4 r;
        for (std::size_t c = 0; c < 4; ++c)
            for (std::size_t row = 0; row < 4; ++row) {
                T s(0);
                for (std::size_t k = 0; k < 4; ++k) s += a(row, k) * b(k, c);
                r(row, c) = s;
            }
        return r;
    }
    friend constexpr bool operator==(const mat4& a, const mat4& b) noexcept {
        for (std::size_t i = 0; i < 16; ++i)
            if (a.data[i] != b.data[i]) return false;
        return true;
    }
    friend constexpr bool operator!=(const mat4& a, const mat4& b) noexcept { return !(a == b); }
};

using mat4f = mat4<float>;
using mat4d = mat4<double>;
using mat4l = mat4<long double>;

/// The point p (w = 1) transformed by m, assuming an affine m (bottom row 0 0 0 1).
template <class T>
constexpr vec3<T> transform_point(const mat4<T>& m, const vec3<T>& p) noexcept {
    return m.linear() * p + m.translation();
}

}  // namespace hamilton
