// SPDX-License-Identifier: MIT
// Internal: the floating-point helpers every header shares.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "../config.hpp"
#include "../constants.hpp"

// NaN and infinity are read from the bits, never from comparisons: under -ffinite-math-only
// (-ffast-math, -Ofast; MSVC /fp:fast similarly) the optimizer may assume no NaN or infinity exists
// and fold v != v, v == inf and std::isnan to false, which would delete every documented NaN and
// infinity answer. __builtin_bit_cast (g++ 11, clang 9, MSVC 19.27) keeps these constexpr; a
// compiler without it, or a long double format not listed here (double-double), compares.
#if defined(__has_builtin)
#if __has_builtin(__builtin_bit_cast)
#define HAMILTON_DETAIL_HAS_BIT_CAST 1
#endif
#elif defined(_MSC_VER) && _MSC_VER >= 1927
#define HAMILTON_DETAIL_HAS_BIT_CAST 1
#endif
#ifndef HAMILTON_DETAIL_HAS_BIT_CAST
#define HAMILTON_DETAIL_HAS_BIT_CAST 0
#endif


namespace hamilton::detail {

template <class T>
inline constexpr bool is_real_v = std::is_same_v<T, float> || std::is_same_v<T, double> ||
                                  std::is_same_v<T, long double>;

// The signed integer of a float's or a double's width (the lanes of bit masks and comparison
// results in the vector code), and the pattern of its sign bit alone.
template <class T>
using same_width_int = std::conditional_t<sizeof(T) == 4, std::int32_t, std::int64_t>;
template <class T>
inline constexpr same_width_int<T> sign_bit_mask =
    static_cast<same_width_int<T>>(std::uint64_t(1) << (8 * sizeof(T) - 1));

// constexpr stand-ins for <cmath> functions that are not constexpr in C++17.
template <class T>
constexpr T abs(T v) noexcept {
    return v < T(0) ? -v : v;
}
// The storage formats read from the bits: 1 binary32, 2 binary64, 3 x87 80-bit extended (64-bit
// significand with an explicit integer bit, then sign and exponent, then padding), 4 binary128;
// 0 for anything else.
template <class T>
inline constexpr int fp_format =
    std::numeric_limits<T>::digits == 24 && sizeof(T) == 4    ? 1
    : std::numeric_limits<T>::digits == 53 && sizeof(T) == 8  ? 2
    : std::numeric_limits<T>::digits == 64 && sizeof(T) >= 10 ? 3
    : std::numeric_limits<T>::digits == 113 && sizeof(T) == 16 ? 4
                                                                : 0;
template <class T>
struct x87_image {
    std::uint64_t significand;
    std::uint16_t sign_exponent;
    unsigned char padding[sizeof(T) - 10];
};
struct binary128_image {  // little-endian
    std::uint64_t low, high;
};

// 0 for a finite value, 1 for ±infinity, 2 for NaN, from the exponent field (all ones) and the
// fraction (x87: without the integer bit). Formats 1 to 4 with a bit cast only.
template <class T>
constexpr int nonfinite_kind(T v) noexcept {
#if HAMILTON_DETAIL_HAS_BIT_CAST
    if constexpr (fp_format<T> == 1) {
        const std::uint32_t b = __builtin_bit_cast(std::uint32_t, v) & 0x7fffffffu;
        return b < 0x7f800000u ? 0 : b == 0x7f800000u ? 1 : 2;
    } else if constexpr (fp_format<T> == 2) {
        const std::uint64_t b = __builtin_bit_cast(std::uint64_t, v) & 0x7fffffffffffffffu;
        return b < 0x7ff0000000000000u ? 0 : b == 0x7ff0000000000000u ? 1 : 2;
    } else if constexpr (fp_format<T> == 3) {
        const x87_image<T> b = __builtin_bit_cast(x87_image<T>, v);
        if ((b.sign_exponent & 0x7fffu) != 0x7fffu) return 0;
        return (b.significand & 0x7fffffffffffffffu) == 0 ? 1 : 2;
    } else if constexpr (fp_format<T> == 4) {
        const binary128_image b = __builtin_bit_cast(binary128_image, v);
        if (((b.high >> 48) & 0x7fffu) != 0x7fffu) return 0;
        return (b.high & 0xffffffffffffu) == 0 && b.low == 0 ? 1 : 2;
    } else
#endif
    {
        if (v != v) return 2;
        return v == std::numeric_limits<T>::infinity() || v == -std::numeric_limits<T>::infinity() ? 1 : 0;
    }
}
// The sign bit, read from the bits: under -fno-signed-zeros (fast math) g++ folds std::signbit(x)
// into x < 0, which is false for -0 and for every NaN, and the text functions print both signs.
template <class T>
constexpr bool sign_bit(T v) noexcept {
#if HAMILTON_DETAIL_HAS_BIT_CAST
    if constexpr (fp_format<T> == 1) {
        return (__builtin_bit_cast(std::uint32_t, v) >> 31) != 0;
    } else if constexpr (fp_format<T> == 2) {
        return (__builtin_bit_cast(std::uint64_t, v) >> 63) != 0;
    } else if constexpr (fp_format<T> == 3) {
        return (__builtin_bit_cast(x87_image<T>, v).sign_exponent & 0x8000u) != 0;
    } else if constexpr (fp_format<T> == 4) {
        return (__builtin_bit_cast(binary128_image, v).high >> 63) != 0;
    } else
#endif
    {
        return std::signbit(v);
    }
}
template <class T>
constexpr bool is_nan(T v) noexcept {
    return nonfinite_kind(v) == 2;
}
template <class T>
constexpr bool is_inf(T v) noexcept {
    return nonfinite_kind(v) == 1;
}
template <class T>
constexpr bool is_finite(T v) noexcept {
    return nonfinite_kind(v) == 0;
}

// a == b and a != b without -Wfloat-equal in a user's build (the warning is about exact comparison
// by accident; these are exact on purpose): a <= b && b <= a is false for NaN and true for -0 == +0,
// exactly IEEE equality.
template <class T>
constexpr bool equal(T a, T b) noexcept {
#if HAMILTON_DETAIL_FAST_MATH
    if (is_nan(a) || is_nan(b)) return false;  // a <= b may be compiled as !(a > b) there
#endif
    return a <= b && b <= a;
}
template <class T>
constexpr bool is_zero(T a) noexcept {
    return equal(a, T(0));
}
// a > b and a <= b as IEEE defines them, false when either is NaN, also under -ffinite-math-only,
// where the compiler may turn !(a > b) into a <= b, which a NaN then passes (the NaN test reads the
// bits, and only fast-math builds need it).
template <class T>
constexpr bool greater(T a, T b) noexcept {
#if HAMILTON_DETAIL_FAST_MATH
    if (is_nan(a) || is_nan(b)) return false;
#endif
    return a > b;
}
template <class T>
constexpr bool less_equal(T a, T b) noexcept {
#if HAMILTON_DETAIL_FAST_MATH
    if (is_nan(a) || is_nan(b)) return false;
#endif
    return a <= b;
}
// +inf and a quiet NaN made from their bits where the format is known: clang 18+ warns on
// numeric_limits' infinity() and quiet_NaN() under -ffinite-math-only (-Wnan-infinity-disabled),
// which a -Werror consumer building with fast math would turn into an error.
template <class T>
constexpr T special_value(bool nan) noexcept {
#if HAMILTON_DETAIL_HAS_BIT_CAST
    if constexpr (fp_format<T> == 1) {
        return __builtin_bit_cast(T, nan ? std::uint32_t{0x7fc00000u} : std::uint32_t{0x7f800000u});
    } else if constexpr (fp_format<T> == 2) {
        return __builtin_bit_cast(T, nan ? std::uint64_t{0x7ff8000000000000u} : std::uint64_t{0x7ff0000000000000u});
    } else if constexpr (fp_format<T> == 3) {
        x87_image<T> b{};
        b.significand = nan ? 0xc000000000000000u : 0x8000000000000000u;
        b.sign_exponent = 0x7fffu;
        return __builtin_bit_cast(T, b);
    } else if constexpr (fp_format<T> == 4) {
        return __builtin_bit_cast(T, binary128_image{0, nan ? 0x7fff800000000000u : 0x7fff000000000000u});
    } else
#endif
    {
        return nan ? std::numeric_limits<T>::quiet_NaN() : std::numeric_limits<T>::infinity();
    }
}
template <class T>
constexpr T quiet_nan() noexcept {
    return special_value<T>(true);
}
template <class T>
constexpr T inf_value() noexcept {
    return special_value<T>(false);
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

// The angle given to sin and cos: itself, except that a long double angle of 2^62 or more is reduced
// mod 2π (exactly, by fmod) where the compiler may inline x87 fsin/fcos (long double under fast
// math), which leave such an angle unreduced and return it as the sine. The angle carries no
// correct digits of direction there anyway (its ulp is at least 1/4 rad).
template <class T>
T trig_angle(T theta) noexcept {
#if HAMILTON_DETAIL_FAST_MATH && (defined(__i386__) || defined(__x86_64__))
    if constexpr (std::numeric_limits<T>::digits == 64) {
        constexpr T unreduced = pow2<T>(62);
        if (abs(theta) >= unreduced) return std::fmod(theta, T(2) * pi<T>);
    }
#endif
    return theta;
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
    // The sums of squares squares_in_range accepts: [4 / limit², limit²] (the scalar check and the
    // batch kernels' lane checks must agree, so they read these).
    static constexpr T min_square = T(4) / (limit * limit);
    static constexpr T max_square = limit * limit;
};

// The factor (a power of two) that brings a largest magnitude m into square_range; 1 if inside.
// NaN and infinity give 1: callers handle them before or after.
template <class T>
constexpr T square_scale(T m) noexcept {
    if (m > square_range<T>::limit && !is_inf(m)) return square_range<T>::down;
    if (m < T(1) / square_range<T>::limit && m > T(0)) return square_range<T>::up;
    return T(1);
}

// Hides a value from the optimizer (a store and a load), so that no algebra is done across it.
template <class V>
inline void opaque_store(V& v) noexcept {
#if defined(__GNUC__) || defined(__clang__)
    __asm__("" : "+m"(v));
#else
    V* volatile p = &v;  // the compiler cannot know where p points, so it reloads v
    v = *p;
#endif
}

// v, where fast math may not reassociate across it; a no-op in IEEE builds, where no compiler may.
// Under -fassociative-math (MSVC /fp:fast) the range guard's exact power-of-two rescaling can be
// undone: (v s)(v s) folded into (v v)(s s), whose s² (2^∓178 for float) under- or overflows, made
// length(max · (1, 1, 1, 1)) 0; (u / n) s folded into u (s / n) made inverse(max/2 · (1, 1, 1, 1)) 0.
template <class V>
constexpr V barrier(V v) noexcept {
#if HAMILTON_DETAIL_FAST_MATH && (defined(__GNUC__) || defined(__clang__) || (defined(_MSC_VER) && _MSC_VER >= 1925))
    if (!__builtin_is_constant_evaluated()) opaque_store(v);
#endif
    return v;
}

// v · s for the range guard's power of two s, behind the barrier.
template <class V, class T>
constexpr V scaled(const V& v, T s) noexcept {
    return barrier(V(v * s));
}

// True when a sum of at most four squares n lies where square_scale() of its largest magnitude m
// is 1 (n <= limit² gives m <= limit, n >= 4 / limit² gives m >= 1 / limit, to rounding): the
// unscaled formula then computes what the rescaled one does. False for 0, infinity and NaN, so two
// compares select the fast path and everything else takes the guarded one.
template <class T>
constexpr bool squares_in_range(T n) noexcept {
    return n >= square_range<T>::min_square && n <= square_range<T>::max_square;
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
