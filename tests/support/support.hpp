// SPDX-License-Identifier: MIT
// Shared test helpers: per-type tolerances, error measures in ulps of the result's magnitude,
// seeded random inputs, a long double reference, and the GLM bridge (named fields, never GLM's
// w-first constructor).
#pragma once

#include <hamilton/hamilton.hpp>
#include <hamilton/io.hpp>
#include <hamilton/iostream.hpp>  // Catch2 prints quaternions with operator<<
#include <hamilton/random.hpp>
#include <hamilton/glm.hpp>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include <catch2/catch.hpp>

#include "reference.hpp"

// Builds whose floating point differs from IEEE-754 round-to-nearest without contraction: a test whose
// claim cannot hold there names the build and states what it expects instead
// (HAMILTON_TEST_FAST_MATH ? fast-math expectation : IEEE expectation). Detected from the compiler's
// own macros, so a user's flags select them too.
//  - HAMILTON_TEST_FAST_MATH: -ffast-math (or -Ofast): no NaN/inf assumed by the optimizer,
//    reassociation, reciprocals, no signed zeros, and flush-to-zero / denormals-are-zero set at
//    program start (crtfastmath.o), so subnormal inputs read as 0 and subnormal results are 0.
//  - HAMILTON_TEST_FMA: the target has FMA and the compiler may contract a * b + c into one
//    rounding (g++ across statements by default; clang within an expression, or across statements
//    with -ffp-contract=fast): results may differ from the separately rounded formula by an ulp or so.
#if defined(__FAST_MATH__) || (defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__)
#define HAMILTON_TEST_FAST_MATH 1
#else
#define HAMILTON_TEST_FAST_MATH 0
#endif
#if defined(__FAST_MATH__) && (defined(__x86_64__) || defined(__i386__))
#define HAMILTON_TEST_DAZ 1
#else
#define HAMILTON_TEST_DAZ 0
#endif
#if defined(__FMA__) || defined(__aarch64__) || defined(__FP_FAST_FMA)
#define HAMILTON_TEST_FMA 1
#else
#define HAMILTON_TEST_FMA 0
#endif
// HAMILTON_TEST_ROTATE_FUSED: rotate()'s formula is written in explicit fused multiply-adds
// (rotate_terms.hpp: targets that announce FMA to g++ or clang), so no copy of it is contracted
// differently from another; where the target has no FMA nothing contracts either. Either way
// rotate(-q, v) == rotate(q, v) bitwise and the pairs batch is rotate()'s bits. Only a target with
// FMA that announces it otherwise (HAMILTON_TEST_FMA without this) is left to the compiler.
#if (defined(__FMA__) || defined(__ARM_FEATURE_FMA)) && (defined(__GNUC__) || defined(__clang__))
#define HAMILTON_TEST_ROTATE_FUSED 1
#else
#define HAMILTON_TEST_ROTATE_FUSED 0
#endif
#define HAMILTON_TEST_ROTATE_EXACT (HAMILTON_TEST_ROTATE_FUSED || !HAMILTON_TEST_FMA)

