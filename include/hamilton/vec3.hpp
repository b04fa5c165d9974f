// SPDX-License-Identifier: MIT
// vec3<T>: the minimal 3-vector hamilton needs, so the headers depend on the standard library only.
// Storage x, y, z; 12 bytes for float, no padding, so arrays match glm::vec3 and GPU float3 arrays.
#pragma once

#include <cmath>

#include "detail/fp.hpp"
#include "detail/vec3_impl.hpp"
#include "detail/traits.hpp"

namespace hamilton {

/// A 3-D vector of T (float, double or long double), stored x, y, z.
template <class T>
struct vec3 {
    static_assert(detail::is_real_v<T>, "hamilton::vec3<T> needs T = float, double or long double");
    /// The component type.
    using value_type = T;

    /// The components; a default vec3 is zero.
    /// @{
    T x{0}, y{0}, z{0};
    /// @}

    constexpr vec3() noexcept = default;
    /// (x, y, z).
    constexpr vec3(T x_, T y_, T z_) noexcept : x(x_), y(y_), z(z_) {}
    /// Converts between precisions (explicit: it may round).
    template <class U>
    constexpr explicit vec3(const vec3<U>& v) noexcept
        : x(static_cast<T>(v.x)), y(static_cast<T>(v.y)), z(static_cast<T>(v.z)) {}

    /// Compound assignment: *this = *this op operand.
    /// @{
    constexpr vec3& operator+=(const vec3& b) noexcept { return *this = *this + b; }
    constexpr vec3& operator-=(const vec3& b) noexcept { return *this = *this - b; }
    template <class S, detail::if_arithmetic<S> = 0>
    constexpr vec3& operator*=(S s) noexcept { return *this = *this * static_cast<T>(s); }
    template <class S, detail::if_arithmetic<S> = 0>
    constexpr vec3& operator/=(S s) noexcept { return *this = *this / static_cast<T>(s); }
    /// @}

    /// Component-wise sum, difference, negation, and scaling by s.
    /// @{
    friend constexpr vec3 operator+(const vec3& a, const vec3& b) noexcept {
        return {a.x + b.x, a.y + b.y, a.z + b.z};
    }
    friend constexpr vec3 operator-(const vec3& a, const vec3& b) noexcept {
        return {a.x - b.x, a.y - b.y, a.z - b.z};
    }
    friend constexpr vec3 operator-(const vec3& a) noexcept { return {-a.x, -a.y, -a.z}; }
    friend constexpr vec3 operator*(const vec3& a, T s) noexcept { return {a.x * s, a.y * s, a.z * s}; }
    friend constexpr vec3 operator*(T s, const vec3& a) noexcept { return {s * a.x, s * a.y, s * a.z}; }
    friend constexpr vec3 operator/(const vec3& a, T s) noexcept { return {a.x / s, a.y / s, a.z / s}; }
    /// @}
    /// Exact comparison of every component (NaN != NaN).
    friend constexpr bool operator==(const vec3& a, const vec3& b) noexcept {
        return detail::equal(a.x, b.x) && detail::equal(a.y, b.y) && detail::equal(a.z, b.z);
    }
    /// !(a == b).
    friend constexpr bool operator!=(const vec3& a, const vec3& b) noexcept { return !(a == b); }
};

/// vec3 of float, double and long double.
/// @{
using vec3f = vec3<float>;
using vec3d = vec3<double>;
using vec3l = vec3<long double>;
/// @}

/// v * s, s * v and v / s for a scalar s of any arithmetic type (converted to T inside,
/// explicitly): vec3f * 0.5.
/// @{
template <class T, class S, detail::if_arithmetic<S> = 0, std::enable_if_t<!std::is_same_v<S, T>, int> = 0>
constexpr vec3<T> operator*(const vec3<T>& v, S s) noexcept { return v * static_cast<T>(s); }
template <class T, class S, detail::if_arithmetic<S> = 0, std::enable_if_t<!std::is_same_v<S, T>, int> = 0>
constexpr vec3<T> operator*(S s, const vec3<T>& v) noexcept { return static_cast<T>(s) * v; }
template <class T, class S, detail::if_arithmetic<S> = 0, std::enable_if_t<!std::is_same_v<S, T>, int> = 0>
constexpr vec3<T> operator/(const vec3<T>& v, S s) noexcept { return v / static_cast<T>(s); }
/// @}

/// a · b.
template <class T>
constexpr T dot(const vec3<T>& a, const vec3<T>& b) noexcept {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

/// a × b (right-hand rule: cross(x, y) = z). Plain products, so a loop of rotate() vectorizes and
/// may use FMA; where exact antisymmetry matters (cross(a, a) == 0 under contraction too), hamilton
/// uses detail::cross_rounded.
template <class T>
constexpr vec3<T> cross(const vec3<T>& a, const vec3<T>& b) noexcept {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

/// |v|², which may overflow or underflow for extreme components; length() does not.
template <class T>
constexpr T length_squared(const vec3<T>& v) noexcept {
    return dot(v, v);
}

/// |v| without overflow or underflow anywhere in the type's range; NaN if any component is NaN.
template <class T>
inline T length(const vec3<T>& v) noexcept {
    const T n = length_squared(v);
    if (detail::squares_in_range(n)) return std::sqrt(n);  // the common case: no rescaling needed
    const T m = detail::max_abs(v.x, v.y, v.z);
    if (detail::is_inf(m)) return (detail::is_nan(v.x) || detail::is_nan(v.y) || detail::is_nan(v.z)) ? m - m : m;
    const T s = detail::square_scale(m);
    return std::sqrt(length_squared(detail::scaled(v, s))) / s;
}

/// v / |v|; the zero vector (and only it) maps to zero. Any NaN component gives all-NaN.
template <class T>
inline vec3<T> normalize(const vec3<T>& v) noexcept {
    const T n = length_squared(v);
    if (detail::squares_in_range(n)) return v / std::sqrt(n);  // the common case, as the guarded path
    return detail::normalize_guarded(v);
}

}  // namespace hamilton
