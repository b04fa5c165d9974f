// SPDX-License-Identifier: MIT
// slerp, nlerp, squad, angular-velocity integration and random rotations
// (interpolation.hpp), against a long double reference, GLM where GLM is right, and GLM's wrong
// answers where it is not.
#define GLM_ENABLE_EXPERIMENTAL
#include "support/support.hpp"

#include <hamilton/interpolation.hpp>
#include <hamilton/random.hpp>

#include <glm/gtx/quaternion.hpp>

#include <algorithm>
#include <vector>

using namespace hamilton;
using namespace hamilton::test;

namespace {

using L = long double;
using lquat = quat<L>;

/// The slerp reference a (a^-1 b)^t in long double, by the document's product formula and the
/// polar-form power (support's reference namespace, not hamilton's algorithms). a^-1 b is formed as
/// ā (b ∓ a) / |a|² ± 1: b ∓ a is exact in long double, so its small vector part near b = ±a keeps
/// full relative precision (ā b directly would not, and near a = -b without a flip that matters).
template <class T>
lquat ref_slerp(const quat<T>& a, const quat<T>& b, L t, bool shortest) {
    const lquat A = ref(a);
    lquat B = ref(b);
    if (shortest && dot(A, B) < 0) B = -B;
    const bool opposite = dot(A, B) < 0;
    const lquat D = opposite ? B + A : B - A;
    const L n = reference::norm2(A);
    lquat P = reference::mul(conjugate(A), D);
    P = lquat{P.x / n, P.y / n, P.z / n, P.w / n + (opposite ? L(-1) : L(1))};
    return reference::mul(A, reference::polar_pow(P, t));
}

/// The angle between two 4-vectors, 2 atan2(|a - b|, |a + b|), in long double.
inline L arc(const lquat& a, const lquat& b) {
    return 2 * std::atan2(reference::abs(a - b), reference::abs(a + b));
}

/// b = a turned by rot_angle about a random axis, computed in long double and rounded to T.
template <class T>
quat<T> turned(rng& g, const quat<T>& a, L rot_angle) {
    const vec3<L> axis = normalize(random_vec3<L>(g));
    const lquat r{axis * std::sin(rot_angle / 2), std::cos(rot_angle / 2)};
    return quat<T>(reference::mul(ref(a), r));
}

/// Pairs (a, b) covering every regime: random, close (down to 1e-7 rad and identical), and the
/// negatives of those (a ≈ -b).
template <class T>
std::vector<std::pair<quat<T>, quat<T>>> pairs(rng& g) {
    std::vector<std::pair<quat<T>, quat<T>>> out;
    for (int n = 0; n < 200; ++n) out.emplace_back(random_unit<T>(g), random_unit<T>(g));
    for (L angle : {L(1), L(1e-2), L(1e-4), L(1e-6), L(1e-7), L(3), L(3.14)}) {
        for (int n = 0; n < 20; ++n) {
            const quat<T> a = random_unit<T>(g);
            const quat<T> b = turned(g, a, angle);
            out.emplace_back(a, b);
            out.emplace_back(a, -b);
        }
    }
    for (int n = 0; n < 20; ++n) {
        const quat<T> a = random_unit<T>(g);
        out.emplace_back(a, a);
        out.emplace_back(a, -a);
    }
    return out;
}

template <class T>
const T ts[] = {T(0), T(0.125), T(0.25), T(0.4), T(0.5), T(0.6), T(0.75), T(0.875), T(1)};

template <class T>
bool is_unit(const quat<T>& q, double tolerance_ulps) {
    return std::fabs((double)(length(ref(q)) - 1)) <= tolerance_ulps * (double)eps<T>;
}

template <class T>
double same_rotation_ulps(const quat<T>& got, const lquat& want) {
    return std::min(error_ulps(got, want), error_ulps(got, -want));
}

}  // namespace