namespace hamilton::test {

/// NaN, infinity and finiteness read from the bits, so -ffinite-math-only cannot fold the tests away
/// (std::isnan is folded to false there). The test's own copy, independent of hamilton's detail.
enum class fp_kind { finite, inf, nan };
template <class T>
fp_kind classify_bits(T v) {
    if constexpr (std::is_same_v<T, float>) {
        std::uint32_t b;
        std::memcpy(&b, &v, sizeof b);
        b &= 0x7fffffffu;
        return b < 0x7f800000u ? fp_kind::finite : b == 0x7f800000u ? fp_kind::inf : fp_kind::nan;
    } else if constexpr (std::is_same_v<T, double> ||
                         std::numeric_limits<T>::digits == std::numeric_limits<double>::digits) {
        const double d = static_cast<double>(v);  // exact: the same format
        std::uint64_t b;
        std::memcpy(&b, &d, sizeof b);
        b &= 0x7fffffffffffffffu;
        return b < 0x7ff0000000000000u ? fp_kind::finite : b == 0x7ff0000000000000u ? fp_kind::inf : fp_kind::nan;
    } else {
        static_assert(std::numeric_limits<T>::digits == 64, "x87 long double expected");
        unsigned char raw[sizeof(T)];
        std::memcpy(raw, &v, sizeof v);
        std::uint64_t mant;
        std::uint16_t se;
        std::memcpy(&mant, raw, 8);
        std::memcpy(&se, raw + 8, 2);
        if ((se & 0x7fff) != 0x7fff) return fp_kind::finite;
        return mant == 0x8000000000000000u ? fp_kind::inf : fp_kind::nan;
    }
}
template <class T>
bool is_nan(T v) {
    return classify_bits(v) == fp_kind::nan;
}
template <class T>
bool is_inf(T v) {
    return classify_bits(v) == fp_kind::inf;
}
template <class T>
bool is_finite(T v) {
    return classify_bits(v) == fp_kind::finite;
}

/// v through a volatile, so the optimizer cannot see the value. Under -ffinite-math-only a NaN or an
/// infinity the compiler can see is poison (clang folds arithmetic on it to anything, even 0); a
/// program's NaN comes from its data at run time, so the fast-math builds give hostile inputs this way.
template <class T>
T opaque(T v) {
    volatile T x = v;
    return x;
}

/// The test types, for TEMPLATE_TEST_CASE.
#define HAMILTON_REAL_TYPES float, double
#define HAMILTON_ALL_REAL_TYPES float, double, long double

template <class T>
constexpr T eps = std::numeric_limits<T>::epsilon();
template <class T>
constexpr T inf_v = std::numeric_limits<T>::infinity();
template <class T>
constexpr T nan_v = std::numeric_limits<T>::quiet_NaN();

/// True where the compiler may contract a * b + c into one fused multiply-add (g++'s default once
/// the target has FMA), so two loops of the same formula may round differently.
#if defined(__FMA__) || defined(__FP_FAST_FMA) || defined(__FP_FAST_FMAF) || defined(__ARM_FEATURE_FMA)
constexpr bool target_may_contract = true;
#else
constexpr bool target_may_contract = false;
#endif

/// Tolerances, stated once per kind of operation, in multiples of epsilon of the result's magnitude.
/// One rounding per operation is 0.5 ulp; these are a few roundings of a short formula.
struct ulps {
    static constexpr double arithmetic = 4;    // +, -, *, conj, dot: a handful of roundings
    static constexpr double chained = 8;       // two arithmetic ops in a row: (pq)r, pq + pr, pq - qp
    static constexpr double division = 8;      // inverse, divisions: one more division and scaling
    static constexpr double transcendental = 16;  // exp, log, pow, sqrt: libm calls plus a few ops
};

/// |a - b| for one component, where a NaN on one side only, or an infinity that the other side
/// does not match, is an infinite error (std::max would otherwise drop a NaN difference), and the
/// same infinity or NaN on both sides is no error.
inline long double component_error(long double got, long double want) {
    if (is_nan(got) || is_nan(want)) return is_nan(got) && is_nan(want) ? 0 : inf_v<long double>;
    if (classify_bits(got) == fp_kind::inf || classify_bits(want) == fp_kind::inf)
        return got == want ? 0 : inf_v<long double>;
    return std::fabs(got - want);
}
/// max |a_i - b_i| / (eps * scale): the error in ulps of a stated magnitude, for results that are
/// sums of larger terms (p q + p r, p q - q p), whose rounding is set by the terms, not the sum.
template <class T, class R>
double error_ulps_of(const quat<T>& got, const quat<R>& want, long double scale) {
    const long double d = std::max({component_error((long double)got.x, (long double)want.x),
                                    component_error((long double)got.y, (long double)want.y),
                                    component_error((long double)got.z, (long double)want.z),
                                    component_error((long double)got.w, (long double)want.w)});
    const long double mag = std::max(scale, (long double)std::numeric_limits<T>::min());
    return static_cast<double>(d / (mag * (long double)eps<T>));
}
/// max |a_i - b_i| / (eps * max(|b|, tiny)): the error of `got` in ulps of the reference's magnitude.
template <class T, class R>
double error_ulps(const quat<T>& got, const quat<R>& want) {
    return error_ulps_of(got, want, (long double)length(quat<long double>(want)));
}
template <class T, class R>
double error_ulps(const vec3<T>& got, const vec3<R>& want) {
    return error_ulps(quat<T>(got, T(0)), quat<R>(want, R(0)));
}
template <class T>
double error_ulps(T got, long double want) {
    const long double d = component_error((long double)got, want);
    if (d == 0) return 0;
    const long double mag = std::max(std::fabs(want), (long double)std::numeric_limits<T>::min());
    return static_cast<double>(d / (mag * (long double)eps<T>));
}

/// A deterministic generator; every test seeds its own.
using rng = std::mt19937_64;

template <class T>
T uniform(rng& g, T lo, T hi) {
    // std::uniform_real_distribution is not reproducible across standard libraries; this is.
    const double u = static_cast<double>(g() >> 11) * 0x1.0p-53;
    return static_cast<T>(lo + (hi - lo) * static_cast<T>(u));
}
template <class T>
vec3<T> random_vec3(rng& g, T scale = T(1)) {
    return {uniform<T>(g, -scale, scale), uniform<T>(g, -scale, scale), uniform<T>(g, -scale, scale)};
}
/// A quaternion with components in [-scale, scale].
template <class T>
quat<T> random_quat(rng& g, T scale = T(1)) {
    return {uniform<T>(g, -scale, scale), uniform<T>(g, -scale, scale), uniform<T>(g, -scale, scale),
            uniform<T>(g, -scale, scale)};
}
/// A unit quaternion, not uniformly distributed but covering every sign pattern.
template <class T>
quat<T> random_unit(rng& g) {
    quat<T> q;
    do q = random_quat<T>(g); while (length_squared(q) < T(0.01));
    return normalize(q);
}
/// n unit quaternions (random_unit), e.g. a batch's input.
template <class T>
std::vector<quat<T>> random_units(rng& g, std::size_t n) {
    std::vector<quat<T>> v(n);
    for (auto& q : v) q = random_unit<T>(g);
    return v;
}
/// A general quaternion whose magnitude spans 10^-e .. 10^e.
template <class T>
quat<T> random_general(rng& g, int e) {
    const T mag = static_cast<T>(std::pow(10.0L, uniform<long double>(g, -e, e)));
    return random_unit<T>(g) * mag;
}

/// The long double reference of a value.
template <class T>
quat<long double> ref(const quat<T>& q) { return quat<long double>(q); }
template <class T>
vec3<long double> ref(const vec3<T>& v) { return vec3<long double>(v); }

/// The long double reference on quat<long double>: thin adapters over reference.hpp (the one
/// reference of the tests and the accuracy tool; textbook closed forms, not hamilton's algorithms).
/// long double's range holds the squares of every finite float and double.
namespace reference {
using L = long double;
using lquat = quat<L>;
namespace adapt {
inline ref_math::rq<L> in(const lquat& q) { return ref_math::widen<L>(q); }
inline lquat out(const ref_math::rq<L>& q) { return {q.x, q.y, q.z, q.w}; }
}  // namespace adapt
/// Section 7's product formula.
inline lquat mul(const lquat& p, const lquat& q) { return adapt::out(adapt::in(p) * adapt::in(q)); }
/// |q|² = q q̄, |q|, and the length of the vector part.
inline L norm2(const lquat& q) { return ref_math::dot(adapt::in(q), adapt::in(q)); }
inline L abs(const lquat& q) { return ref_math::length(adapt::in(q)); }
inline L vabs(const lquat& q) { return ref_math::length(ref_math::vector(adapt::in(q))); }
/// Section 8: q̄ / (q q̄).
inline lquat inv(const lquat& q) { return adapt::out(ref_math::inverse(adapt::in(q))); }
/// r^t (cos tφ + n̂ sin tφ), φ = atan2(|v|, w), n̂ = v / |v| (i for a negative real).
inline lquat polar_pow(const lquat& q, L t) { return adapt::out(ref_math::pow(adapt::in(q), t)); }
/// The root with positive real part; √r i for a negative real.
inline lquat sqrt(const lquat& q) { return adapt::out(ref_math::sqrt(adapt::in(q))); }
/// e^w (cos |v| + v / |v| sin |v|).
inline lquat exp(const lquat& q) { return adapt::out(ref_math::exp(adapt::in(q))); }
/// ln r + n̂ φ; ln r + πi for a negative real.
inline lquat log(const lquat& q) { return adapt::out(ref_math::log(adapt::in(q))); }
/// v rotated by q / |q|: the sandwich q v q⁻¹ (any non-zero q).
inline vec3<L> rotate(const lquat& q, const vec3<L>& v) {
    const ref_math::rv<L> r = ref_math::rotate(adapt::in(q), ref_math::widen<L>(v));
    return {r.x, r.y, r.z};
}
}  // namespace reference

/// rotate's input with a general q: q = random_general(g, 6), v = random_vec3(g), and want, the
/// reference rotation of v by q / |q|.
template <class T>
struct general_rotation_case {
    quat<T> q;
    vec3<T> v;
    vec3<long double> want;
};
template <class T>
general_rotation_case<T> random_general_rotation(rng& g) {
    const quat<T> q = random_general<T>(g, 6);
    const vec3<T> v = random_vec3<T>(g);
    return {q, v, reference::rotate(ref(q), ref(v))};
}

/// The GLM bridge is hamilton/glm.hpp's (named fields, never GLM's w-first constructor), for
/// quat, vec3, mat3 and mat4; named here too so tests in this namespace say to_glm(x).
using hamilton::from_glm;
using hamilton::to_glm;

/// The largest error seen over a loop of random inputs and the input that produced it; a NaN error
/// is the worst of all and sticks. CHECK(w.ulps <= tolerance) after the loop, with INFO(w.input).
struct worst_error {
    double ulps = 0;
    std::string input;
    template <class Q>
    void add(double e, const Q& q) {
        if (hamilton::test::is_nan(ulps)) return;
        if (hamilton::test::is_nan(e) || e > ulps) {
            ulps = e;
            input = Catch::StringMaker<Q>::convert(q);
        }
    }
};

template <class T>
bool all_nan(const quat<T>& q) {
    return hamilton::test::is_nan(q.x) && hamilton::test::is_nan(q.y) && hamilton::test::is_nan(q.z) && hamilton::test::is_nan(q.w);
}

}  // namespace hamilton::test

