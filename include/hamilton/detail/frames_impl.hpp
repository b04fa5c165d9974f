// SPDX-License-Identifier: MIT
// Internal: the machinery behind frames.hpp: signed-axis selection.
// (fwd.hpp: how it meets the public header.)
#pragma once

#include "fp.hpp"
#include "fwd.hpp"

namespace hamilton {

namespace detail {
// A is signed_axis (declared in frames.hpp).
template <class A>
constexpr int axis_index(A a) noexcept { return static_cast<int>(a) / 2; }
template <class A>
constexpr bool axis_negative(A a) noexcept { return static_cast<int>(a) % 2 == 1; }
template <class T>
constexpr T component(const vec3<T>& v, int i) noexcept {
    return i == 0 ? v.x : i == 1 ? v.y : v.z;
}
// The coordinate of v along the signed axis a (an exact selection and negation).
template <class T, class A>
constexpr T along(const vec3<T>& v, A a) noexcept {
    const T c = component(v, axis_index(a));
    return axis_negative(a) ? -c : c;
}
// Writes value along the signed axis a into v's slot for that axis.
template <class T, class A>
constexpr void put(vec3<T>& v, A a, T value) noexcept {
    const T c = axis_negative(a) ? -value : value;
    const int i = axis_index(a);
    if (i == 0) v.x = c;
    else if (i == 1) v.y = c;
    else v.z = c;
}
}  // namespace detail

}  // namespace hamilton