TEMPLATE_TEST_CASE("slerp and slerp_no_flip hit their endpoints exactly", "[interpolation][slerp]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(1);
    for (const auto& [a, b] : pairs<T>(g)) {
        CHECK(slerp(a, b, T(0)) == a);
        CHECK(slerp(a, b, T(1)) == (dot(a, b) < 0 ? -b : b));
        CHECK(slerp_no_flip(a, b, T(0)) == a);
        if (b != -a) CHECK(slerp_no_flip(a, b, T(1)) == b);
    }
}

TEMPLATE_TEST_CASE("slerp matches the long double reference at every angle, a ~ b and a ~ -b included",
                   "[interpolation][slerp]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(2);
    double worst = 0, worst_unit = 0;
    for (const auto& [a, b] : pairs<T>(g)) {
        for (T t : ts<T>) {
            const quat<T> r = slerp(a, b, t);
            const double e = error_ulps(r, ref_slerp(a, b, t, true));
            worst = std::max(worst, e);
            worst_unit = std::max(worst_unit, std::fabs((double)(length(ref(r)) - 1)) / (double)eps<T>);
            INFO("a = " << Catch::Detail::stringify(a) << ", b = " << Catch::Detail::stringify(b) << ", t = " << t);
            CHECK(e <= ulps::arithmetic);
            CHECK(is_unit(r, ulps::arithmetic));
        }
        // Extrapolation follows the same arc.
        // Extrapolation follows the same arc: float's polynomials up to |s| = 1 (t = -1 and t = 2),
        // <cmath> beyond.
        for (T t : {T(-0.5), T(1.5), T(-1), T(2), T(-1.25), T(2.25)})
            CHECK(error_ulps(slerp(a, b, t), ref_slerp(a, b, t, true)) <= ulps::division);
    }
    WARN("slerp: worst error " << worst << " ulps, worst |length - 1| " << worst_unit << " ulps");
}

TEMPLATE_TEST_CASE("slerp_no_flip follows the arc as given, also the long way near a = -b",
                   "[interpolation][slerp]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(3);
    for (const auto& [a, b] : pairs<T>(g)) {
        if (b == -a) continue;  // the documented full turn, below
        for (T t : ts<T>) {
            const quat<T> r = slerp_no_flip(a, b, t);
            INFO("a = " << Catch::Detail::stringify(a) << ", b = " << Catch::Detail::stringify(b) << ", t = " << t);
            CHECK(error_ulps(r, ref_slerp(a, b, t, false)) <= ulps::arithmetic);
            CHECK(is_unit(r, ulps::arithmetic));
        }
    }
    // a = -b exactly: the great circle is not determined; the documented choice is a full turn about
    // a's local z axis, a (cos πt + k sin πt).
    for (int n = 0; n < 20; ++n) {
        const quat<T> a = random_unit<T>(g);
        for (T t : ts<T>) {
            const L h = t * L(3.141592653589793238462643383279502884L);
            const lquat want = reference::mul(ref(a), lquat{0, 0, std::sin(h), std::cos(h)});
            CHECK(error_ulps(slerp_no_flip(a, -a, t), want) <= ulps::arithmetic);
        }
        CHECK(slerp_no_flip(a, -a, T(0)) == a);
    }
}

TEMPLATE_TEST_CASE("slerp turns at constant angular speed", "[interpolation][slerp]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(4);
    for (const auto& [a, b] : pairs<T>(g)) {
        const lquat A = ref(a), B = dot(a, b) < 0 ? -ref(b) : ref(b);
        const L total = arc(A, B);
        for (T t : ts<T>) {
            // The 4-D angle from a grows linearly in t; an absolute error of a few ulps in the unit
            // result is an absolute error of a few ulps in this angle.
            const L got = arc(A, ref(slerp(a, b, t)));
            CHECK(std::fabs((double)(got - t * total)) <= ulps::arithmetic * (double)eps<T>);
            if (b != -a) {
                const L got_long = arc(A, ref(slerp_no_flip(a, b, t)));
                CHECK(std::fabs((double)(got_long - t * arc(A, ref(b)))) <= ulps::arithmetic * (double)eps<T>);
            }
        }
    }
}

