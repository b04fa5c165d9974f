// SPDX-License-Identifier: MIT
// Parity with GLM 0.9.9.8 (glm::quat / glm::dquat) for the core algebra, on seeded random inputs
// where GLM is right; and, where GLM is wrong, a test that CHECKs GLM's wrong answer (so the test
// documents it, and notices if GLM changes) and checks ours against the long double reference.
// Values cross the bridge by named fields only (to_glm / from_glm), never GLM's w-first constructor.
#include "support/support.hpp"

#include <glm/ext/quaternion_exponential.hpp>
#include <glm/gtc/quaternion.hpp>

using namespace hamilton;
using namespace hamilton::test;
namespace ref_ = hamilton::test::reference;
using lquat = quat<long double>;

namespace {

// Infinities read from the bits: -ffinite-math-only folds x == inf to false.
template <class T>
bool is_plus_inf(T x) {
    return hamilton::test::is_inf(x) && !hamilton::test::sign_bit(x);
}
template <class T>
bool is_minus_inf(T x) {
    return hamilton::test::is_inf(x) && hamilton::test::sign_bit(x);
}
// The value as run-time data, hidden from the optimizer: fast math would otherwise fold GLM's
// formulas on the test's constants (sqrt(x · x) into |x|, ...), which is not what GLM computes on
// a game's data. The same value in every build.
template <class T>
T opaque(T v) {
    volatile T copy = v;
    return copy;
}
template <class T>
quat<T> opaque(const quat<T>& q) {
    return {opaque(q.x), opaque(q.y), opaque(q.z), opaque(q.w)};
}
// GLM's wrong answers on overflow are IEEE infinities and NaN; fast math computes GLM's sqrt and
// 1/sqrt of inf through reciprocal estimates (recip: g++ float rsqrt + one Newton step, clang float
// x · rsqrt(x)), where rsqrt(inf) = 0 makes inf · 0 = NaN. Each names its fast-math answers:
//  - GLM's length of a quaternion whose |q|² overflows: +inf; fast math: +inf or NaN (clang float).
template <class T>
bool glm_length_overflow(T l) {
    return is_plus_inf(l) || (HAMILTON_TEST_FAST_MATH && hamilton::test::is_nan(l));
}
//  - GLM's normalize of it: q · (1 / inf) = 0; fast math: each component 0 or NaN (g++ float), or
//    GLM's identity for a length that is not > 0 (clang float, the length being NaN).
template <class T>
bool glm_normalize_overflow(const quat<T>& g) {
    if (g == quat<T>{0, 0, 0, 0}) return true;
    if (!HAMILTON_TEST_FAST_MATH) return false;
    if (g == quat<T>{}) return true;
    for (const T c : {g.x, g.y, g.z, g.w})
        if (!(hamilton::test::is_nan(c) || c == T(0))) return false;
    return true;
}
constexpr int n_random = 4000;

template <class T>
bool glm_any_nan(const glm::qua<T, glm::defaultp>& g) {
    return hamilton::test::is_nan(g.x) || hamilton::test::is_nan(g.y) || hamilton::test::is_nan(g.z) || hamilton::test::is_nan(g.w);
}
}  // namespace

// ---------------------------------------------------------------------------------------------
// Parity where GLM is right