namespace Catch {
template <class T>
struct StringMaker<hamilton::quat<T>>;
template <class T>
struct StringMaker<hamilton::vec3<T>>;
}  // namespace Catch

namespace hamilton::test {

/// Where denormals-are-zero applies: -ffast-math or -Ofast on SSE (float, double; g++ and clang link
/// start-up code that sets FTZ and DAZ; -ffinite-math-only alone does not). x87 long double has no
/// such mode.
template <class T>
constexpr bool daz_v = HAMILTON_TEST_DAZ && std::numeric_limits<T>::digits <= std::numeric_limits<double>::digits;

template <class V>
bool exact_or_recip(const V& got, const V& want, double ulps = 1);

/// CHECK_THAT(got, is_exactly(want)): got == want in IEEE builds. Under fast math (only there) the
/// claim is "within fast_math_ulps of want" instead, and says so: 1/sqrt(x) becomes rsqrt(x) and a
/// Newton step (g++, float) and x / y may become x · (1/y), so a result IEEE gives exactly (a unit
/// component, a power of two) can be an ulp off.
template <class V>
struct exact_matcher : Catch::MatcherBase<V> {
    V want;
    double fast_math_ulps;
    exact_matcher(const V& w, double u) : want(w), fast_math_ulps(u) {}
    bool match(const V& got) const override {
        return exact_or_recip(got, want, fast_math_ulps);
    }
    std::string describe() const override {
        const std::string w = Catch::Detail::stringify(want);
        if (!HAMILTON_TEST_FAST_MATH) return "== " + w;
        return "is within " + std::to_string(fast_math_ulps) + " ulps of " + w + " (fast math: rsqrt, reciprocals)";
    }
};
template <class V>
exact_matcher<V> is_exactly(const V& want, double fast_math_ulps = 1) {
    return exact_matcher<V>(want, fast_math_ulps);
}

}  // namespace hamilton::test

