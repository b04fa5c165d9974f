// SPDX-License-Identifier: MIT
// quat<T>: the quaternion type and its algebra (source document sections 7 and 8).
//
// Conventions (stated once here; the README repeats them and tests/test_conventions.cpp checks each):
//  1. Storage and construction order is x, y, z, w: quatf{x, y, z, w} is w + xi + yj + zk, so the
//     document's a + bi + cj + dk has a = w, b = x, c = y, d = z. A default quat is the identity.
//  2. a * b is the Hamilton product. As a rotation, a * b applies b first, then a (p -> q p q^-1).
//     The source document's section 10 says the opposite; it is wrong.
//  3. Angles are in radians. A positive angle turns counterclockwise when the axis points at the
//     viewer (right-hand rule), in any coordinate system; handedness only changes how it looks.
//  4. q and -q are the same rotation. == is exact per component and does not identify them;
//     same_rotation() does.
//  5. a / b is right division a b^-1; left_divide(a, b) is a^-1 b.
#pragma once

#include <cmath>
#include <optional>
#include <type_traits>

#include "detail/fp.hpp"
#include "detail/traits.hpp"
#include "vec3.hpp"
#include "detail/quat_impl.hpp"

namespace hamilton {

/// The quaternion w + xi + yj + zk over T (float, double or long double), stored x, y, z, w.
template <class T>
struct quat {
    static_assert(detail::is_real_v<T>, "hamilton::quat<T> needs T = float, double or long double");
    /// The component type.
    using value_type = T;

    /// The components in storage order; w is the real part.
    /// @{
    T x{0}, y{0}, z{0}, w{1};
    /// @}

    /// The identity, 1 + 0i + 0j + 0k.
    constexpr quat() noexcept = default;
    /// w + xi + yj + zk, arguments in storage order.
    constexpr quat(T x_, T y_, T z_, T w_) noexcept : x(x_), y(y_), z(z_), w(w_) {}
    /// w + v.x i + v.y j + v.z k.
    constexpr quat(const vec3<T>& v, T w_) noexcept : x(v.x), y(v.y), z(v.z), w(w_) {}
    /// Converts between precisions (explicit: it may round). quatf(1_i) makes a float literal.
    template <class U>
    constexpr explicit quat(const quat<U>& q) noexcept
        : x(static_cast<T>(q.x)), y(static_cast<T>(q.y)), z(static_cast<T>(q.z)), w(static_cast<T>(q.w)) {}

    /// The real number r as a quaternion (a builder, called as quatf::real(2); the real part of a
    /// quaternion is the free function real_part(q)).
    template <class S, detail::if_arithmetic<S> = 0>
    static constexpr quat real(S r) noexcept { return {0, 0, 0, static_cast<T>(r)}; }
    /// The pure quaternion v.x i + v.y j + v.z k.
    static constexpr quat pure(const vec3<T>& v) noexcept { return {v, 0}; }

    /// Compound assignment: *this = *this op operand.
    /// @{
    constexpr quat& operator+=(const quat& b) noexcept { return *this = *this + b; }
    constexpr quat& operator-=(const quat& b) noexcept { return *this = *this - b; }
    constexpr quat& operator*=(const quat& b) noexcept { return *this = *this * b; }
    constexpr quat& operator/=(const quat& b) noexcept { return *this = *this / b; }
    template <class S, detail::if_arithmetic<S> = 0>
    constexpr quat& operator*=(S s) noexcept { return *this = *this * static_cast<T>(s); }
    template <class S, detail::if_arithmetic<S> = 0>
    constexpr quat& operator/=(S s) noexcept { return *this = *this / static_cast<T>(s); }
    /// @}

    /// Component-wise sum, difference, unary plus and negation.
    /// @{
    friend constexpr quat operator+(const quat& a, const quat& b) noexcept {
        return {a.x + b.x, a.y + b.y, a.z + b.z, a.w + b.w};
    }
    friend constexpr quat operator-(const quat& a, const quat& b) noexcept {
        return {a.x - b.x, a.y - b.y, a.z - b.z, a.w - b.w};
    }
    friend constexpr quat operator+(const quat& a) noexcept { return a; }
    friend constexpr quat operator-(const quat& a) noexcept { return {-a.x, -a.y, -a.z, -a.w}; }
    /// @}