TEMPLATE_TEST_CASE("parity: * + - conjugate dot length inverse normalize agree with GLM", "[glm][parity][random]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(101);
    worst_error w_mul, w_add, w_conj, w_dot, w_len, w_inv, w_norm;
    for (int n = 0; n < n_random; ++n) {
        const quat<T> p = random_general<T>(g, 3), q = random_general<T>(g, 3);
        const auto gp = to_glm(p), gq = to_glm(q);
        w_mul.add(error_ulps(p * q, ref(from_glm(gp * gq))), p);
        const long double sum_scale = ref_::abs(ref(p)) + ref_::abs(ref(q));
        w_add.add(error_ulps_of(p + q, ref(from_glm(gp + gq)), sum_scale), p);
        w_add.add(error_ulps_of(p - q, ref(from_glm(gp - gq)), sum_scale), p);
        CHECK(-p == from_glm(-gp));
        CHECK(p * T(3) == from_glm(gp * T(3)));
        CHECK(conjugate(p) == from_glm(glm::conjugate(gp)));
        w_dot.add(error_ulps_of(quat<T>::real(dot(p, q)), lquat::real(glm::dot(gp, gq)),
                                ref_::abs(ref(p)) * ref_::abs(ref(q))),
                  p);
        w_len.add(error_ulps(length(p), (long double)glm::length(gp)), p);
        w_inv.add(error_ulps(inverse(p), ref(from_glm(glm::inverse(gp)))), p);
        w_norm.add(error_ulps(normalize(p), ref(from_glm(glm::normalize(gp)))), p);
    }
    INFO("worst * " << w_mul.input << "; + " << w_add.input << "; dot " << w_dot.input << "; length "
                    << w_len.input << "; inverse " << w_inv.input << "; normalize " << w_norm.input);
    CHECK(w_mul.ulps <= ulps::arithmetic);
    CHECK(w_add.ulps <= ulps::arithmetic);
    CHECK(w_dot.ulps <= ulps::arithmetic);
    CHECK(w_len.ulps <= ulps::arithmetic);
    CHECK(w_inv.ulps <= ulps::division);
    CHECK(w_norm.ulps <= ulps::division);
}

TEMPLATE_TEST_CASE("parity: exp of pure quaternions, log, and sqrt/pow where GLM's branch is right",
                   "[glm][parity][random]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(102);
    worst_error w_exp, w_log, w_sqrt, w_pow;
    int pow_cases = 0;
    for (int n = 0; n < n_random; ++n) {
        // exp: GLM ignores w, so only pure quaternions with |v| above GLM's epsilon cut agree.
        const quat<T> v = quat<T>::pure(random_vec3<T>(g, 4));
        if (length(vector_part(v)) > T(1e-3)) w_exp.add(error_ulps(exp(v), ref(from_glm(glm::exp(to_glm(v))))), v);
        // log: agrees while |v| is above GLM's epsilon cut (absolute, not relative) and |q|² in range.
        const quat<T> q = random_general<T>(g, 3);
        w_log.add(error_ulps(log(q), ref(from_glm(glm::log(to_glm(q))))), q);
        // sqrt and pow: agree while w > −cos(½)|q| (else GLM loses w's sign) and |v|² > epsilon.
        const quat<T> r = random_general<T>(g, 1);
        if (r.w > T(-0.87) * length(r) && length_squared(vector_part(r)) > T(1e-3)) {
            ++pow_cases;
            w_sqrt.add(error_ulps(sqrt(r), ref(from_glm(glm::sqrt(to_glm(r))))), r);
            const T t = uniform<T>(g, -2, 2);
            w_pow.add(error_ulps(pow(r, t), ref(from_glm(glm::pow(to_glm(r), t)))), r);
        }
    }
    INFO("worst exp " << w_exp.input << "; log " << w_log.input << "; sqrt " << w_sqrt.input << "; pow "
                      << w_pow.input);
    CHECK(pow_cases > n_random / 2);
    CHECK(w_exp.ulps <= ulps::transcendental);
    CHECK(w_log.ulps <= ulps::transcendental);
    CHECK(w_sqrt.ulps <= ulps::transcendental);
    CHECK(w_pow.ulps <= ulps::transcendental);
}

// ---------------------------------------------------------------------------------------------
// Where GLM 0.9.9.8 is wrong: GLM's answer, then ours against the reference

