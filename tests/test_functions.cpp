// SPDX-License-Identifier: MIT
// functions.hpp: exp, log, pow and sqrt of general quaternions (source document sections 11 and 12),
// against closed forms, the long double reference (tests/support/support.hpp) and their identities.
#include "support/support.hpp"

using namespace hamilton;
using namespace hamilton::literals;
using namespace hamilton::test;
namespace ref_ = hamilton::test::reference;
using lquat = quat<long double>;

namespace {
constexpr int n_random = 4000;

const long double sqrt_half = std::sqrt(0.5L);
const long double pi_l = 3.141592653589793238462643383279502884L;

// The exponent range e of random_general (magnitudes 10^-e .. 10^e) that keeps every result of
// sqrt, log and exp(log) normal: 30 for float, 300 for double, 4000 for long double.
template <class T>
constexpr int wide = std::numeric_limits<T>::max_exponent10 - 8;
}  // namespace

// ---------------------------------------------------------------------------------------------
// sqrt: the document's branch rule and its worked example

TEMPLATE_TEST_CASE("sqrt(i) = sqrt2/2 + sqrt2/2 i, the document's sqrt2 + sqrt2 i squares to 4i, not i",
                   "[functions][sqrt][document]", HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    using Q = quat<T>;
    const Q i{1, 0, 0, 0};
    const Q s = sqrt(i);
    CHECK(error_ulps(s, lquat{sqrt_half, 0, 0, sqrt_half}) <= ulps::transcendental);
    CHECK(error_ulps(s * s, ref(i)) <= ulps::transcendental);
    // Section 11 solves a² = ½ as a = √2 instead of a = √2/2: that q squares to 4i.
    const T r2 = std::sqrt(T(2));
    const Q document{r2, 0, 0, r2};
    CHECK(error_ulps(document * document, lquat{4, 0, 0, 0}) <= ulps::arithmetic);
    CHECK(length(document * document - i) > T(2.9));
    // The other root of i the section finds is −(√2/2)(1 + i), with negative real part.
    CHECK(error_ulps((-s) * (-s), ref(i)) <= ulps::transcendental);
    CHECK(s.w > 0);
}

TEMPLATE_TEST_CASE("sqrt branch rule: positive real part, -r gives +sqrtr i, sqrt(0) = 0", "[functions][sqrt]",
                   HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    using Q = quat<T>;
    CHECK(sqrt(Q::real(4)) == Q::real(2));
    CHECK(sqrt(Q::real(-4)) == Q{2, 0, 0, 0});
    CHECK(sqrt(Q::real(-1)) == Q{1, 0, 0, 0});
    CHECK(sqrt(Q::real(-T(0.25))) == Q{T(0.5), 0, 0, 0});
    CHECK(sqrt(Q{0, 0, 0, 0}) == Q{0, 0, 0, 0});
    CHECK(sqrt(Q{-T(0), 0, -T(0), -T(0)}) == Q{0, 0, 0, 0});
    CHECK(sqrt(Q{}) == Q{});
    // sqrt(−i) = √2/2 − √2/2 i, sqrt(j), sqrt(−4k) = √2 − √2 k.
    CHECK(error_ulps(sqrt(Q{-1, 0, 0, 0}), lquat{-sqrt_half, 0, 0, sqrt_half}) <= ulps::transcendental);
    CHECK(error_ulps(sqrt(Q{0, 1, 0, 0}), lquat{0, sqrt_half, 0, sqrt_half}) <= ulps::transcendental);
    CHECK(error_ulps(sqrt(Q{0, 0, -4, 0}), lquat{0, 0, -std::sqrt(2.0L), std::sqrt(2.0L)}) <= ulps::transcendental);
    // Random inputs: the root has positive real part and squares back to q.
    rng g(21);
    worst_error w_ref, w_sq;
    int nonpositive = 0;
    for (int n = 0; n < n_random; ++n) {
        const Q q = random_general<T>(g, 2);
        const Q s = sqrt(q);
        nonpositive += !(s.w > 0);
        if constexpr (!std::is_same_v<T, long double>) w_ref.add(error_ulps(s, ref_::sqrt(ref(q))), q);
        w_sq.add(error_ulps(s * s, ref(q)), q);
    }
    INFO("worst against reference " << w_ref.input << ", worst sqrt² " << w_sq.input);
    CHECK(nonpositive == 0);
    CHECK(w_ref.ulps <= ulps::transcendental);
    CHECK(w_sq.ulps <= ulps::transcendental);
}