    /// The Hamilton product (section 7's formula with a = w, b = x, c = y, d = z).
    /// Float under clang sums each component's terms pairwise, elsewhere left to right (GLM's
    /// order); see detail::product_pairwise.
    friend constexpr quat operator*(const quat& p, const quat& q) noexcept {
#if HAMILTON_DETAIL_PRODUCT_LANES
        if constexpr (std::is_same_v<T, float>)
            if (!__builtin_is_constant_evaluated()) return detail::product_lanes(p, q);
#endif
        if constexpr (detail::product_pairwise<T>) {
            const T rw = (p.w * q.w - p.x * q.x) + (p.y * -q.y - p.z * q.z);
            const T rx = (p.w * q.x + p.x * q.w) + (p.y * q.z - p.z * q.y);
            const T ry = (p.w * q.y + p.y * q.w) + (p.z * q.x - p.x * q.z);
            const T rz = (p.w * q.z + p.z * q.w) + (p.x * q.y - p.y * q.x);
            return {rx, ry, rz, rw};
        } else {
            // w first: g++ does not reschedule at -O2 on x86, and in this order a chain of products
            // (each one's p the previous result) runs about 10 % faster (GLM's order); same results.
            const T rw = p.w * q.w - p.x * q.x - p.y * q.y - p.z * q.z;
            const T rx = p.w * q.x + p.x * q.w + p.y * q.z - p.z * q.y;
            const T ry = p.w * q.y + p.y * q.w + p.z * q.x - p.x * q.z;
            const T rz = p.w * q.z + p.z * q.w + p.x * q.y - p.y * q.x;
            return {rx, ry, rz, rw};
        }
    }
    /// Scaling by a scalar s.
    /// @{
    friend constexpr quat operator*(const quat& q, T s) noexcept { return {q.x * s, q.y * s, q.z * s, q.w * s}; }
    friend constexpr quat operator*(T s, const quat& q) noexcept { return {s * q.x, s * q.y, s * q.z, s * q.w}; }
    /// @}
    /// q / s; division by a zero scalar gives a NaN quaternion, like division by a zero quaternion.
    friend constexpr quat operator/(const quat& q, T s) noexcept {
        if (detail::is_zero(s)) return {detail::quiet_nan<T>(), detail::quiet_nan<T>(), detail::quiet_nan<T>(), detail::quiet_nan<T>()};
        return {q.x / s, q.y / s, q.z / s, q.w / s};
    }
    /// Exact comparison of every component: -0 == 0, NaN != NaN, and q != -q.
    friend constexpr bool operator==(const quat& a, const quat& b) noexcept {
        return detail::equal(a.x, b.x) && detail::equal(a.y, b.y) && detail::equal(a.z, b.z) && detail::equal(a.w, b.w);
    }
    /// !(a == b).
    friend constexpr bool operator!=(const quat& a, const quat& b) noexcept { return !(a == b); }
};

/// quat of float, double and long double.
/// @{
using quatf = quat<float>;
using quatd = quat<double>;
using quatl = quat<long double>;
/// @}

// Scalars of any arithmetic type mix with quaternions on either side of + - * /, so the document's
// expressions compile as written: 1 - 1_i + 2_j. The scalar is converted to T.
/// q + s, s + q, q - s, s - q, q * s, s * q and q / s for a scalar s of any arithmetic type
/// (converted to T first); s acts as the real quaternion s.
/// @{
template <class T, class S, detail::if_arithmetic<S> = 0>
constexpr quat<T> operator+(const quat<T>& q, S s) noexcept { return {q.x, q.y, q.z, q.w + static_cast<T>(s)}; }
template <class T, class S, detail::if_arithmetic<S> = 0>
constexpr quat<T> operator+(S s, const quat<T>& q) noexcept { return {q.x, q.y, q.z, static_cast<T>(s) + q.w}; }
template <class T, class S, detail::if_arithmetic<S> = 0>
constexpr quat<T> operator-(const quat<T>& q, S s) noexcept { return {q.x, q.y, q.z, q.w - static_cast<T>(s)}; }
template <class T, class S, detail::if_arithmetic<S> = 0>
constexpr quat<T> operator-(S s, const quat<T>& q) noexcept { return {-q.x, -q.y, -q.z, static_cast<T>(s) - q.w}; }
template <class T, class S, detail::if_arithmetic<S> = 0, std::enable_if_t<!std::is_same_v<S, T>, int> = 0>
constexpr quat<T> operator*(const quat<T>& q, S s) noexcept { return q * static_cast<T>(s); }
template <class T, class S, detail::if_arithmetic<S> = 0, std::enable_if_t<!std::is_same_v<S, T>, int> = 0>
constexpr quat<T> operator*(S s, const quat<T>& q) noexcept { return static_cast<T>(s) * q; }
template <class T, class S, detail::if_arithmetic<S> = 0, std::enable_if_t<!std::is_same_v<S, T>, int> = 0>
constexpr quat<T> operator/(const quat<T>& q, S s) noexcept { return q / static_cast<T>(s); }
/// @}
/// s q^-1.
template <class T, class S, detail::if_arithmetic<S> = 0>
constexpr quat<T> operator/(S s, const quat<T>& q) noexcept { return quat<T>::real(static_cast<T>(s)) / q; }

/// The real part w (the document's a).
template <class T>
constexpr T real_part(const quat<T>& q) noexcept { return q.w; }
/// The vector part (x, y, z) (the document's b, c, d).
template <class T>
constexpr vec3<T> vector_part(const quat<T>& q) noexcept { return {q.x, q.y, q.z}; }

/// The 4-D dot product p.w q.w + p.x q.x + p.y q.y + p.z q.z (cosine of half the angle between
/// two unit rotations, up to sign).
template <class T>
constexpr T dot(const quat<T>& p, const quat<T>& q) noexcept {
    return p.x * q.x + p.y * q.y + p.z * q.z + p.w * q.w;
}

/// The conjugate w - xi - yj - zk; for a unit quaternion, the inverse rotation.
template <class T>
constexpr quat<T> conjugate(const quat<T>& q) noexcept { return {-q.x, -q.y, -q.z, q.w}; }

/// |q|² = q q̄, which may overflow or underflow for extreme components; length() does not.
template <class T>
constexpr T length_squared(const quat<T>& q) noexcept { return dot(q, q); }

/// |q| = sqrt(w² + x² + y² + z²), without overflow or underflow anywhere in the type's range
/// (exact power-of-two rescaling). +inf if a component is infinite, NaN if one is NaN.
template <class T>
inline T length(const quat<T>& q) noexcept {
    const T n = length_squared(q);
    if (detail::squares_in_range(n)) return std::sqrt(n);  // the common case: no rescaling needed
    if (detail::has_nan(q)) return detail::quiet_nan<T>();
    const T m = detail::max_abs(q);
    if (detail::is_inf(m)) return m;
    const T s = detail::square_scale(m);
    return std::sqrt(length_squared(detail::scaled(q, s))) / s;
}

/// q / |q|, or nothing when q is zero or has a NaN component. A quaternion with infinite components
/// normalizes to the direction of those components (each ±1 before normalizing, the rest 0).
template <class T>
inline std::optional<quat<T>> try_normalize(const quat<T>& q) noexcept {
    const T n = length_squared(q);
    if (detail::squares_in_range(n)) {  // the common case, the same as the rescaled path
        return detail::divided(q, std::sqrt(n));
    }
    return detail::try_normalize_guarded(q);
}

/// q / |q|. The zero quaternion gives the identity (as GLM and Unity do); NaN in gives NaN out.
template <class T>
inline quat<T> normalize(const quat<T>& q) noexcept {
    const T n = length_squared(q);
#if defined(__clang__)
    if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) return detail::normalize_lanes(q, n);
#endif
    if (detail::squares_in_range(n)) {  // the common case, as in try_normalize
        return detail::divided(q, std::sqrt(n));
    }
    return detail::normalize_guarded(q);
}