TEMPLATE_TEST_CASE("GLM wrong: glm::exp drops e^w and returns 0 for a zero or tiny vector part",
                   "[glm][glm_wrong][exp]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    using Q = quat<T>;
    // exp(0): GLM returns a value-initialised glm::qua, all zeros (ext/quaternion_exponential.inl).
    CHECK(from_glm(glm::exp(to_glm(Q{0, 0, 0, 0}))) == Q{0, 0, 0, 0});
    CHECK(exp(Q{0, 0, 0, 0}) == Q{});
    // So exp(log(1)) is 0 in GLM, 1 in hamilton.
    CHECK(from_glm(glm::exp(glm::log(to_glm(Q{})))) == Q{0, 0, 0, 0});
    CHECK(exp(log(Q{})) == Q{});
    // exp(1): GLM 0, right e.
    CHECK(from_glm(glm::exp(to_glm(Q::real(1)))) == Q{0, 0, 0, 0});
    CHECK(error_ulps(exp(Q::real(1)), lquat::real(std::exp(1.0L))) <= ulps::transcendental);
    // exp(2 + i): GLM cos 1 + i sin 1 (the e² factor dropped), right e²(cos 1 + i sin 1).
    const Q q{1, 0, 0, 2};
    CHECK(error_ulps(from_glm(glm::exp(to_glm(q))), lquat{std::sin(1.0L), 0, 0, std::cos(1.0L)}) <=
          ulps::transcendental);
    CHECK(error_ulps(exp(q), ref_::exp(ref(q))) <= ulps::transcendental);
    // exp of a vector part below epsilon: GLM 0, right 1 + v.
    const Q tiny{eps<T> / 8, 0, 0, 0};
    CHECK(from_glm(glm::exp(to_glm(tiny))) == Q{0, 0, 0, 0});
    CHECK(error_ulps(exp(tiny), ref_::exp(ref(tiny))) <= ulps::transcendental);
    CHECK(exp(tiny).x == tiny.x);
}

TEMPLATE_TEST_CASE("GLM wrong: glm::sqrt and glm::pow return NaN for negative reals and just off them",
                   "[glm][glm_wrong][sqrt]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    using Q = quat<T>;
    // sqrt(−4): GLM takes std::pow(−4, ½) = NaN; right 2i.
    CHECK(hamilton::test::is_nan(glm::sqrt(to_glm(Q::real(-4))).w));
    CHECK(sqrt(Q::real(-4)) == Q{2, 0, 0, 0});
    CHECK(hamilton::test::is_nan(glm::pow(to_glm(Q::real(-4)), T(0.5)).w));
    CHECK(error_ulps(pow(Q::real(-4), T(0.5)), lquat{2, 0, 0, 0}) <= ulps::transcendental);
    // −1 + εi with ε² below epsilon (1e-9 in double, 1e-4 in float): GLM NaN; right ≈ ε/2 + i.
    const Q q{std::sqrt(eps<T>) / 4, 0, 0, -1};
    CHECK(hamilton::test::is_nan(glm::sqrt(to_glm(q)).w));
    const lquat want = ref_::sqrt(ref(q));
    CHECK(error_ulps(sqrt(q), want) <= ulps::transcendental);
    CHECK(error_ulps(sqrt(q).w, want.w) <= ulps::transcendental);
    const Q q9{T(1e-9), 0, 0, -1};
    CHECK(hamilton::test::is_nan(glm::sqrt(to_glm(q9)).w));
    CHECK(error_ulps(sqrt(q9), ref_::sqrt(ref(q9))) <= ulps::transcendental);
}