TEMPLATE_TEST_CASE("sqrt just off the negative real axis: -1 + eps u keeps every digit", "[functions][sqrt]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    using Q = quat<T>;
    // −1 + 1e-9 i: the root is ≈ 5e-10 + i. The textbook a = √((|q| + w)/2) gives a = 0 here
    // (|q| + w cancels to 0) and then divides by it.
    const Q q0{T(1e-9), 0, 0, -1};
    const Q s0 = sqrt(q0);
    const lquat r0 = ref_::sqrt(ref(q0));
    CHECK(s0.w > 0);
    CHECK(error_ulps(s0.w, r0.w) <= ulps::transcendental);  // the tiny real part, to ulps of itself
    CHECK(error_ulps(s0, r0) <= ulps::transcendental);
    CHECK(error_ulps(s0 * s0, ref(q0)) <= ulps::transcendental);
    rng g(22);
    worst_error w_ref, w_re, w_sq;
    for (int k = 1; k < std::numeric_limits<T>::digits + 40; ++k) {
        for (int n = 0; n < 20; ++n) {
            const vec3<T> u = normalize(random_vec3<T>(g));
            const T r = uniform<T>(g, T(0.5), T(4));
            const Q q{u * std::ldexp(r, -k), -r};
            const Q s = sqrt(q);
            const lquat want = ref_::sqrt(ref(q));
            w_ref.add(error_ulps(s, want), q);
            w_re.add(error_ulps(s.w, want.w), q);
            w_sq.add(error_ulps(s * s, ref(q)), q);
        }
    }
    INFO("worst " << w_ref.input << ", worst real part " << w_re.input << ", worst sqrt² " << w_sq.input);
    CHECK(w_ref.ulps <= ulps::transcendental);
    CHECK(w_re.ulps <= ulps::transcendental);
    CHECK(w_sq.ulps <= ulps::transcendental);
}

TEMPLATE_TEST_CASE("sqrt over the whole exponent range, denormals and max finite", "[functions][sqrt][range]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    using Q = quat<T>;
    const T max = std::numeric_limits<T>::max(), dmin = std::numeric_limits<T>::denorm_min();
    rng g(23);
    worst_error w;
    for (int n = 0; n < n_random; ++n) {
        const Q q = random_general<T>(g, wide<T>);
        w.add(error_ulps(sqrt(q), ref_::sqrt(ref(q))), q);
    }
    INFO("worst " << w.input);
    CHECK(w.ulps <= ulps::transcendental);
    CHECK(error_ulps(sqrt(Q::real(max)), lquat::real(std::sqrt((long double)max))) <= ulps::transcendental);
    CHECK(error_ulps(sqrt(Q::real(-max)), lquat{std::sqrt((long double)max), 0, 0, 0}) <= ulps::transcendental);
    CHECK(error_ulps(sqrt(Q{max, 0, 0, max}), ref_::sqrt(ref(Q{max, 0, 0, max}))) <= ulps::transcendental);
    CHECK(error_ulps(sqrt(Q{max, max, max, -max}), ref_::sqrt(ref(Q{max, max, max, -max}))) <= ulps::transcendental);
    if (daz_v<T>) {  // fast math on SSE: denormals-are-zero reads these as zero, and sqrt(0) = 0
        CHECK(sqrt(Q::real(4 * dmin)) == Q{0, 0, 0, 0});
        CHECK(sqrt(Q{dmin, 0, 0, -dmin}) == Q{0, 0, 0, 0});
        CHECK(sqrt(Q{0, 0, 3 * dmin, 0}) == Q{0, 0, 0, 0});
    } else {
        CHECK(error_ulps(sqrt(Q::real(4 * dmin)), lquat::real(2 * std::sqrt((long double)dmin))) <= ulps::transcendental);
        CHECK(error_ulps(sqrt(Q{dmin, 0, 0, -dmin}), ref_::sqrt(ref(Q{dmin, 0, 0, -dmin}))) <= ulps::transcendental);
        CHECK(error_ulps(sqrt(Q{0, 0, 3 * dmin, 0}), ref_::sqrt(ref(Q{0, 0, 3 * dmin, 0}))) <= ulps::transcendental);
    }
}

