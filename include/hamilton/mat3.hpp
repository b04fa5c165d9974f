// SPDX-License-Identifier: MIT
// mat3<T>: a 3×3 matrix stored column-major like GLM and OpenGL; m(row, col) reads an element, so
// m * v is the usual matrix-times-column-vector. Default-constructed = identity.
#pragma once

#include <cstddef>

#include "detail/fp.hpp"
#include "detail/traits.hpp"
#include "vec3.hpp"

namespace hamilton {

template <class T>
struct mat3 {
    static_assert(detail::is_real_v<T>, "hamilton::mat3<T> needs T = float, double or long double");
    using value_type = T;

    /// Column-major: data[col * 3 + row]. Same layout as glm::mat3 and a GLSL mat3 upload.
    T data[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};

    constexpr mat3() noexcept = default;
    /// From three columns.
    constexpr mat3(const vec3<T>& c0, const vec3<T>& c1, const vec3<T>& c2) noexcept
        : data{c0.x, c0.y, c0.z, c1.x, c1.y, c1.z, c2.x, c2.y, c2.z} {}
    /// Converts between precisions (explicit: it may round).
    template <class U>
    constexpr explicit mat3(const mat3<U>& m) noexcept
        : mat3(vec3<T>(m.column(0)), vec3<T>(m.column(1)), vec3<T>(m.column(2))) {}

    constexpr T& operator()(std::size_t row, std::size_t col) noexcept { return data[col * 3 + row]; }
    constexpr const T& operator()(std::size_t row, std::size_t col) const noexcept { return data[col * 3 + row]; }
    constexpr vec3<T> column(std::size_t col) const noexcept {
        return {data[col * 3], data[col * 3 + 1], data[col * 3 + 2]};
    }
    constexpr vec3<T> row(std::size_t r) const noexcept { return {data[r], data[3 + r], data[6 + r]}; }

    friend constexpr vec3<T> operator*(const mat3& m, const vec3<T>& v) noexcept {
        return {m.data[0] * v.x + m.data[3] * v.y + m.data[6] * v.z,
                m.data[1] * v.x + m.data[4] * v.y + m.data[7] * v.z,
                m.data[2] * v.x + m.data[5] * v.y + m.data[8] * v.z};
    }
    /// (a * b) * v == a * (b * v): b acts first, as for quaternions.
    friend constexpr mat3 operator*(const mat3& a, const mat3& b) noexcept {
        return {a * b.column(0), a * b.column(1), a * b.column(2)};
    }
    /// Element-wise sum, difference and scaling (for building and perturbing matrices).
    friend constexpr mat3 operator+(const mat3& a, const mat3& b) noexcept {
        return {a.column(0) + b.column(0), a.column(1) + b.column(1), a.column(2) + b.column(2)};
    }
    friend constexpr mat3 operator-(const mat3& a, const mat3& b) noexcept {
        return {a.column(0) - b.column(0), a.column(1) - b.column(1), a.column(2) - b.column(2)};
    }
    friend constexpr mat3 operator*(const mat3& m, T s) noexcept {
        return {m.column(0) * s, m.column(1) * s, m.column(2) * s};
    }
    friend constexpr mat3 operator*(T s, const mat3& m) noexcept { return m * s; }
    friend constexpr bool operator==(const mat3& a, const mat3& b) noexcept {
        for (std::size_t i = 0; i < 9; ++i)
            if (a.data[i] != b.data[i]) return false;
        return true;
    }
    friend constexpr bool operator!=(const mat3& a, const mat3& b) noexcept { return !(a == b); }
};

using mat3f = mat3<float>;
using mat3d = mat3<double>;
using mat3l = mat3<long double>;

// A scalar of any arithmetic type scales a mat3 (converted to T inside, explicitly).
template <class T, class S, detail::if_arithmetic<S> = 0, std::enable_if_t<!std::is_same_v<S, T>, int> = 0>
constexpr mat3<T> operator*(const mat3<T>& m, S s) noexcept { return m * static_cast<T>(s); }
template <class T, class S, detail::if_arithmetic<S> = 0, std::enable_if_t<!std::is_same_v<S, T>, int> = 0>
constexpr mat3<T> operator*(S s, const mat3<T>& m) noexcept { return static_cast<T>(s) * m; }

/// The matrix with rows r0, r1, r2 (the constructor takes columns).
template <class T>
constexpr mat3<T> from_rows(const vec3<T>& r0, const vec3<T>& r1, const vec3<T>& r2) noexcept {
    return {vec3<T>{r0.x, r1.x, r2.x}, vec3<T>{r0.y, r1.y, r2.y}, vec3<T>{r0.z, r1.z, r2.z}};
}

/// The transpose; for a rotation matrix, its inverse.
template <class T>
constexpr mat3<T> transpose(const mat3<T>& m) noexcept {
    return {m.row(0), m.row(1), m.row(2)};
}

/// det(m) = c0 · (c1 × c2) for columns c0, c1, c2: +1 for a rotation, -1 for a rotation with a
/// reflection.
template <class T>
constexpr T determinant(const mat3<T>& m) noexcept {
    return dot(m.column(0), cross(m.column(1), m.column(2)));
}

}  // namespace hamilton