TEMPLATE_TEST_CASE("slerp is symmetric: slerp(a, b, t) is slerp(b, a, 1 - t)", "[interpolation][slerp]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(5);
    for (const auto& [a, b] : pairs<T>(g))
        for (T t : ts<T>) {
            // 1 - t is exact for these t. The shortest-arc flips differ (b vs a), so compare rotations.
            const quat<T> r = slerp(a, b, t);
            CHECK(same_rotation_ulps(slerp(b, a, T(1) - t), ref(r)) <= ulps::arithmetic);
            if (b != -a) CHECK(error_ulps(slerp_no_flip(b, a, T(1) - t), ref(slerp_no_flip(a, b, t))) <= ulps::arithmetic);
        }
}

TEMPLATE_TEST_CASE("slerp agrees with GLM's slerp, and mix with slerp_no_flip, where GLM is right",
                   "[interpolation][slerp][glm]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(6);
    for (int n = 0; n < 300; ++n) {
        const quat<T> a = random_unit<T>(g), b = random_unit<T>(g);
        for (T t : ts<T>) {
            const lquat want = ref_slerp(a, b, t, true);
            CHECK(error_ulps(from_glm(glm::slerp(to_glm(a), to_glm(b), t)), want) <= ulps::transcendental);
            CHECK(error_ulps(slerp(a, b, t), want) <= ulps::arithmetic);
            // mix() does not flip: it is slerp_no_flip, and right away from a = -b.
            if (std::fabs(dot(a, b)) < T(0.9))
                CHECK(error_ulps(from_glm(glm::mix(to_glm(a), to_glm(b), t)), ref(slerp_no_flip(a, b, t))) <=
                      ulps::transcendental);
        }
    }
}

TEMPLATE_TEST_CASE("GLM's mix returns 0 or NaN for opposite inputs and loses digits near them",
                   "[interpolation][slerp][glm]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    // a and -a exactly: cos θ = -1, sin(acos(-1)) is a rounding residue, and the two terms cancel.
    const quat<T> a{0, 0, 0, 1};
    const glm::qua<T, glm::defaultp> m = glm::mix(to_glm(a), to_glm(-a), T(0.5));
    CHECK(from_glm(m) == quat<T>{0, 0, 0, 0});  // GLM: the zero quaternion, not a rotation
    CHECK(is_unit(slerp_no_flip(a, -a, T(0.5)), 1));  // ours: the documented half of a full turn
    CHECK(error_ulps(slerp_no_flip(a, -a, T(0.5)), lquat{0, 0, 1, 0}) <= ulps::arithmetic);  // k
    // A unit quaternion whose |a|², rounded as GLM's dot sums it, exceeds 1: acos(< -1) is NaN.
    rng g(7);
    quat<T> b;
    do b = random_unit<T>(g); while (!(glm::dot(to_glm(b), to_glm(-b)) < T(-1)));
    CHECK(all_nan(from_glm(glm::mix(to_glm(b), to_glm(-b), T(0.25)))));
    CHECK(is_unit(slerp_no_flip(b, -b, T(0.25)), ulps::arithmetic));
    // Near opposite (1e-3 rad apart as rotations): acos(cos θ) near π and the division by a small
    // sin θ cost GLM most of its digits; slerp_no_flip keeps a few ulps.
    double glm_worst = 0, ours_worst = 0;
    for (int n = 0; n < 50; ++n) {
        const quat<T> p = random_unit<T>(g);
        const quat<T> q = -turned(g, p, L(1e-3));
        const lquat want = ref_slerp(p, q, L(0.5), false);
        glm_worst = std::max(glm_worst, error_ulps(from_glm(glm::mix(to_glm(p), to_glm(q), T(0.5))), want));
        ours_worst = std::max(ours_worst, error_ulps(slerp_no_flip(p, q, T(0.5)), want));
    }
    CHECK(glm_worst > 1000);
    CHECK(ours_worst <= ulps::arithmetic);
    WARN("mix near a = -b (1e-3 rad): GLM " << glm_worst << " ulps, slerp_no_flip " << ours_worst << " ulps");
}

