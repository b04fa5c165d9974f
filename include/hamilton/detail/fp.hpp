// SPDX-License-Identifier: MIT
// Internal: the floating-point helpers every header shares.
#pragma once

#include <limits>
#include <type_traits>

#include "../config.hpp"
#include "../constants.hpp"

namespace hamilton::detail {

template <class T>
inline constexpr bool is_real_v = std::is_same_v<T, float> || std::is_same_v<T, double> ||
                                  std::is_same_v<T, long double>;

// constexpr stand-ins for <cmath> functions that are not constexpr in C++17.
template <class T>
constexpr T abs(T v) noexcept {
    return v < T(0) ? -v : v;
}
template <class T>
constexpr bool is_nan(T v) noexcept {
    return v != v;
}
template <class T>
constexpr bool is_inf(T v) noexcept {
    return v == std::numeric_limits<T>::infinity() || v == -std::numeric_limits<T>::infinity();
}
template <class T>
constexpr T quiet_nan() noexcept {
    return std::numeric_limits<T>::quiet_NaN();
}
// The public hamilton::pi<T> (constants.hpp), under the name the internals use.
template <class T>
inline constexpr T pi = hamilton::pi<T>;

// 2^e, exact, for |e| within the type's exponent range.
template <class T>
constexpr T pow2(int e) noexcept {
    T r(1);
    for (; e > 0; --e) r *= T(2);
    for (; e < 0; ++e) r /= T(2);
    return r;
}

// Range guard for sums of squares. While the largest magnitude m of a set of numbers lies in
// [1/limit, limit], the sum of their squares neither overflows nor loses bits to underflow
// (limit^2 is about 2^(0.8 * max_exponent)). Outside it, multiply by `down` or `up` first: powers of
// two, so the scaling is exact, chosen to bring any finite m back inside with margin.
template <class T>
struct square_range {
    static constexpr int e = std::numeric_limits<T>::max_exponent;
    static constexpr T limit = pow2<T>(e * 2 / 5);
    static constexpr T down = pow2<T>(-(e * 7 / 10));
    static constexpr T up = pow2<T>(e * 7 / 10);
};

// The factor (a power of two) that brings a largest magnitude m into square_range; 1 if inside.
// NaN and infinity give 1: callers handle them before or after.
template <class T>
constexpr T square_scale(T m) noexcept {
    if (m > square_range<T>::limit && !is_inf(m)) return square_range<T>::down;
    if (m < T(1) / square_range<T>::limit && m > T(0)) return square_range<T>::up;
    return T(1);
}

// True when a sum of at most four squares n lies where square_scale() of its largest magnitude m
// is 1 (n <= limit² gives m <= limit, n >= 4 / limit² gives m >= 1 / limit, to rounding): the
// unscaled formula then computes what the rescaled one does. False for 0, infinity and NaN, so two
// compares select the fast path and everything else takes the guarded one.
template <class T>
constexpr bool squares_in_range(T n) noexcept {
    return n >= T(4) / (square_range<T>::limit * square_range<T>::limit) &&
           n <= square_range<T>::limit * square_range<T>::limit;
}

}  // namespace hamilton::detail

// The out-of-line cold paths of the inline fast paths (degenerate or far-from-unit input): kept out
// of the caller so the common case stays small enough to inline and to vectorize around.
#if defined(__GNUC__) || defined(__clang__)
#define HAMILTON_DETAIL_COLD __attribute__((noinline, cold))
#elif defined(_MSC_VER)
#define HAMILTON_DETAIL_COLD __declspec(noinline)
#else
#define HAMILTON_DETAIL_COLD
#endif
// The fast paths themselves: inlined into the caller's loop even where the compiler's heuristics
// would not (clang -O2 kept to_mat3 out of line: a call and a 36-byte copy through the stack per matrix).
#if defined(__GNUC__) || defined(__clang__)
#define HAMILTON_DETAIL_INLINE __attribute__((always_inline)) inline
#else
#define HAMILTON_DETAIL_INLINE inline
#endif