namespace Catch {
template <class T>
struct StringMaker<hamilton::quat<T>> {
    static std::string convert(const hamilton::quat<T>& q) {
        char b[160];
        std::snprintf(b, sizeof b, "quat{x=%.9Lg, y=%.9Lg, z=%.9Lg, w=%.9Lg}", (long double)q.x,
                      (long double)q.y, (long double)q.z, (long double)q.w);
        return b;
    }
};
template <class T>
struct StringMaker<hamilton::vec3<T>> {
    static std::string convert(const hamilton::vec3<T>& v) {
        char b[120];
        std::snprintf(b, sizeof b, "vec3{%.9Lg, %.9Lg, %.9Lg}", (long double)v.x, (long double)v.y,
                      (long double)v.z);
        return b;
    }
};
}  // namespace Catch

// Fast-math helpers: what a test reads from the bits where -ffast-math would fold the library call.
namespace hamilton::test {
/// The sign bit of v, read from the bits: g++ folds std::signbit(v) to v < 0 under
/// -fno-signed-zeros (part of -ffast-math), which says + for -0 and for every NaN.
template <class T>
bool sign_bit(T v) {
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, &v, sizeof v);
    constexpr int digits = std::numeric_limits<T>::digits;
    static_assert(digits == 24 || digits == 53 || digits == 64 || digits == 113, "IEEE or x87 format expected");
    // Little-endian: the sign is the top bit of the last byte of the value (byte 9 of x87's 10).
    constexpr std::size_t top = digits == 64 ? 9 : sizeof(T) - 1;
    return (raw[top] & 0x80u) != 0;
}
/// a and b are the same bits (NaN only as the same NaN). x87 long double has 6 padding bytes, so
/// there: equal values with equal signs of zero, or both NaN.
template <class T>
bool same_bits(T a, T b) {
    if constexpr (std::numeric_limits<T>::digits == 64)
        return (a == b && sign_bit(a) == sign_bit(b)) || (is_nan(a) && is_nan(b));
    else
        return std::memcmp(&a, &b, sizeof(T)) == 0;
}
template <class T>
bool same_bits(const vec3<T>& a, const vec3<T>& b) {
    return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z);
}
template <class T>
bool same_bits(const quat<T>& a, const quat<T>& b) {
    return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z) && same_bits(a.w, b.w);
}
/// A subnormal v (nonzero, below the smallest normal), read from the bits: under denormals-are-zero
/// v == 0 and std::fabs(v) < min cannot tell it from a zero.
template <class T>
bool is_subnormal(T v) {
    if (classify_bits(v) != fp_kind::finite) return false;
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, &v, sizeof v);
    raw[std::numeric_limits<T>::digits == 64 ? 9 : sizeof(T) - 1] &= 0x7fu;  // |v|
    bool nonzero = false;
    for (std::size_t i = 0; i < (std::numeric_limits<T>::digits == 64 ? 10 : sizeof(T)); ++i) nonzero = nonzero || raw[i];
    // The bits of |v| below those of the smallest normal, compared as integers byte by byte.
    const T m = std::numeric_limits<T>::min();
    unsigned char mraw[sizeof(T)];
    std::memcpy(mraw, &m, sizeof m);
    for (std::size_t i = (std::numeric_limits<T>::digits == 64 ? 10 : sizeof(T)); i-- > 0;)
        if (raw[i] != mraw[i]) return nonzero && raw[i] < mraw[i];
    return false;
}
}  // namespace hamilton::test