TEMPLATE_TEST_CASE("sqrt of NaN and infinities", "[functions][sqrt][degenerate]", HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    using Q = quat<T>;
    const T inf = inf_v<T>;
    CHECK(all_nan(sqrt(Q{nan_v<T>, 0, 0, 1})));
    CHECK(all_nan(sqrt(Q{0, 0, 0, nan_v<T>})));
    CHECK(sqrt(Q::real(inf)) == Q::real(inf));
    CHECK(sqrt(Q::real(-inf)) == Q{inf, 0, 0, 0});
    CHECK(sqrt(Q{inf, 0, 0, 0}) == Q{inf, 0, 0, inf});
    CHECK(sqrt(Q{0, -inf, 0, 1}) == Q{0, -inf, 0, inf});
}

// ---------------------------------------------------------------------------------------------
// exp

TEMPLATE_TEST_CASE("exp: exp(0) = 1, exp(log 1) = 1, exp(1) = e, e^w is kept", "[functions][exp]",
                   HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    using Q = quat<T>;
    CHECK(exp(Q{0, 0, 0, 0}) == Q{});
    CHECK(exp(log(Q{})) == Q{});
    CHECK(error_ulps(exp(Q::real(1)), lquat::real(std::exp(1.0L))) <= ulps::transcendental);
    CHECK(error_ulps(exp(Q::real(-3)), lquat::real(std::exp(-3.0L))) <= ulps::transcendental);
    // e^(2 + i) = e² (cos 1 + i sin 1).
    const long double e2 = std::exp(2.0L);
    CHECK(error_ulps(exp(Q{1, 0, 0, 2}), lquat{e2 * std::sin(1.0L), 0, 0, e2 * std::cos(1.0L)}) <=
          ulps::transcendental);
    // e^(πi) = −1, e^(πj/2) = j.
    CHECK(error_ulps(exp(Q{hamilton::pi<T>, 0, 0, 0}), lquat::real(-1)) <= ulps::transcendental);
    CHECK(error_ulps(exp(Q{0, hamilton::pi<T> / 2, 0, 0}), lquat{0, 1, 0, 0}) <= ulps::transcendental);
    // A tiny vector part is kept exactly (no 0/0, no collapse to 1).
    CHECK(exp(Q{T(1e-20), 0, 0, 0}) == Q{T(1e-20), 0, 0, 1});
    const T dmin = std::numeric_limits<T>::denorm_min();
    CHECK(exp(Q{0, 0, dmin, 0}) == Q{0, 0, dmin, 1});
}

TEMPLATE_TEST_CASE("section 12: exp((theta/2) u) = cos theta/2 + u sin theta/2", "[functions][exp][document]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(31);
    worst_error w;
    for (int n = 0; n < n_random; ++n) {
        const vec3<T> u = normalize(random_vec3<T>(g));
        const T theta = uniform<T>(g, T(-7), T(7));
        const quat<T> q = quat<T>::pure(u * (theta / 2));
        const long double h = (long double)(theta / 2);  // the angle as the input holds it
        const auto U = ref(u);
        w.add(error_ulps(exp(q), lquat{U * std::sin(h), std::cos(h)}), q);
    }
    INFO("worst " << w.input);
    CHECK(w.ulps <= ulps::transcendental);
}