TEMPLATE_TEST_CASE("GLM wrong: glm::sqrt/glm::pow lose the sign of w when w < -cos(1/2)|q| (the mirror root)",
                   "[glm][glm_wrong][sqrt][pow]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    using Q = quat<T>;
    // sqrt(−0.9 + 0.1i): GLM's root squares to +0.9 + 0.1i; ours squares to −0.9 + 0.1i.
    const Q q{T(0.1), 0, 0, T(-0.9)};
    const Q s_glm = from_glm(glm::sqrt(to_glm(q)));
    const lquat mirror{(long double)q.x, 0, 0, -(long double)q.w};
    CHECK(error_ulps(s_glm * s_glm, mirror) <= ulps::transcendental);  // GLM: the mirror 0.9 + 0.1i
    CHECK(length(s_glm * s_glm - q) > T(1.7));
    CHECK(error_ulps(sqrt(q), ref_::sqrt(ref(q))) <= ulps::transcendental);
    CHECK(error_ulps(sqrt(q) * sqrt(q), ref(q)) <= ulps::transcendental);
    // Even pow(q, 1) is not q in GLM: pow(−1 + 0.001i, 1) = 1 + 0.001i.
    const Q p{T(0.001), 0, 0, -1};
    const Q p1 = from_glm(glm::pow(to_glm(p), T(1)));
    CHECK(error_ulps(p1, lquat{(long double)p.x, 0, 0, 1}) <= ulps::transcendental);
    CHECK(pow(p, 1) == p);
    // Every such q: GLM's sqrt squares to the mirror (w negated), ours to q.
    rng g(103);
    int mirrored = 0, tested = 0;
    worst_error w;
    for (int n = 0; n < 1000; ++n) {
        // |q| in [1, 10], angle φ = atan2(|v|, w) in [2.7, 3.1]: w/|q| < −0.9 and |v|² > 1e-3.
        const T phi = uniform<T>(g, T(2.7), T(3.1)), mag = uniform<T>(g, 1, 10);
        const Q r{normalize(random_vec3<T>(g)) * (mag * std::sin(phi)), mag * std::cos(phi)};
        ++tested;
        const Q sg = from_glm(glm::sqrt(to_glm(r)));
        mirrored += error_ulps(sg * sg, lquat{(long double)r.x, (long double)r.y, (long double)r.z, -(long double)r.w}) <=
                    ulps::transcendental;
        const Q s = sqrt(r);
        w.add(error_ulps(s, ref_::sqrt(ref(r))), r);
        w.add(error_ulps(s * s, ref(r)), r);
    }
    INFO("worst " << w.input);
    CHECK(mirrored == tested);
    CHECK(w.ulps <= ulps::transcendental);
}

TEMPLATE_TEST_CASE("GLM wrong: glm::sqrt/glm::pow collapse tiny angles (and tiny quaternions) to a real",
                   "[glm][glm_wrong][sqrt][pow]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    using Q = quat<T>;
    // A rotation by a below √epsilon: GLM's square root is exactly 1, right cos(a/2) + i sin(a/2).
    const T a = std::sqrt(eps<T>) / 8;
    const Q q{std::sin(a), 0, 0, std::cos(a)};
    CHECK(from_glm(glm::sqrt(to_glm(q))) == Q{0, 0, 0, 1});
    const lquat want = ref_::sqrt(ref(q));
    CHECK(error_ulps(from_glm(glm::sqrt(to_glm(q))), want) > 100);
    CHECK(error_ulps(sqrt(q), want) <= ulps::transcendental);
    CHECK(error_ulps(pow(q, T(0.5)), want) <= ulps::transcendental);
    // GLM's cut is on |v|² in absolute terms, so a small quaternion loses a large angle:
    // sqrt(s (cos 0.4 + i sin 0.4)) with s² |sin 0.4|² below epsilon comes back real.
    const T s = std::sqrt(eps<T>) / 4;
    const Q small{s * std::sin(T(0.4)), 0, 0, s * std::cos(T(0.4))};
    const Q sg = from_glm(glm::sqrt(to_glm(small)));
    CHECK(sg.x == 0);
    CHECK(sg.w > 0);
    const lquat want_small = ref_::sqrt(ref(small));
    CHECK(error_ulps(sg, want_small) > 1e5);
    CHECK(error_ulps(sqrt(small), want_small) <= ulps::transcendental);
}

TEMPLATE_TEST_CASE("GLM wrong: glm::sqrt(0) and glm::pow(0, t) are NaN", "[glm][glm_wrong][sqrt][pow]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    using Q = quat<T>;
    const Q zero{0, 0, 0, 0};
    CHECK(glm_any_nan(glm::sqrt(to_glm(opaque(zero)))));
    CHECK(glm_any_nan(glm::pow(to_glm(opaque(zero)), T(2))));
    CHECK(sqrt(zero) == zero);
    CHECK(pow(zero, 2) == zero);
}

