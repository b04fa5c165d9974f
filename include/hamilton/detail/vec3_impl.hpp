// SPDX-License-Identifier: MIT
// Internal: the machinery behind vec3.hpp: rounding barriers (FMA-proof products), max_abs, cross_rounded, the guarded normalize.
// (fwd.hpp: how it meets the public header.)
#pragma once

#include <cmath>
#include <type_traits>

#include "fp.hpp"
#include "fwd.hpp"

namespace hamilton {

namespace detail {
// x, which the compiler may not fuse into a neighbouring add as an FMA. Contracted (g++ contracts
// across statements whenever the target has FMA, -std=c++17 included; clang within one expression,
// and across statements with -ffp-contract=fast, which also ignores #pragma clang fp contract),
// a b - c d is fma(a, b, -(c d)): not 0 when a b == c d, not the negation of c d - a b, and fused
// differently in different inlining contexts. Both compilers get an empty asm that takes x in a
// vector register (it emits no instruction, and keeps these few operations scalar): g++ 12's
// __builtin_assoc_barrier does not survive its vectorizer, and clang 14 has none. Constant
// evaluation never contracts; x87 long double has no FMA.
#if defined(__GNUC__) && (defined(__FMA__) || defined(__aarch64__)) && (defined(__x86_64__) || defined(__i386__) || defined(__aarch64__))
#define HAMILTON_DETAIL_OPAQUE_FP 1
template <class T>
inline void opaque(T& x) noexcept {  // float or double, in a vector register; emits no instruction
#if defined(__aarch64__)
    asm("" : "+w"(x));
#else
    asm("" : "+x"(x));
#endif
}
#else
#define HAMILTON_DETAIL_OPAQUE_FP 0
#endif
template <class T>
constexpr T rounded(T x) noexcept {
#if HAMILTON_DETAIL_OPAQUE_FP
    if constexpr (!std::is_same_v<T, long double> || sizeof(long double) == sizeof(double)) {
        if (!__builtin_is_constant_evaluated()) opaque(x);
    }
    return x;
#elif defined(__has_builtin)
#if __has_builtin(__builtin_assoc_barrier)
    return __builtin_assoc_barrier(x);
#else
    return x;
#endif
#else
    return x;
#endif
}
// a b - c d as the difference of the two rounded products, never an FMA, at every -march and
// -ffp-contract.
template <class T>
constexpr T difference_of_products(T a, T b, T c, T d) noexcept {
    const T ab = a * b;
    const T cd = c * d;
    return rounded(ab) - rounded(cd);
}
}  // namespace detail

namespace detail {
// a × b from separately rounded products, never fused: cross_rounded(a, a) == 0 and
// cross_rounded(b, a) == -cross_rounded(a, b) at every -march and -ffp-contract. For the
// construction paths (from_to, look_rotation) that test for parallel vectors; not the hot loop,
// since on g++ with FMA the barrier also keeps these operations scalar.
template <class T>
constexpr vec3<T> cross_rounded(const vec3<T>& a, const vec3<T>& b) noexcept {
    return {difference_of_products(a.y, b.z, a.z, b.y), difference_of_products(a.z, b.x, a.x, b.z),
            difference_of_products(a.x, b.y, a.y, b.x)};
}
}  // namespace detail

namespace detail {
// The largest magnitude, or NaN if any argument is NaN (so callers propagate it).
template <class T>
constexpr T max_abs(T a, T b, T c) noexcept {
    if (is_nan(a) || is_nan(b) || is_nan(c)) return quiet_nan<T>();
    T m = abs(a), n = abs(b), o = abs(c);
    if (n > m) m = n;
    if (o > m) m = o;
    return m;
}
}  // namespace detail

namespace detail {
// normalize where |v|² is out of squares_in_range: NaN, zero, infinite or extreme components.
// A separate function, so the common-case fast path stays small enough to inline.
template <class T>
vec3<T> normalize_guarded(const vec3<T>& v) noexcept {
    const T m = max_abs(v.x, v.y, v.z);
    if (is_zero(m)) return v;
    if (is_inf(m)) {  // direction of the infinite components, NaN if any is NaN
        auto unit = [](T c) { return is_inf(c) ? std::copysign(T(1), c) : c - c; };
        return normalize_guarded(vec3<T>{unit(v.x), unit(v.y), unit(v.z)});
    }
    const vec3<T> u = scaled(v, square_scale(m));
    return u / std::sqrt(length_squared(u));
}
}  // namespace detail

}  // namespace hamilton