TEMPLATE_TEST_CASE("exp against the reference, including both sides of the small-angle cut",
                   "[functions][exp][random]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(32);
    worst_error w, w_cut;
    for (int n = 0; n < n_random; ++n) {
        const quat<T> q{random_vec3<T>(g, 4), uniform<T>(g, -20, 20)};
        w.add(error_ulps(exp(q), ref_::exp(ref(q))), q);
        // |v| within a factor 4 of the series cut 2^(-digits/4).
        const T theta = detail::sinc_cut<T> * std::ldexp(uniform<T>(g, 1, 2), static_cast<int>(g() % 4) - 2);
        const quat<T> c{normalize(random_vec3<T>(g)) * theta, uniform<T>(g, -2, 2)};
        w_cut.add(error_ulps(exp(c), ref_::exp(ref(c))), c);
    }
    INFO("worst " << w.input << ", worst near the cut " << w_cut.input);
    CHECK(w.ulps <= ulps::transcendental);
    CHECK(w_cut.ulps <= ulps::transcendental);
}

TEMPLATE_TEST_CASE("exp: overflow only where e^w does, NaN and infinite vectors", "[functions][exp][degenerate]",
                   HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    using Q = quat<T>;
    const T inf = inf_v<T>;
    const T big = T(std::numeric_limits<T>::max_exponent);  // e^big > 2^max_exponent overflows
    CHECK(exp(Q::real(big)) == Q::real(inf));  // inf + 0i, not inf + NaN i
    CHECK(exp(Q{1, 0, 0, big}).x == inf);
    CHECK(exp(Q{1, 0, 0, big}).w == inf);
    CHECK(exp(Q{1, 2, 3, -big}) == Q{0, 0, 0, 0});
    CHECK(exp(Q::real(-inf)) == Q{0, 0, 0, 0});
    CHECK(exp(Q::real(inf)) == Q::real(inf));
    CHECK(all_nan(exp(Q{0, 0, 0, nan_v<T>})));
    CHECK(all_nan(exp(Q{nan_v<T>, 0, 0, 0})));
    CHECK(detail::has_nan(exp(Q{inf, 0, 0, 0})));
}

// ---------------------------------------------------------------------------------------------
// log

TEMPLATE_TEST_CASE("log: principal branch, log(-r) = ln r + pii, log(0) = -inf", "[functions][log]",
                   HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    using Q = quat<T>;
    CHECK(log(Q{}) == Q{0, 0, 0, 0});
    CHECK(log(Q::real(-1)) == Q{hamilton::pi<T>, 0, 0, 0});
    CHECK(error_ulps(log(Q::real(-4)), lquat{pi_l, 0, 0, std::log(4.0L)}) <= ulps::transcendental);
    CHECK(error_ulps(log(Q::real(std::exp(T(1)))), lquat::real(1)) <= ulps::transcendental);
    CHECK(error_ulps(log(Q{1, 0, 0, 0}), lquat{pi_l / 2, 0, 0, 0}) <= ulps::transcendental);
    CHECK(error_ulps(log(Q{0, 0, -2, 0}), lquat{0, 0, -pi_l / 2, std::log(2.0L)}) <= ulps::transcendental);
    CHECK(log(Q{0, 0, 0, 0}) == Q{0, 0, 0, -inf_v<T>});
    CHECK(log(Q::real(inf_v<T>)) == Q::real(inf_v<T>));
    CHECK(all_nan(log(Q{0, nan_v<T>, 0, 1})));
    // Just off the negative real axis the axis is the vector part's, not i: log(−1 + tiny j) ≈ πj.
    const T tiny = std::sqrt(std::numeric_limits<T>::epsilon()) / 1000;
    CHECK(error_ulps(log(Q{0, tiny, 0, -1}), lquat{0, pi_l - (long double)tiny, 0, 0}) <= ulps::transcendental);
}

TEMPLATE_TEST_CASE("log of a unit quaternion near 1: the real part is ~0 to ulps of the tiny angle",
                   "[functions][log]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(41);
    worst_error w;
    for (int k = 1; k < std::numeric_limits<T>::digits + 20; ++k) {
        for (int n = 0; n < 20; ++n) {
            const vec3<T> u = normalize(random_vec3<T>(g));
            const T a = std::ldexp(uniform<T>(g, 1, 2), -k);
            const quat<T> q{u * std::sin(a), std::cos(a)};
            w.add(error_ulps(log(q), ref_::log(ref(q))), q);
        }
    }
    INFO("worst " << w.input);
    CHECK(w.ulps <= ulps::transcendental);
}