/// q^-1 = q̄ / |q|², or nothing when q is zero or has a NaN component. Exact power-of-two rescaling
/// keeps it free of overflow and underflow; infinite components give the zero quaternion (the limit).
template <class T>
constexpr std::optional<quat<T>> try_inverse(const quat<T>& q) noexcept {
    if (detail::has_nan(q)) return std::nullopt;
    const T m = detail::max_abs(q);
    if (detail::is_zero(m)) return std::nullopt;
    if (detail::is_inf(m)) return quat<T>{T(0), T(0), T(0), T(0)};
    // q^-1 = s (s q)̄ / |s q|², with s a power of two that keeps |s q|² in range.
    const T s = detail::square_scale(m);
    const quat<T> u = detail::scaled(q, s);
    const T n = length_squared(u);
    // Divide before scaling back: s / n alone can underflow where the result does not.
    return detail::barrier(quat<T>{-u.x / n, -u.y / n, -u.z / n, u.w / n}) * s;
}

/// q^-1 = q̄ / |q|² (section 8). The zero quaternion and NaN give a NaN quaternion.
template <class T>
constexpr quat<T> inverse(const quat<T>& q) noexcept {
    const std::optional<quat<T>> r = try_inverse(q);
    return r ? *r : detail::nan_quat<T>();
}