TEMPLATE_TEST_CASE("GLM's lerp is not a rotation and its spin-count slerp forgets the spins",
                   "[interpolation][slerp][glm]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    const quat<T> a{0, 0, 0, 1}, b = normalize(quat<T>{1, 0, 0, 1});  // 90° apart as rotations
    // glm::lerp is the plain weighted sum: not unit, and 0 for opposite inputs.
    const quat<T> l = from_glm(glm::lerp(to_glm(a), to_glm(b), T(0.5)));
    CHECK(std::fabs(length(l) - T(0.92387953251128675613L)) <= ulps::arithmetic * eps<T>);  // cos 22.5°
    CHECK(from_glm(glm::lerp(to_glm(a), to_glm(-a), T(0.5))) == quat<T>{0, 0, 0, 0});
    CHECK(is_unit(nlerp(a, b, T(0.5)), 1));
    // glm::slerp(x, y, t, k) adds k half-turns of the 4-D arc (k full turns), but only on its acos
    // branch: for inputs within sqrt(2ε) its lerp branch ignores k.
    // x and y 0.1 sqrt(ε) apart: their dot rounds to 1 or to 1 - ε/2 or 1 - ε, depending on how the
    // rounded inputs' lengths (and, under FMA, the contraction of GLM's dot) fall, so take the first
    // pair that GLM's own test puts on its lerp branch.
    rng g(8);
    quat<T> x, y;
    for (int tries = 0; tries < 64; ++tries) {
        x = random_unit<T>(g);
        y = turned(g, x, L(10) * std::sqrt((L)eps<T>) / 100);
        if (glm::dot(to_glm(x), to_glm(y)) > T(1) - eps<T>) break;
    }
    REQUIRE(glm::dot(to_glm(x), to_glm(y)) > T(1) - eps<T>);
    const quat<T> spun = from_glm(glm::slerp(to_glm(x), to_glm(y), T(0.5), 1));
    CHECK(spun == from_glm(glm::slerp(to_glm(x), to_glm(y), T(0.5))));  // GLM: no spin at all
    // Right: half of (θ + π) along the arc from x through y, a quarter turn of the 4-D circle away
    // from x, i.e. a rotation about 180° from x.
    const lquat X = ref(x), Y = ref(y);
    const L theta = arc(X, Y), phi = theta + L(3.141592653589793238462643383279502884L);
    const lquat want = (std::sin(theta - phi / 2) * X + std::sin(phi / 2) * Y) * (1 / std::sin(theta));
    CHECK(arc(ref(spun), want) > 1.5);
}

TEMPLATE_TEST_CASE("nlerp stays on slerp's path, unit, shortest arc, nlerp_no_flip matches GLM's fastMix",
                   "[interpolation][nlerp]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(9);
    for (const auto& [a, b] : pairs<T>(g)) {
        const lquat A = ref(a), B = dot(a, b) < 0 ? -ref(b) : ref(b);
        CHECK(error_ulps(nlerp(a, b, T(0)), ref(a)) <= ulps::arithmetic);  // renormalized: a to rounding
        CHECK(error_ulps(nlerp(a, b, T(1)), dot(a, b) < 0 ? -ref(b) : ref(b)) <= ulps::arithmetic);
        for (T t : ts<T>) {
            const quat<T> r = nlerp(a, b, t);
            CHECK(is_unit(r, ulps::arithmetic));
            // On the arc: r is slerp at the parameter given by its angle from a.
            const L total = arc(A, B);
            if (total > 0) {
                const L s = arc(A, ref(r)) / total;
                CHECK(error_ulps(r, ref_slerp(a, b, s, true)) <= ulps::division);
            }
            if (dot(a, b) > T(-0.5))
                CHECK(error_ulps(nlerp_no_flip(a, b, t), ref(from_glm(glm::fastMix(to_glm(a), to_glm(b), t)))) <=
                      ulps::arithmetic);
        }
    }
}