TEMPLATE_TEST_CASE("GLM wrong: glm::length overflows and underflows", "[glm][glm_wrong][length]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    using Q = quat<T>;
    // Components whose squares overflow (1e30 in float, 1e200 in double) or underflow to 0.
    const T big = std::sqrt(std::numeric_limits<T>::max()) * 100, tiny = std::sqrt(std::numeric_limits<T>::denorm_min()) / 4;
    const Q b{big, big, 0, 0};
    CHECK(glm_length_overflow(glm::length(to_glm(opaque(b)))));
    CHECK(error_ulps(length(b), ref_::abs(ref(b))) <= ulps::arithmetic);
    // Components whose squares underflow to 0.
    const Q t{tiny, 0, 0, 0};
    CHECK(glm::length(to_glm(opaque(t))) == 0);
    CHECK(exact_or_recip(length(t), tiny));  // fast math: recip (clang float sqrt estimate)
    // Squares in the denormals: GLM loses digits.
    const Q d{std::sqrt(std::numeric_limits<T>::min()) / T(1.0e3), 0, 0, 0};
    CHECK(error_ulps(glm::length(to_glm(d)), (long double)d.x) > 100);
    CHECK(length(d) == d.x);
    // The example, in float.
    CHECK(glm_length_overflow(glm::length(to_glm(opaque(quatf{1e30f, 1e30f, 0, 0})))));
    CHECK(error_ulps(length(quatf{1e30f, 1e30f, 0, 0}), std::sqrt(2.0L) * 1e30L) <= ulps::arithmetic);
}

TEMPLATE_TEST_CASE("GLM wrong: glm::normalize of huge gives 0, of tiny gives the identity", "[glm][glm_wrong][normalize]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    using Q = quat<T>;
    const T big = std::sqrt(std::numeric_limits<T>::max()) * 100, tiny = std::sqrt(std::numeric_limits<T>::denorm_min()) / 4;
    const Q b{big, big, 0, 0};
    CHECK(glm_normalize_overflow(from_glm(glm::normalize(to_glm(opaque(b))))));
    CHECK(error_ulps(normalize(b), lquat{std::sqrt(0.5L), std::sqrt(0.5L), 0, 0}) <= ulps::division);
    const Q m{std::numeric_limits<T>::max(), 0, 0, 0};
    CHECK(glm_normalize_overflow(from_glm(glm::normalize(to_glm(opaque(m))))));
    // Exact in IEEE; within an ulp under fast math (recip).
    CHECK(exact_or_recip(normalize(m), Q{1, 0, 0, 0}));
    // A tiny j: GLM returns the identity 1 (its length underflowed to 0), right j.
    const Q t{0, tiny, 0, 0};
    CHECK(from_glm(glm::normalize(to_glm(t))) == Q{0, 0, 0, 1});
    CHECK(exact_or_recip(normalize(t), Q{0, 1, 0, 0}));
    // The example (0, 0, 0, 1e-30) happens to come out right in GLM too.
    CHECK(from_glm(glm::normalize(to_glm(quatf{0, 0, 0, 1e-30f}))) == quatf{0, 0, 0, 1});
    CHECK(exact_or_recip(normalize(quatf{0, 0, 0, 1e-30f}), quatf{0, 0, 0, 1}));
}

TEMPLATE_TEST_CASE("GLM wrong: glm::inverse of huge gives 0, of tiny gives inf and NaN", "[glm][glm_wrong][inverse]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    using Q = quat<T>;
    // 1e20 i in float, 1e160 i in double: |q|² overflows, so GLM divides by inf.
    const T big = std::sqrt(std::numeric_limits<T>::max()) * 100;
    const Q b{big, 0, 0, 0};
    CHECK(from_glm(glm::inverse(to_glm(b))) == Q{0, 0, 0, 0});
    CHECK(error_ulps(inverse(b), ref_::inv(ref(b))) <= ulps::division);
    // 1e-25 i in float: |q|² underflows to 0, GLM divides by 0; the right answer −1e25 i is finite.
    const T tiny = std::sqrt(std::numeric_limits<T>::denorm_min()) / 4;
    const Q t{tiny, 0, 0, 0};
    const auto gt = glm::inverse(to_glm(t));
    CHECK(is_minus_inf(gt.x));
    CHECK(hamilton::test::is_nan(gt.w));
    CHECK(error_ulps(inverse(t), ref_::inv(ref(t))) <= ulps::division);
}