namespace hamilton::test {
/// A result IEEE arithmetic gives exactly (a unit component, an identity): equal to want, or under
/// fast math (recip: g++ computes a float 1/sqrt(x) as rsqrt(x) and one Newton step, and x / y may
/// become x · (1/y)) within `ulps` of want's magnitude.
/// V is T, quat<T> or vec3<T>.
template <class M>
struct is_matrix : std::false_type {};
template <class T>
struct is_matrix<mat3<T>> : std::true_type {};
template <class T>
struct is_matrix<mat4<T>> : std::true_type {};
template <class D>
struct is_dualquat : std::false_type {};
template <class T>
struct is_dualquat<dualquat<T>> : std::true_type {};

/// V is T, quat<T>, vec3<T>, mat3<T>, mat4<T> or dualquat<T>; a matrix's error is in ulps of its
/// largest entry, a dual quaternion's in ulps of its larger part.
template <class V>
bool exact_or_recip(const V& got, const V& want, double ulps) {
    if (!HAMILTON_TEST_FAST_MATH) return got == want;
    if constexpr (std::is_floating_point_v<V>) {
        return error_ulps(got, static_cast<long double>(want)) <= ulps;
    } else if constexpr (is_matrix<V>::value) {
        using T = typename V::value_type;
        long double mag = 0, d = 0;
        for (std::size_t i = 0; i < sizeof(want.data) / sizeof(want.data[0]); ++i) {
            mag = std::max(mag, std::fabs((long double)want.data[i]));
            d = std::max(d, component_error((long double)got.data[i], (long double)want.data[i]));
        }
        return d / (std::max(mag, (long double)std::numeric_limits<T>::min()) * (long double)eps<T>) <= ulps;
    } else if constexpr (is_dualquat<V>::value) {
        const long double scale = std::max(length(ref(want.real)), length(ref(want.dual)));
        return error_ulps_of(got.real, ref(want.real), scale) <= ulps && error_ulps_of(got.dual, ref(want.dual), scale) <= ulps;
    } else {
        return error_ulps(got, ref(want)) <= ulps;
    }
}
}  // namespace hamilton::test