TEMPLATE_TEST_CASE("log against the reference over the whole exponent range, |vector_part(log q)| <= pi",
                   "[functions][log][random]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(42);
    worst_error w;
    int outside = 0;
    for (int n = 0; n < n_random; ++n) {
        const quat<T> q = random_general<T>(g, wide<T>);
        const quat<T> l = log(q);
        w.add(error_ulps(l, ref_::log(ref(q))), q);
        outside += length(vector_part(l)) > hamilton::pi<T> * (1 + 4 * eps<T>);
    }
    INFO("worst " << w.input);
    CHECK(w.ulps <= ulps::transcendental);
    CHECK(outside == 0);
    // The extremes: denormal and max-finite components, where |q|² is out of range.
    const T max = std::numeric_limits<T>::max(), dmin = std::numeric_limits<T>::denorm_min();
    for (const quat<T> q : {quat<T>{0, 0, 0, dmin}, quat<T>{dmin, 0, 0, -dmin}, quat<T>{0, 3 * dmin, 0, 4 * dmin},
                            quat<T>{max, 0, 0, 0}, quat<T>{max, max, max, max}, quat<T>{0, 0, -max, -max}}) {
        CAPTURE(q);
        if (daz_v<T> && std::fabs(q.w) < std::numeric_limits<T>::min() && std::fabs(q.x) < std::numeric_limits<T>::min() &&
            std::fabs(q.y) < std::numeric_limits<T>::min())
            CHECK(log(q) == quat<T>{0, 0, 0, -inf_v<T>});  // fast math, denormals-are-zero: log(0)
        else
            CHECK(error_ulps(log(q), ref_::log(ref(q))) <= ulps::transcendental);
    }
}

TEMPLATE_TEST_CASE("exp(log q) = q", "[functions][identity][random]", HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    rng g(43);
    worst_error w, w_wide;
    for (int n = 0; n < n_random; ++n) {
        const quat<T> q = random_general<T>(g, 1);
        w.add(error_ulps(exp(log(q)), ref(q)), q);
        // Over the whole range exp amplifies the rounding of its real part ln|q| by ln|q| (its
        // condition number), so there the identity holds to ulps × (1 + |ln|q||).
        const quat<T> p = random_general<T>(g, wide<T>);
        const auto cond = static_cast<double>(1 + std::fabs(std::log(static_cast<long double>(length(p)))));
        w_wide.add(error_ulps(exp(log(p)), ref(p)) / cond, p);
    }
    INFO("worst " << w.input << ", worst over the range " << w_wide.input);
    CHECK(w.ulps <= ulps::transcendental);
    CHECK(w_wide.ulps <= ulps::transcendental);
}

// ---------------------------------------------------------------------------------------------
// pow

TEMPLATE_TEST_CASE("pow: special exponents and bases", "[functions][pow]", HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    using Q = quat<T>;
    const Q q{1, -2, T(0.5), 3};
    CHECK(pow(q, 0) == Q{});
    CHECK(pow(Q{nan_v<T>, 0, 0, 0}, 0) == Q{});  // as std::pow(NaN, 0) = 1
    CHECK(pow(q, 1) == q);
    CHECK(pow(q, T(1)) == q);
    CHECK(pow(Q{0, 0, 0, 0}, 2) == Q{0, 0, 0, 0});
    CHECK(pow(Q{0, 0, 0, 0}, T(0.5)) == Q{0, 0, 0, 0});
    CHECK(pow(Q{0, 0, 0, 0}, -1) == Q::real(inf_v<T>));
    CHECK(all_nan(pow(Q{nan_v<T>, 0, 0, 0}, 2)));
    CHECK(all_nan(pow(q, nan_v<T>)));
    CHECK(error_ulps(pow(Q::real(-4), 0.5), lquat{2, 0, 0, 0}) <= ulps::transcendental);
    CHECK(error_ulps(pow(Q::real(-8), 1.0 / 3), ref_::polar_pow(lquat::real(-8), (long double)static_cast<T>(1.0 / 3))) <= ulps::transcendental);
    CHECK(error_ulps(pow(Q{1, 0, 0, 0}, 3), lquat{-1, 0, 0, 0}) <= ulps::transcendental);
    // Integer, float and double exponents all work.
    CHECK(error_ulps(pow(q, 2), ref_::mul(ref(q), ref(q))) <= ulps::transcendental);
    CHECK(error_ulps(pow(q, 2.0f), ref_::mul(ref(q), ref(q))) <= ulps::transcendental);
    CHECK(error_ulps(pow(q, 2.0), ref_::mul(ref(q), ref(q))) <= ulps::transcendental);
}