TEMPLATE_TEST_CASE("squad on evenly spaced keys along one arc is slerp, GLM's intermediate is 0 there",
                   "[interpolation][squad][glm]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(10);
    for (int n = 0; n < 30; ++n) {
        const quat<T> base = random_unit<T>(g);
        const vec3<T> axis = normalize(random_vec3<T>(g));
        const T step = uniform<T>(g, T(0.05), T(1));
        quat<T> k[4];
        for (int i = 0; i < 4; ++i) k[i] = from_axis_angle(axis, step * T(i)) * base;
        const quat<T> s1 = squad_tangent(k[0], k[1], k[2]), s2 = squad_tangent(k[1], k[2], k[3]);
        CHECK(error_ulps(s1, ref(k[1])) <= ulps::transcendental);
        CHECK(error_ulps(s2, ref(k[2])) <= ulps::transcendental);
        for (T t : ts<T>) {
            const quat<T> r = squad(k[1], k[2], s1, s2, t);
            CHECK(error_ulps(r, ref_slerp(k[1], k[2], t, true)) <= ulps::transcendental);
            CHECK(is_unit(r, ulps::arithmetic));
        }
        // GLM: log(next/cur) + log(prev/cur) is ~0, GLM's exp() of a quaternion whose vector part is
        // below epsilon returns qua() -- value-initialized, so all zeros -- and intermediate() is 0.
        const auto gs1 = glm::intermediate(to_glm(k[0]), to_glm(k[1]), to_glm(k[2]));
        const auto gs2 = glm::intermediate(to_glm(k[1]), to_glm(k[2]), to_glm(k[3]));
        CHECK(from_glm(gs1) == quat<T>{0, 0, 0, 0});
        CHECK(from_glm(gs2) == quat<T>{0, 0, 0, 0});
        // ... so glm::squad blends toward 0: mix(x, 0, 2h(1 - h)) scales x by sin((1 - 2h(1-h)) π/2),
        // 0.7071 at h = 1/2 instead of a unit rotation.
        const auto gm = glm::squad(to_glm(k[1]), to_glm(k[2]), gs1, gs2, T(0.5));
        CHECK(std::fabs(length(from_glm(gm)) - T(0.70710678118654752440L)) <= ulps::transcendental * eps<T>);
    }
}

TEMPLATE_TEST_CASE("squad and squad_tangent agree with GLM on unevenly spaced keys", "[interpolation][squad][glm]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(11);
    for (int n = 0; n < 100; ++n) {
        // Keys a moderate turn apart, signs aligned (GLM does not align them).
        quat<T> k[4];
        k[0] = random_unit<T>(g);
        for (int i = 1; i < 4; ++i) k[i] = turned(g, k[i - 1], L(uniform<T>(g, T(0.2), T(1.2))));
        const quat<T> s1 = squad_tangent(k[0], k[1], k[2]), s2 = squad_tangent(k[1], k[2], k[3]);
        const auto gs1 = glm::intermediate(to_glm(k[0]), to_glm(k[1]), to_glm(k[2]));
        const auto gs2 = glm::intermediate(to_glm(k[1]), to_glm(k[2]), to_glm(k[3]));
        CHECK(error_ulps(s1, ref(from_glm(gs1))) <= ulps::transcendental);
        CHECK(error_ulps(s2, ref(from_glm(gs2))) <= ulps::transcendental);
        for (T t : ts<T>) {
            const quat<T> r = squad(k[1], k[2], s1, s2, t);
            CHECK(is_unit(r, ulps::arithmetic));
            CHECK(error_ulps(r, ref(from_glm(glm::squad(to_glm(k[1]), to_glm(k[2]), gs1, gs2, t)))) <=
                  ulps::transcendental);
        }
        // Exact at the keys; any signs of the inputs give the same rotations.
        CHECK(squad(k[1], k[2], s1, s2, T(0)) == k[1]);
        CHECK(squad(k[1], k[2], s1, s2, T(1)) == k[2]);
        const quat<T> s1n = squad_tangent(-k[0], k[1], -k[2]);
        CHECK(error_ulps(s1n, ref(s1)) <= ulps::arithmetic);
        for (T t : ts<T>)
            CHECK(same_rotation_ulps(squad(-k[1], k[2], s1, -s2, t), ref(squad(k[1], k[2], s1, s2, t))) <=
                  ulps::arithmetic);
    }
}