TEMPLATE_TEST_CASE("GLM wrong: glm::log overflows, drops tiny vector parts, picks the wrong axis, log(0) = +inf",
                   "[glm][glm_wrong][log]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    using Q = quat<T>;
    // |q|² overflows: 1e20 + 1e20 i in float. GLM's real part is inf; right ln(√2 · 1e20) = 46.4.
    const T big = std::sqrt(std::numeric_limits<T>::max()) * 100;
    const Q b{big, 0, 0, big};
    const T glm_log_w = glm::log(to_glm(opaque(b))).w;
    // Fast math: +inf, or another wrong value where the optimizer rewrites GLM's formula (clang
    // float: 48.97 = ln |x|, the w² term lost; 59000 ulps off): more than 1000 ulps off.
    CAPTURE(glm_log_w);
    CHECK((is_plus_inf(glm_log_w) ||
           (HAMILTON_TEST_FAST_MATH && error_ulps(glm_log_w, ref_::log(ref(b)).w) > 1000)));
    CHECK(error_ulps(log(b), ref_::log(ref(b))) <= ulps::transcendental);
    // log(0): GLM (inf, inf, inf, inf); right −inf + 0i, as std::log(0) = −inf.
    const auto g0 = glm::log(to_glm(Q{0, 0, 0, 0}));
    CHECK(is_plus_inf(g0.w));
    CHECK(is_plus_inf(g0.x));
    CHECK(log(Q{0, 0, 0, 0}) == Q{0, 0, 0, -inf_v<T>});
    // 1 + εi with ε below epsilon: GLM 0, right ≈ εi.
    const Q near1{eps<T> / 8, 0, 0, 1};
    CHECK(from_glm(glm::log(to_glm(near1))) == Q{0, 0, 0, 0});
    CHECK(error_ulps(log(near1), ref_::log(ref(near1))) <= ulps::transcendental);
    // A small quaternion at angle 1: GLM keeps only ln w (the vector part is under its absolute cut).
    const T s = eps<T> / 4;
    const Q small{s * std::sin(T(1)), 0, 0, s * std::cos(T(1))};
    const Q gs = from_glm(glm::log(to_glm(small)));
    CHECK(gs.x == 0);
    CHECK(error_ulps(gs.w, (long double)std::log((long double)small.w)) <= ulps::transcendental);  // ln w, not ln|q|
    CHECK(error_ulps(log(small), ref_::log(ref(small))) <= ulps::transcendental);
    CHECK(error_ulps(log(small), lquat{1, 0, 0, std::log((long double)length(small))}) <= ulps::transcendental);
    // −1 + εj: GLM π i (a fixed axis), right ≈ π j.
    const Q nj{0, eps<T> / 8, 0, -1};
    const Q gj = from_glm(glm::log(to_glm(nj)));
    CHECK(gj.x == hamilton::pi<T>);
    CHECK(gj.y == 0);
    CHECK(error_ulps(log(nj), ref_::log(ref(nj))) <= ulps::transcendental);
    CHECK(log(nj).y > T(3.14));
}

TEMPLATE_TEST_CASE("GLM wrong: glm::sqrt of a huge quaternion is NaN", "[glm][glm_wrong][sqrt]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    using Q = quat<T>;
    const T big = std::sqrt(std::numeric_limits<T>::max()) * 100;
    const Q b{big, 0, 0, big};
    CHECK(glm_any_nan(glm::sqrt(to_glm(b))));
    CHECK(error_ulps(sqrt(b), ref_::sqrt(ref(b))) <= ulps::transcendental);
    CHECK(error_ulps(pow(b, T(0.5)), ref_::sqrt(ref(b))) <= ulps::transcendental);
}