TEMPLATE_TEST_CASE("pow agrees with products, inverse and sqrt, pow(q, 1/2) = sqrt(q)", "[functions][pow][identity][random]",
                   HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    rng g(51);
    worst_error w_int, w_half, w_third;
    for (int n = 0; n < n_random; ++n) {
        const quat<T> q = random_general<T>(g, 2);
        const lquat Q = ref(q), Q2 = ref_::mul(Q, Q);
        w_int.add(error_ulps(pow(q, 2), Q2), q);
        w_int.add(error_ulps(pow(q, 3), ref_::mul(Q2, Q)), q);
        w_int.add(error_ulps(pow(q, -1), ref_::inv(Q)), q);
        w_int.add(error_ulps(pow(q, -2), ref_::inv(Q2)), q);
        w_half.add(error_ulps(pow(q, T(0.5)), ref(sqrt(q))), q);
        const quat<T> c = pow(q, T(1) / T(3));
        w_third.add(error_ulps(c * c * c, Q), q);
    }
    INFO("worst integer " << w_int.input << ", worst ½ " << w_half.input << ", worst ⅓ " << w_third.input);
    CHECK(w_int.ulps <= ulps::transcendental);
    CHECK(w_half.ulps <= ulps::transcendental);
    CHECK(w_third.ulps <= ulps::transcendental);
}

TEMPLATE_TEST_CASE("pow against the polar reference, whole exponent range", "[functions][pow][random]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(52);
    worst_error w, w_wide;
    for (int n = 0; n < n_random; ++n) {
        const quat<T> q = random_general<T>(g, 2);
        const T t = uniform<T>(g, -2, 2);
        w.add(error_ulps(pow(q, t), ref_::polar_pow(ref(q), (long double)t)), q);
        // Square roots and reciprocal square roots of huge and tiny quaternions stay accurate.
        const quat<T> p = random_general<T>(g, wide<T>);
        const T h = (g() & 1) ? T(0.5) : T(-0.5);
        w_wide.add(error_ulps(pow(p, h), ref_::polar_pow(ref(p), (long double)h)), p);
    }
    INFO("worst " << w.input << ", worst over the range " << w_wide.input);
    CHECK(w.ulps <= ulps::transcendental);
    CHECK(w_wide.ulps <= ulps::transcendental);
    // The extremes, where |q| itself rounds into the denormals or overflows but |q|^t does not.
    const T max = std::numeric_limits<T>::max(), dmin = std::numeric_limits<T>::denorm_min();
    for (const quat<T> q : {quat<T>{dmin, 0, 0, -dmin}, quat<T>{0, 3 * dmin, 0, 5 * dmin}, quat<T>{max, 0, 0, max},
                            quat<T>{max, max, -max, max}}) {
        for (const T t : {T(0.5), T(-0.5), T(1) / T(3), T(-0.25), T(0.75)}) {
            CAPTURE(q, t);
            if (daz_v<T> && std::fabs(q.w) < std::numeric_limits<T>::min())  // fast math, DAZ: pow(0, t)
                CHECK(pow(q, t) == (t > 0 ? quat<T>{0, 0, 0, 0} : quat<T>::real(inf_v<T>)));
            else
                CHECK(error_ulps(pow(q, t), ref_::polar_pow(ref(q), (long double)t)) <= ulps::transcendental);
        }
    }
}