TEST_CASE("squad is C1 across keys, a chain of slerps is not", "[interpolation][squad]") {
    // Derivative mismatch at the shared key k1 between segment (k0, k1) and segment (k1, k2), from
    // one-sided differences of step h: if the curve is C1 it shrinks like h (ratio 1/2 per halving);
    // a corner leaves it constant (ratio 1). Long double, so rounding is far below the signal.
    rng g(12);
    for (int n = 0; n < 20; ++n) {
        lquat k[4];
        k[0] = random_unit<L>(g);
        for (int i = 1; i < 4; ++i) k[i] = turned(g, k[i - 1], uniform<L>(g, L(0.3), L(1.2)));
        const lquat s0 = squad_tangent(k[0], k[0], k[1]), s1 = squad_tangent(k[0], k[1], k[2]),
                    s2 = squad_tangent(k[1], k[2], k[3]);
        auto mismatch = [&](bool use_squad, L h) {
            auto left = [&](L t) { return use_squad ? squad(k[0], k[1], s0, s1, t) : slerp(k[0], k[1], t); };
            auto right = [&](L t) { return use_squad ? squad(k[1], k[2], s1, s2, t) : slerp(k[1], k[2], t); };
            const lquat d_left = (left(1) - left(1 - h)) * (1 / h), d_right = (right(h) - right(0)) * (1 / h);
            return reference::abs(d_left - d_right);
        };
        const L h = L(1) / 1024;
        const L r_squad = mismatch(true, h / 2) / mismatch(true, h);
        const L r_slerp = mismatch(false, h / 2) / mismatch(false, h);
        CHECK(r_squad > 0.45L);
        CHECK(r_squad < 0.55L);
        CHECK(r_slerp > 0.95L);
    }
}

TEMPLATE_TEST_CASE("integrating a constant angular velocity is exact, world and local agree",
                   "[interpolation][integrate]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(15);
    for (int n = 0; n < 50; ++n) {
        const quat<T> q0 = random_unit<T>(g);
        const vec3<T> omega = random_vec3<T>(g, T(4));
        const T dt = T(1) / 64;
        const int steps = 64;
        quat<T> qw = q0, ql = q0;
        // ω fixed in the world is fixed in the body too (the body turns about it): q(t)^-1 ω q(t) =
        // q0^-1 ω q0, because exp(ω t / 2) commutes with ω.
        const vec3<T> omega_local = rotate(conjugate(q0), omega);
        for (int i = 0; i < steps; ++i) {
            qw = integrate_world_angular_velocity(qw, omega, dt);
            ql = integrate_local_angular_velocity(ql, omega_local, dt);
        }
        // Closed form: exp(ω T / 2) q0, T = 1 s, in long double.
        const vec3<L> W = ref(omega);
        const L w = length(W);
        const lquat turn{W * (std::sin(w / 2) / w), std::cos(w / 2)};
        const lquat want = reference::mul(turn, ref(q0));
        CHECK(same_rotation_ulps(qw, want) <= ulps::transcendental * steps / 4);
        CHECK(same_rotation_ulps(ql, want) <= ulps::transcendental * steps / 4);
        CHECK(is_unit(qw, ulps::arithmetic));
        // One step: q' = q + dt/2 ω q (the kinematic equation q̇ = ½ ω q) plus a second-order term of
        // size (|ω| dt)² / 8 and smaller, bounded here by (|ω| dt)².
        const quat<T> one = integrate_world_angular_velocity(q0, omega, dt);
        const lquat first_order = ref(q0) + reference::mul(lquat{W, 0}, ref(q0)) * (L(dt) / 2);
        CHECK(reference::abs(ref(one) - first_order) <= (L)(dt * dt) * w * w);
    }
    const quat<T> q = random_unit<T>(g);
    CHECK(integrate_world_angular_velocity(q, vec3<T>{}, T(1)) == normalize(q));
    CHECK(error_ulps(integrate_world_angular_velocity(
                         integrate_world_angular_velocity(q, vec3<T>{1, 2, 3}, T(0.5)), vec3<T>{1, 2, 3}, T(-0.5)),
                     ref(q)) <= ulps::transcendental);
}

