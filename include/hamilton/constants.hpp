// SPDX-License-Identifier: MIT
// π and the degree/radian conversions. Every angle hamilton takes or returns is in radians.
#pragma once

#include "detail/traits.hpp"

namespace hamilton {

/// π rounded to T (float, double or long double).
template <class T>
inline constexpr T pi = static_cast<T>(3.141592653589793238462643383279502884L);

/// degrees · π / 180 in the type of the argument (an integer argument gives double):
/// radians(90.0f) == pi<float> / 2.
template <class S, detail::if_arithmetic<S> = 0>
constexpr auto radians(S deg) noexcept {
    using R = std::conditional_t<std::is_floating_point_v<S>, S, double>;
    return static_cast<R>(deg) * (pi<R> / R(180));
}

/// radians · 180 / π in the type of the argument (an integer argument gives double).
template <class S, detail::if_arithmetic<S> = 0>
constexpr auto degrees(S rad) noexcept {
    using R = std::conditional_t<std::is_floating_point_v<S>, S, double>;
    return static_cast<R>(rad) * (R(180) / pi<R>);
}

}  // namespace hamilton