/// Right division a b^-1 (section 8: q / q' = q q'^-1). Division by zero gives a NaN quaternion.
template <class T>
constexpr quat<T> right_divide(const quat<T>& a, const quat<T>& b) noexcept { return a * inverse(b); }

/// Left division a^-1 b (section 8: the denominator a stands on the left). Division by zero gives a
/// NaN quaternion.
template <class T>
constexpr quat<T> left_divide(const quat<T>& a, const quat<T>& b) noexcept { return inverse(a) * b; }

/// a / b is right division a b^-1, as section 8 defines it.
template <class T>
constexpr quat<T> operator/(const quat<T>& a, const quat<T>& b) noexcept { return right_divide(a, b); }

namespace literals {
// The document's notation: 1 - 1_i + 2_j is the quatd 1 - i + 2j. quatf(...) converts to float.
/// v i, v j and v k as quatd: 2_j is the quatd 0 + 0i + 2j + 0k.
/// @{
constexpr quat<double> operator""_i(long double v) noexcept { return {static_cast<double>(v), 0, 0, 0}; }
constexpr quat<double> operator""_i(unsigned long long v) noexcept { return {static_cast<double>(v), 0, 0, 0}; }
constexpr quat<double> operator""_j(long double v) noexcept { return {0, static_cast<double>(v), 0, 0}; }
constexpr quat<double> operator""_j(unsigned long long v) noexcept { return {0, static_cast<double>(v), 0, 0}; }
constexpr quat<double> operator""_k(long double v) noexcept { return {0, 0, static_cast<double>(v), 0}; }
constexpr quat<double> operator""_k(unsigned long long v) noexcept { return {0, 0, static_cast<double>(v), 0}; }
/// @}
}  // namespace literals

/// The quaternion w + xi + yj + zk from its components in w-first order (GLM's and Eigen's
/// constructor order), for ports: from_wxyz(1.0f, 0, 0, 0) is the identity, while quatf{1, 0, 0, 0}
/// is i. T is deduced from w alone; the result is stored x, y, z, w as always.
template <class T>
constexpr quat<T> from_wxyz(T w, typename quat<T>::value_type x, typename quat<T>::value_type y,
                            typename quat<T>::value_type z) noexcept {
    return {x, y, z, w};
}

}  // namespace hamilton