TEST_CASE("random_rotation is uniform over rotations (Kolmogorov-Smirnov) and deterministic",
          "[interpolation][random]") {
    // For uniformly random rotations the angle θ has CDF (θ - sin θ)/π, and a rotated unit vector's
    // z is uniform on [-1, 1]. KS critical value at α = 0.001 is 1.95/√n.
    std::mt19937_64 gen(16);
    const int n = 20000;
    std::vector<double> angles, zs;
    for (int i = 0; i < n; ++i) {
        const quatd q = random_rotation<double>(gen);
        REQUIRE(is_unit(q, ulps::arithmetic));
        angles.push_back(2 * std::atan2(length(vector_part(q)), std::fabs(q.w)));
        zs.push_back(rotate(q, vec3d{1, 0, 0}).z);
    }
    auto ks = [](std::vector<double> v, auto cdf) {
        std::sort(v.begin(), v.end());
        const double m = double(v.size());
        double d = 0;
        for (std::size_t i = 0; i < v.size(); ++i) {
            const double f = cdf(v[i]);
            d = std::max({d, f - double(i) / m, double(i + 1) / m - f});
        }
        return d;
    };
    const double crit = 1.95 / std::sqrt(double(n));
    CHECK(ks(angles, [](double t) { return (t - std::sin(t)) / hamilton::pi<double>; }) < crit);
    CHECK(ks(zs, [](double z) { return (z + 1) / 2; }) < crit);
    // The same test rejects a plausible wrong sampler: a uniform axis with a uniform angle.
    std::vector<double> wrong;
    rng g(17);
    for (int i = 0; i < n; ++i) wrong.push_back(uniform<double>(g, 0, hamilton::pi<double>));
    CHECK(ks(wrong, [](double t) { return (t - std::sin(t)) / hamilton::pi<double>; }) > crit);
    // Deterministic for a given generator state, in any precision.
    std::mt19937 g1(5), g2(5);
    CHECK(random_rotation<float>(g1) == random_rotation<float>(g2));
}

TEMPLATE_TEST_CASE("slerp's two angle formulas meet at 45 degrees: asin(|e|) below, pi/2 - asin(c) above",
                   "[interpolation][slerp]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(45);
    // Pairs whose 4-D angle (half the rotation angle) is just below and just above pi/4, where the
    // switch between the two arguments of asin happens, and in the middle of each side.
    for (L half : {L(0.3), L(0.785), L(0.78539), L(0.785398), L(0.7853982), L(0.78540), L(0.786), L(1.2)}) {
        for (int n = 0; n < 50; ++n) {
            const quat<T> a = random_unit<T>(g), b = turned(g, a, 2 * half);
            for (T t : ts<T>) {
                INFO("half angle " << (double)half << ", t = " << t);
                CHECK(error_ulps(slerp(a, b, t), ref_slerp(a, b, t, true)) <= ulps::arithmetic);
                CHECK(error_ulps(slerp_no_flip(a, b, t), ref_slerp(a, b, t, false)) <= ulps::arithmetic);
            }
        }
    }
}

TEST_CASE("float slerp's polynomials match asin, sin and cos to their stated errors over their domains",
          "[interpolation][slerp]") {
    // The bounds their comments state (a fiftieth of a float ulp and less), against long double's
    // functions, on a dense grid and at the ends; and each polynomial is this close only on its
    // domain (just outside, the error grows: the fit is what makes it small).
    double asin_err = 0, sin_err = 0, cos_err = 0;
    for (int i = 0; i <= 200000; ++i) {
        const double x = 0.75 * i / 200000;
        const L want = std::asin(static_cast<L>(x));
        if (x > 0) asin_err = std::max(asin_err, (double)(std::fabs(detail::asin_poly(x, x * x) - want) / want));
        const double h = -1.6 + 3.2 * i / 200000;
        double s, c;
        detail::sin_cos_poly(h, s, c);
        sin_err = std::max(sin_err, (double)std::fabs(s - std::sin(static_cast<L>(h))));
        cos_err = std::max(cos_err, (double)std::fabs(c - std::cos(static_cast<L>(h))));
    }
    WARN("asin_poly: relative error " << asin_err << "; sin_cos_poly: " << sin_err << ", " << cos_err);
    CHECK(asin_err < 1.3e-9);
    CHECK(sin_err < 1.4e-10);
    CHECK(cos_err < 1.2e-9);
    CHECK(detail::asin_poly(0.0, 0.0) == 0.0);
    double s0, c0;
    detail::sin_cos_poly(0.0, s0, c0);
    CHECK((s0 == 0.0 && c0 == 1.0));
    double s2, c2;
    detail::sin_cos_poly(2.2, s2, c2);
    CHECK(std::fabs(c2 - std::cos(2.2L)) > 1.2e-9);
}

TEMPLATE_TEST_CASE("slerp and nlerp flip b only for dot(a, b) < 0: a zero dot, also -0, keeps b",
                   "[interpolation][slerp]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    const quat<T> a{1, 0, 0, 0};
    const quat<T> b_plus{0, 1, 0, 0}, b_minus{-T(0), -1, -T(0), -T(0)};  // dot(a, b_minus) is -0
    const lquat half_plus{std::sqrt(L(0.5)), std::sqrt(L(0.5)), 0, 0}, half_minus{std::sqrt(L(0.5)), -std::sqrt(L(0.5)), 0, 0};
    CHECK(error_ulps(slerp(a, b_plus, T(0.5)), half_plus) <= ulps::arithmetic);
    CHECK(error_ulps(nlerp(a, b_plus, T(0.5)), half_plus) <= ulps::arithmetic);
    if (!HAMILTON_TEST_FAST_MATH) {  // -ffast-math drops the sign of zero
        REQUIRE(std::signbit(dot(a, b_minus)));
        CHECK(error_ulps(slerp(a, b_minus, T(0.5)), half_minus) <= ulps::arithmetic);
        CHECK(error_ulps(nlerp(a, b_minus, T(0.5)), half_minus) <= ulps::arithmetic);
    }
    // A negative dot flips: dot(a, b_neg) = -0.6, so nlerp blends a with -b_neg.
    const quat<T> b_neg{T(-0.6), T(-0.8), 0, 0};
    const L wx = L(1) - L(b_neg.x), wy = -L(b_neg.y), wl = std::sqrt(wx * wx + wy * wy);
    const lquat want{wx / wl, wy / wl, 0, 0};
    CHECK(error_ulps(nlerp(a, b_neg, T(0.5)), want) <= ulps::division);
    CHECK(same_rotation_ulps(slerp(a, b_neg, T(1)), ref(b_neg)) <= ulps::arithmetic);
    CHECK(dot(slerp(a, b_neg, T(1)), b_neg) < T(0));  // -b_neg: the shortest arc's end
}
