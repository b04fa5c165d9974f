// SPDX-License-Identifier: MIT
// rotation.hpp: axis-angle, rotating points, from_to, look_rotation, angle_between, same_rotation,
// swing_twist. Hand-computed cases (the document's sections 10, 12-14), identities on seeded random
// input, parity with GLM 0.9.9.8, and the cases where GLM is wrong (checked as GLM's answer).
#include "support/rotation_support.hpp"

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/quaternion.hpp>

#include <array>

using namespace hamilton;
using namespace hamilton::test;
using namespace hamilton::literals;

namespace {
template <class T>
vec3<T> vx() { return {T(1), T(0), T(0)}; }
template <class T>
vec3<T> vy() { return {T(0), T(1), T(0)}; }
template <class T>
vec3<T> vz() { return {T(0), T(0), T(1)}; }
}  // namespace

// ---------------------------------------------------------------------------------------------
// Axis-angle (sections 12 and 14)

TEMPLATE_TEST_CASE("from_axis_angle is section 12's exponential of the normalized axis", "[rotation][axis_angle]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(12);
    worst_error vs_exp, vs_glm;
    for (int n = 0; n < 2000; ++n) {
        const vec3<T> axis = random_direction<T>(g, T(10));
        const T angle = uniform<T>(g, T(-7), T(7));
        const quat<T> q = from_axis_angle(axis, angle);
        // e^{θ/2 (a/m i + b/m j + c/m k)} in long double
        const quat<long double> want =
            hamilton::exp(quat<long double>::pure(normalize(ref(axis)) * ((long double)angle / 2)));
        vs_exp.add(error_ulps(q, want), q);
        const glm::qua<T> gq = glm::angleAxis(angle, glm::normalize(to_glm(axis)));
        vs_glm.add(error_ulps(q, from_glm(gq)), q);
        CHECK(std::fabs(length(q) - T(1)) <= ulps::arithmetic * eps<T>);
    }
    HAMILTON_CHECK_WORSTS(ulps::transcendental, vs_exp, vs_glm);

    CHECK(from_axis_angle(vec3<T>{}, T(1)) == quat<T>{});  // zero axis: identity
    CHECK(all_nan(from_axis_angle(vec3<T>{T(NAN), 0, 0}, T(1))));
    CHECK(all_nan(from_axis_angle(vx<T>(), T(NAN))));
}

TEST_CASE("section 14 as printed divides by sqrt(a^2+b^2+c^2), the right divisor is sqrt(b^2+c^2+d^2)",
          "[rotation][axis_angle][document]") {
    // q = 2 (cos 0.6 + sin 0.6 (0.48, 0.6, 0.64)): a rotation by 1.2 rad, |q| = m' = 2.
    const double s = std::sin(0.6), c = std::cos(0.6);
    const quatd q{2 * s * 0.48, 2 * s * 0.6, 2 * s * 0.64, 2 * c};
    const double a = q.w, b = q.x, cc = q.y, d = q.z;
    const double mp = std::sqrt(a * a + b * b + cc * cc + d * d);
    // As printed: m = sqrt(a² + b² + c²) / m'. The "axis" (b/m, c/m, d/m) is then not unit, and
    // Y = m is not sin(θ/2).
    const double m_printed = std::sqrt(a * a + b * b + cc * cc) / mp;
    const vec3d axis_printed{b / m_printed, cc / m_printed, d / m_printed};
    CHECK(std::fabs(length(axis_printed) - 1) > 0.1);
    CHECK(std::fabs(m_printed - std::sin(0.6)) > 0.1);
    // Corrected: m = sqrt(b² + c² + d²) / m' = sin(θ/2); the axis is (b, c, d) / (m m').
    const double m = std::sqrt(b * b + cc * cc + d * d) / mp;
    CHECK(error_ulps(m, std::sin(0.6L)) <= ulps::transcendental);
    const vec3d axis_fixed{b / (m * mp), cc / (m * mp), d / (m * mp)};
    const axis_angle<double> aa = to_axis_angle(q);
    CHECK(error_ulps(aa.axis, vec3<long double>{0.48L, 0.6L, 0.64L}) <= ulps::transcendental);
    CHECK(error_ulps(axis_fixed, aa.axis) <= ulps::transcendental);
    CHECK(error_ulps(aa.angle, 1.2L) <= ulps::transcendental);
    CHECK(error_ulps(2 * std::atan2(m, a / mp), 1.2L) <= ulps::transcendental);  // X = a/m', Y = m
}

TEMPLATE_TEST_CASE("to_axis_angle: angle in [0, pi], axis flipped with -q, identity gives angle 0 about +x",
                   "[rotation][axis_angle]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    const axis_angle<T> id = to_axis_angle(quat<T>{});
    CHECK(id.angle == T(0));
    CHECK(id.axis == vx<T>());
    CHECK(to_axis_angle(quat<T>{0, 0, 0, -1}).angle == T(0));  // -1 is the identity rotation
    CHECK(to_axis_angle(quat<T>{0, 0, 0, -1}).axis == vx<T>());
    CHECK(to_axis_angle(quat<T>{0, 0, 0, 0}).angle == T(0));   // zero quaternion: as normalize()
    CHECK(to_axis_angle(quat<T>::real(T(5))).axis == vx<T>());

    // 300° about +z is 60° about -z.
    const quat<T> q = from_axis_angle(vz<T>(), T(5) * pi<T> / T(3));
    REQUIRE(q.w < T(0));
    const axis_angle<T> aa = to_axis_angle(q);
    CHECK(error_ulps(aa.angle, (long double)pi<long double> / 3) <= ulps::transcendental);
    CHECK(error_ulps(aa.axis, vec3<long double>{0, 0, -1}) <= ulps::arithmetic);
    // A half turn: angle π exactly representable as the nearest T.
    CHECK(error_ulps(to_axis_angle(quat<T>{0, 1, 0, 0}).angle, pi<long double>) <= ulps::arithmetic);

    const axis_angle<T> nan = to_axis_angle(quat<T>{T(NAN), 0, 0, 1});
    CHECK(hamilton::test::is_nan(nan.angle));
    CHECK(hamilton::test::is_nan(nan.axis.x));

    rng g(14);
    for (int n = 0; n < 2000; ++n) {
        const quat<T> r = random_unit<T>(g);
        const axis_angle<T> a = to_axis_angle(r);
        CHECK(a.angle >= T(0));
        CHECK(a.angle <= pi<T>);
        CHECK(std::fabs(length(a.axis) - T(1)) <= ulps::arithmetic * eps<T>);
    }
}

TEMPLATE_TEST_CASE("axis-angle round trips on seeded random input", "[rotation][axis_angle][property]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(1414);
    worst_error q_trip, angle_err, axis_err;
    for (int n = 0; n < 4000; ++n) {
        // q -> (axis, angle) -> q is the same rotation.
        const quat<T> q = random_unit<T>(g);
        const axis_angle<T> aa = to_axis_angle(q);
        const quat<T> back = from_axis_angle(aa.axis, aa.angle);
        q_trip.add(sign_free_error_ulps(back, q), q);
        // (axis, angle) -> q -> (axis, angle) returns them, for angles in (0, π).
        const vec3<T> axis = normalize(random_direction<T>(g));
        const T angle = uniform<T>(g, T(1e-3), pi<T> - T(1e-3));
        const axis_angle<T> r = to_axis_angle(from_axis_angle(axis, angle));
        angle_err.add(error_ulps(r.angle, (long double)angle), q);
        axis_err.add(error_ulps(r.axis, ref(axis)), q);
        // Against the long double computation of the same input.
        const axis_angle<long double> want = to_axis_angle(ref(q));
        angle_err.add(error_ulps(aa.angle, want.angle), q);
        axis_err.add(error_ulps(aa.axis, want.axis), q);
    }
    HAMILTON_CHECK_WORSTS(ulps::transcendental, q_trip, angle_err, axis_err);
}

TEST_CASE("to_axis_angle keeps tiny angles in float, GLM's axis() does not", "[rotation][axis_angle][glm]") {
    const vec3f axis{0.6f, 0.8f, 0.0f};
    for (const float angle : {1e-2f, 1e-3f, 1e-4f, 1e-5f, 1e-7f, 1e-20f, 1e-30f}) {
        INFO("angle " << angle);
        const quatf q = from_axis_angle(axis, angle);
        const axis_angle<float> aa = to_axis_angle(q);
        CHECK(error_ulps(aa.angle, (long double)angle) <= ulps::transcendental);
        CHECK(error_ulps(aa.axis, vec3<long double>{0.6L, 0.8L, 0}) <= ulps::transcendental);
        // GLM 0.9.9.8's angle() takes 2 asin(|v|) for small angles, so it is accurate down to where
        // the squares in |v| = sqrt(x² + y² + z²) underflow.
        if (angle >= 1e-7f) CHECK(error_ulps(glm::angle(to_glm(q)), (long double)angle) <= ulps::transcendental);
    }
    // Below about 1e-19 rad GLM's angle() loses digits to denormal squares, below about 1e-22 it is 0.
    CHECK(error_ulps(glm::angle(to_glm(from_axis_angle(axis, 1e-20f))), 1e-20L) > ulps::transcendental);
    CHECK(glm::angle(to_glm(from_axis_angle(axis, 1e-30f))) == 0.0f);
    // GLM's axis() divides by sqrt(1 - w²), with w = cos(θ/2) rounded to float: below about
    // 1e-2 rad the axis loses digits, at 1e-3 it is 2.4% too long, and once w rounds to 1
    // (θ below about 4.9e-4 rad) it returns (0, 0, 1) whatever the axis.
    const auto glm_axis = [&](float angle) { return from_glm(glm::axis(to_glm(from_axis_angle(axis, angle)))); };
    CHECK(std::fabs(length(glm_axis(1e-2f)) - 1) > 1e-4f);
    CHECK(std::fabs(length(glm_axis(1e-3f)) - 1) > 1e-2f);
    CHECK(glm_axis(4.8e-4f) == vec3f{0, 0, 1});
    CHECK(glm_axis(1e-4f) == vec3f{0, 0, 1});
    CHECK(glm_axis(1e-7f) == vec3f{0, 0, 1});
}

TEST_CASE("GLM's angle()/axis() pair is the inverse rotation when w < -cos(1/2)", "[rotation][axis_angle][glm]") {
    // glm::angle() switches to 2 asin(|v|) for |w| > cos(0.5), which for w < 0 is the angle of -q,
    // while glm::axis() keeps q's own axis: angleAxis(angle(q), axis(q)) turns the wrong way.
    for (const float theta : {5.4f, 5.8f, 6.0f}) {
        INFO("theta " << theta);
        const quatf q = from_axis_angle(vec3f{1, 0, 0}, theta);
        REQUIRE(q.w < -0.8775826f);
        const glm::quat gq = to_glm(q);
        const quatf glm_rebuilt = from_glm(glm::angleAxis(glm::angle(gq), glm::axis(gq)));
        CHECK(same_rotation(glm_rebuilt, conjugate(q), 16 * eps<float>));         // GLM: the inverse
        CHECK_FALSE(same_rotation(glm_rebuilt, q, 0.1f));
        const axis_angle<float> aa = to_axis_angle(q);
        CHECK(same_rotation(from_axis_angle(aa.axis, aa.angle), q, 16 * eps<float>));  // ours: q
        CHECK(error_ulps(aa.angle, 2 * pi<long double> - theta) <= 2 * ulps::transcendental);
    }
}

// ---------------------------------------------------------------------------------------------
// Rotating points (section 13)

TEMPLATE_TEST_CASE("rotate agrees with the sandwich q (0, v) q^-1, the matrix and GLM's q * v",
                   "[rotation][rotate][property][glm]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(13);
    worst_error fast, sandwich, matrix, glm_err, len;
    for (int n = 0; n < 4000; ++n) {
        const quat<T> q = random_unit<T>(g);
        const vec3<T> v = random_vec3<T>(g, T(100));
        const vec3<long double> want = vector_part(ref(q) * quat<long double>::pure(ref(v)) * inverse(ref(q)));
        const vec3<T> got = rotate(q, v);
        fast.add(error_ulps(got, want), q);
        sandwich.add(error_ulps(rotate_sandwich(q, v), want), q);
        matrix.add(error_ulps(to_mat3(q) * v, want), q);
        glm_err.add(error_ulps(got, from_glm(to_glm(q) * to_glm(v))), q);
        len.add(error_ulps(length(got), (long double)length(ref(v))), q);
    }
    HAMILTON_CHECK_WORSTS(ulps::division, fast, sandwich, matrix, glm_err, len);
}

TEMPLATE_TEST_CASE("rotate_sandwich takes any non-zero q, rotate needs a unit q", "[rotation][rotate]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(131);
    for (int n = 0; n < 500; ++n) {
        const general_rotation_case<T> c = random_general_rotation<T>(g);
        CHECK(error_ulps(rotate_sandwich(c.q, c.v), c.want) <= ulps::division);
        // rotate() with a non-unit q (a precondition violation): tests/test_preconditions.cpp.
    }
    CHECK(hamilton::test::is_nan(rotate_sandwich(quat<T>{0, 0, 0, 0}, vx<T>()).x));
}

TEMPLATE_TEST_CASE("rotate_about is section 13's translate, rotate, translate back", "[rotation][rotate]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    // A quarter turn about +z around the centre (1, 1, 0) takes (2, 1, 0) to (1, 2, 0).
    const quat<T> q = from_axis_angle(vz<T>(), pi<T> / T(2));
    const vec3<T> p = rotate_about(q, vec3<T>{1, 1, 0}, vec3<T>{2, 1, 5});
    CHECK(error_ulps(p, vec3<long double>{1, 2, 5}) <= ulps::arithmetic);
    CHECK(rotate_about(q, vec3<T>{1, 1, 0}, vec3<T>{1, 1, 0}) == vec3<T>{1, 1, 0});  // the centre is fixed
    rng g(1313);
    for (int n = 0; n < 200; ++n) {
        const quat<T> r = random_unit<T>(g);
        const vec3<T> pt = random_vec3<T>(g), c = random_vec3<T>(g);
        const vec3<long double> want = ref(c) + rotate_sandwich(ref(r), ref(pt) - ref(c));
        CHECK(error_ulps(rotate_about(r, c, pt), want) <= ulps::division * 2);
    }
}

TEMPLATE_TEST_CASE("composition order: rotate(a * b, v) == rotate(a, rotate(b, v))",
                   "[rotation][rotate][property]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(10);
    worst_error w;
    for (int n = 0; n < 2000; ++n) {
        const quat<T> a = random_unit<T>(g), b = random_unit<T>(g);
        const vec3<T> v = random_vec3<T>(g);
        const vec3<long double> want = rotate(ref(a), rotate(ref(b), ref(v)));
        w.add(error_ulps(rotate(a * b, v), want), a);
        w.add(error_ulps(rotate(a, rotate(b, v)), want), a);
    }
    HAMILTON_CHECK_WORST(w, 2 * ulps::division);
}

// ---------------------------------------------------------------------------------------------
// Section 10's claims

TEST_CASE("section 10: i, j, k are half turns about x, y, z, and -i is the same rotation as i",
          "[rotation][document]") {
    const vec3d v{0.3, -0.5, 0.7};
    CHECK(rotate(1_i, v) == vec3d{0.3, 0.5, -0.7});
    CHECK(rotate(1_j, v) == vec3d{-0.3, -0.5, -0.7});
    CHECK(rotate(1_k, v) == vec3d{-0.3, 0.5, 0.7});
    CHECK(to_axis_angle(1_i).axis == vec3d{1, 0, 0});
    CHECK(to_axis_angle(1_j).axis == vec3d{0, 1, 0});
    CHECK(to_axis_angle(1_k).axis == vec3d{0, 0, 1});
    CHECK(to_axis_angle(1_i).angle == pi<double>);
    CHECK(rotate(-1_i, v) == rotate(1_i, v));
    CHECK(same_rotation(-1_i, 1_i, 0.0));
    CHECK(to_axis_angle(-1_i).angle == pi<double>);
}

TEST_CASE("section 10: 'i then j' is the half turn about z, but the product order is the other way",
          "[rotation][document]") {
    const vec3d v{0.3, -0.5, 0.7};
    // Applying i first, then j, is j * i (a * b applies b first) = -k: the same rotation as k.
    CHECK(rotate(1_j * 1_i, v) == rotate(1_j, rotate(1_i, v)));
    CHECK(1_j * 1_i == -1_k);
    CHECK(rotate(1_j * 1_i, v) == rotate(1_k, v));
    // i j = k too: two half turns about perpendicular axes commute as rotations, so this example
    // cannot tell the orders apart, and the document's claim 'i then j equals k' is true.
    CHECK(rotate(1_i * 1_j, v) == rotate(1_k, v));
    // The book: front cover facing +x (away), top +z. Half turn about x: cover still away, upside
    // down; then about y: cover toward you (-x) and upright, as one half turn about z.
    const vec3d cover{1, 0, 0}, top{0, 0, 1};
    CHECK(rotate(1_i, cover) == cover);
    CHECK(rotate(1_i, top) == vec3d{0, 0, -1});
    CHECK(rotate(1_j * 1_i, cover) == vec3d{-1, 0, 0});
    CHECK(rotate(1_j * 1_i, top) == top);
    CHECK(rotate(1_k, cover) == vec3d{-1, 0, 0});
    CHECK(rotate(1_k, top) == top);
    // Quarter turns tell the orders apart: with qx = 90° about x and qy = 90° about y, qx * qy takes
    // z to x (qy first: z -> x, then qx leaves x), not to -y (what 'q first' would give: z -> -y -> -y).
    // So section 10's "qq' represents first applying q, then q'" is wrong: q' acts first.
    const quatd qx = from_axis_angle(vec3d{1, 0, 0}, pi<double> / 2);
    const quatd qy = from_axis_angle(vec3d{0, 1, 0}, pi<double> / 2);
    const vec3d z{0, 0, 1};
    CHECK(error_ulps(rotate(qx * qy, z), vec3<long double>{1, 0, 0}) <= ulps::arithmetic);
    CHECK(error_ulps(rotate(qy, rotate(qx, z)), vec3<long double>{0, -1, 0}) <= ulps::arithmetic);
    CHECK(error_ulps(rotate(qx * qy, z), rotate(qx, rotate(qy, z))) <= ulps::arithmetic);
}

// ---------------------------------------------------------------------------------------------
// from_to

TEMPLATE_TEST_CASE("from_to maps u to v along the shortest arc, on seeded random input",
                   "[rotation][from_to][property]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(21);
    worst_error maps, angle, unit;
    for (int n = 0; n < 4000; ++n) {
        const T su = static_cast<T>(std::pow(10.0, uniform<double>(g, -3, 3)));
        const T sv = static_cast<T>(std::pow(10.0, uniform<double>(g, -3, 3)));
        const vec3<T> u = random_direction<T>(g) * su, v = random_direction<T>(g) * sv;
        const quat<T> q = from_to(u, v);
        const vec3<long double> uh = normalize(ref(u)), vh = normalize(ref(v));
        maps.add(error_ulps(rotate(q, vec3<T>(uh)), vh), q);
        // Shortest arc: the rotation angle is the angle between u and v, the axis is along u × v.
        const long double want_angle = std::atan2(length(cross(uh, vh)), dot(uh, vh));
        angle.add(error_ulps(to_axis_angle(q).angle, want_angle), q);
        const vec3<long double> ax = vector_part(ref(q));
        CHECK(std::fabs(dot(ax, uh)) <= 8 * eps<T>);
        CHECK(std::fabs(dot(ax, vh)) <= 8 * eps<T>);
        unit.add(error_ulps(length(q), 1.0L), q);
    }
    HAMILTON_CHECK_WORST(maps, ulps::division);
    HAMILTON_CHECK_WORST(angle, ulps::transcendental);
    HAMILTON_CHECK_WORST(unit, ulps::arithmetic);
}

TEMPLATE_TEST_CASE("from_to is stable for parallel and antiparallel inputs, zero and NaN are defined",
                   "[rotation][from_to]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    const vec3<T> u = normalize(vec3<T>{1, 2, 3});
    CHECK_THAT(from_to(u, u), is_exactly(quat<T>{}));
    CHECK(rotation_distance(from_to(u, T(7) * u), quat<T>{}) <= 2 * eps<T>);
    CHECK(from_to(vec3<T>{}, u) == quat<T>{});
    CHECK(from_to(u, vec3<T>{}) == quat<T>{});
    CHECK(all_nan(from_to(u, vec3<T>{T(NAN), 0, 0})));
    // Exactly antiparallel: a half turn about an axis perpendicular to u (u × e, e the coordinate
    // axis least aligned with u).
    for (const vec3<T>& a : {vx<T>(), vy<T>(), vz<T>(), u, vec3<T>{-1, 1e-3f, 0}}) {
        const quat<T> q = from_to(a, -a);
        CHECK(q.w == T(0));
        CHECK(std::fabs(dot(vector_part(q), normalize(a))) <= eps<T>);
        CHECK(error_ulps(rotate(q, normalize(a)), -normalize(ref(a))) <= ulps::division);
    }
    CHECK_THAT(from_to(vx<T>(), -vx<T>()), is_exactly(quat<T>{0, 0, 1, 0}));  // x -> -x: half turn about z
    CHECK_THAT(from_to(vy<T>(), -vy<T>()), is_exactly(quat<T>{0, 0, -1, 0}));
    CHECK_THAT(from_to(vz<T>(), -vz<T>()), is_exactly(quat<T>{0, 1, 0, 0}));
    // Near parallel and near antiparallel: residual a few ulps at every offset.
    for (const T d : {T(1e-1), T(1e-3), T(4e-4), T(1e-4), T(1e-6), T(1e-9), T(1e-20)}) {
        INFO("offset " << d);
        const vec3<T> a = normalize(vec3<T>{3, -1, 2});
        const vec3<T> p = normalize(cross(a, vec3<T>{0, 0, 1}));
        const vec3<T> near = a * std::cos(d) + p * std::sin(d);
        const vec3<T> anti = -a * std::cos(d) + p * std::sin(d);
        for (const vec3<T>& b : {near, anti}) {
            const quat<T> q = from_to(a, b);
            CHECK(error_ulps(rotate(q, a), normalize(ref(b))) <= ulps::division);
            CHECK(error_ulps(length(q), 1.0L) <= ulps::arithmetic);
        }
    }
}

TEST_CASE("from_to against GLM rotation(): agrees on generic input, GLM fails near (anti)parallel in float",
          "[rotation][from_to][glm]") {
    rng g(2121);
    for (int n = 0; n < 1000; ++n) {
        const vec3f u = normalize(random_direction<float>(g)), v = normalize(random_direction<float>(g));
        if (dot(u, v) < -0.9f || dot(u, v) > 0.999f) continue;  // GLM's own trouble zones, below
        const quatf gq = from_glm(glm::rotation(to_glm(u), to_glm(v)));
        CHECK(rotation_distance(from_to(u, v), gq) <= 64 * eps<float>);
    }
    const vec3f a{1, 0, 0};
    // Near parallel: GLM returns the identity when u · v >= 1 - ε, i.e. below about 4.9e-4 rad,
    // so it maps u a full offset away from v.
    for (const float d : {4e-4f, 1e-4f}) {
        INFO("offset " << d);
        const vec3f b{std::cos(d), std::sin(d), 0};
        const quatf gq = from_glm(glm::rotation(to_glm(a), to_glm(b)));
        CHECK(gq == quatf{});
        CHECK(length(rotate(gq, a) - b) > 0.5f * d);
        CHECK(error_ulps(rotate(from_to(a, b), a), normalize(ref(b))) <= ulps::division);
    }
    // Near antiparallel, 1e-3 rad off: 1 + u · v cancels; GLM's quaternion has length 1.024 and
    // takes u 0.097 away from v.
    {
        const vec3f b{-std::cos(1e-3f), std::sin(1e-3f), 0};
        const quatf gq = from_glm(glm::rotation(to_glm(a), to_glm(b)));
        CHECK(std::fabs(length(gq) - 1) > 0.01f);
        CHECK(length(from_glm(to_glm(gq) * to_glm(a)) - b) > 0.05f);  // GLM's own q * v
        CHECK(length(rotate(normalize(gq), a) - b) > 64 * eps<float>);  // even normalized: 1 + u·v cancelled
        const quatf q = from_to(a, b);
        CHECK(error_ulps(length(q), 1.0L) <= ulps::arithmetic);
        CHECK(error_ulps(rotate(q, a), normalize(ref(b))) <= ulps::division);
    }
    // Within ε of antiparallel, GLM turns a half turn about z × u, which takes u to -u, not to v.
    {
        const vec3f b{-std::cos(1e-4f), std::sin(1e-4f), 0};
        const quatf gq = from_glm(glm::rotation(to_glm(a), to_glm(b)));
        CHECK(length(rotate(gq, a) - b) > 0.5e-4f);
        CHECK(error_ulps(rotate(from_to(a, b), a), normalize(ref(b))) <= ulps::division);
    }
}

// ---------------------------------------------------------------------------------------------
// look_rotation

TEMPLATE_TEST_CASE("look_rotation: which local axis looks along forward, +Y toward up", "[rotation][look]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    // The neutral pose of each convention is the identity.
    CHECK_THAT(look_rotation(-vz<T>(), vy<T>(), look_axis::minus_z), is_exactly(quat<T>{}));
    CHECK_THAT(look_rotation(vz<T>(), vy<T>(), look_axis::plus_z), is_exactly(quat<T>{}));
    // Looking along +x: a quarter turn about +y for +Z-forward, about -y for -Z-forward.
    CHECK(rotation_distance(look_rotation(vx<T>(), vy<T>(), look_axis::plus_z),
                            from_axis_angle(vy<T>(), pi<T> / T(2))) <= 4 * eps<T>);
    CHECK(rotation_distance(look_rotation(vx<T>(), vy<T>(), look_axis::minus_z),
                            from_axis_angle(vy<T>(), -pi<T> / T(2))) <= 4 * eps<T>);
    rng g(31);
    worst_error quat_err, fwd, right, upw;
    for (int n = 0; n < 2000; ++n) {
        const vec3<T> f = random_direction<T>(g, T(5)), up = random_direction<T>(g, T(5));
        const vec3<long double> fh = normalize(ref(f));
        const vec3<long double> rh = normalize(cross(fh, normalize(ref(up))));
        if (length(cross(fh, normalize(ref(up)))) < 0.01L) continue;
        const quat<T> a = look_rotation(f, up, look_axis::minus_z);
        const quat<long double> a_ref = look_rotation(ref(f), ref(up), look_axis::minus_z);
        // The right vector f × up has rounding error ε |f| |up| in each component, so its direction,
        // and the whole frame, is conditioned by 1 / sin(f, up): judge the error in that unit.
        const long double sin_fu = length(cross(fh, normalize(ref(up))));
        quat_err.add(static_cast<double>(rotation_distance(a, a_ref) * sin_fu / eps<T>), a);
        fwd.add(error_ulps(rotate(a, -vz<T>()), fh), a);
        right.add(error_ulps(rotate(a, vx<T>()), rh), a);
        upw.add(error_ulps(rotate(a, vy<T>()), cross(rh, fh)), a);
        const quat<T> b = look_rotation(f, up, look_axis::plus_z);
        fwd.add(error_ulps(rotate(b, vz<T>()), fh), b);
        right.add(error_ulps(rotate(b, vx<T>()), -rh), b);
        upw.add(error_ulps(rotate(b, vy<T>()), cross(rh, fh)), b);
        CHECK(error_ulps(length(a), 1.0L) <= ulps::arithmetic);
        CHECK(a.w >= T(0));
    }
    HAMILTON_CHECK_WORST(quat_err, ulps::division);  // rotation angle error, in ε / sin(f, up) radians
    HAMILTON_CHECK_WORST(fwd, 2 * ulps::division);
    HAMILTON_CHECK_WORST(right, 2 * ulps::division);
    HAMILTON_CHECK_WORST(upw, 2 * ulps::division);
}

TEMPLATE_TEST_CASE("look_rotation is defined when forward is parallel to up, and for zero input",
                   "[rotation][look]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    for (const look_axis ax : {look_axis::minus_z, look_axis::plus_z}) {
        const vec3<T> local_forward{0, 0, ax == look_axis::minus_z ? T(-1) : T(1)};
        for (const vec3<T>& f : {vy<T>(), -vy<T>(), T(3) * vy<T>()}) {
            const quat<T> q = look_rotation(f, vy<T>(), ax);
            CHECK(error_ulps(length(q), 1.0L) <= ulps::arithmetic);
            CHECK(error_ulps(rotate(q, local_forward), normalize(ref(f))) <= ulps::division);
            CHECK_THAT(q, is_exactly(from_to(local_forward, f)));
        }
        CHECK(look_rotation(vx<T>(), vec3<T>{}, ax) == from_to(local_forward, vx<T>()));  // zero up
        CHECK(look_rotation(vec3<T>{}, vy<T>(), ax) == quat<T>{});                        // zero forward
        CHECK(all_nan(look_rotation(vec3<T>{T(NAN), 0, 0}, vy<T>(), ax)));
    }
    // Looking straight down with up = +y (-Z forward): the camera pitches down about +x... so its
    // top edge (+Y) points along -Z of the world.
    const quat<T> down = look_rotation(-vy<T>(), vy<T>(), look_axis::minus_z);
    CHECK(error_ulps(rotate(down, vy<T>()), vec3<long double>{0, 0, -1}) <= ulps::division);
}

TEMPLATE_TEST_CASE("look_rotation against GLM quatLookAtRH / LH / quatLookAt", "[rotation][look][glm]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(3131);
    for (int n = 0; n < 1000; ++n) {
        const vec3<T> f = normalize(random_direction<T>(g)), up = random_direction<T>(g);
        if (length(cross(f, normalize(up))) < T(0.01)) continue;
        const auto gf = to_glm(f), gu = to_glm(up);
        CHECK(rotation_distance(look_rotation(f, up, look_axis::minus_z), from_glm(glm::quatLookAtRH(gf, gu))) <=
              32 * eps<T>);
        CHECK(rotation_distance(look_rotation(f, up, look_axis::plus_z), from_glm(glm::quatLookAtLH(gf, gu))) <=
              32 * eps<T>);
        // GLM's default (no GLM_FORCE_LEFT_HANDED) is right-handed.
        CHECK(rotation_distance(look_rotation(f, up, look_axis::minus_z), from_glm(glm::quatLookAt(gf, gu))) <=
              32 * eps<T>);
    }
}

TEST_CASE("GLM quatLookAt is not a unit quaternion for a non-unit, vertical or nearly vertical direction",
          "[rotation][look][glm]") {
    const glm::vec3 up{0, 1, 0};
    // Non-unit direction (GLM documents "needs to be normalized"): |q| = 1.22.
    const quatf g1 = from_glm(glm::quatLookAtRH(glm::vec3{0, 0, -2}, up));
    CHECK(std::fabs(length(g1) - 1) > 0.2f);
    CHECK_THAT((look_rotation(vec3f{0, 0, -2}, from_glm(up), look_axis::minus_z)), is_exactly(quatf{}));
    // Direction parallel to up: the right vector is 0 and GLM returns (x=0.5, w=0.5), |q| = 0.707.
    const quatf g2 = from_glm(glm::quatLookAtRH(up, up));
    CHECK(g2 == quatf{0.5f, 0, 0, 0.5f});
    const quatf q2 = look_rotation(from_glm(up), from_glm(up), look_axis::minus_z);
    CHECK(error_ulps(length(q2), 1.0L) <= ulps::arithmetic);
    CHECK(error_ulps(rotate(q2, vec3f{0, 0, -1}), vec3<long double>{0, 1, 0}) <= ulps::division);
    // 1e-3 rad off vertical: GLM clamps |right|² at 1e-5 and the matrix is not orthonormal; |q| = 0.74.
    const vec3f f = normalize(vec3f{1e-3f, 1, 0});
    const quatf g3 = from_glm(glm::quatLookAtRH(to_glm(f), up));
    CHECK(std::fabs(length(g3) - 1) > 0.2f);
    const quatf q3 = look_rotation(f, from_glm(up), look_axis::minus_z);
    CHECK(error_ulps(length(q3), 1.0L) <= ulps::arithmetic);
    CHECK(error_ulps(rotate(q3, vec3f{0, 0, -1}), ref(f)) <= ulps::division);
    CHECK(error_ulps(rotate(q3, vec3f{1, 0, 0}), normalize(cross(ref(f), vec3<long double>{0, 1, 0}))) <=
          ulps::division);
}

// ---------------------------------------------------------------------------------------------
// angle_between, same_rotation

TEMPLATE_TEST_CASE("angle_between: [0, pi], q = -q, full relative precision for tiny angles",
                   "[rotation][angle_between]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(41);
    worst_error w, tiny;
    for (int n = 0; n < 2000; ++n) {
        const quat<T> a = random_unit<T>(g), b = random_unit<T>(g);
        const long double want = to_axis_angle(ref(b) * conjugate(ref(a))).angle;
        w.add(error_ulps(angle_between(a, b), want), a);
        CHECK(angle_between(a, -b) == angle_between(a, b));
        CHECK(angle_between(a, b) == angle_between(b, a));
        CHECK(angle_between(a, b) <= pi<T>);
        // A tiny turn on top of a: judged against the long double angle of the rounded inputs.
        const T d = static_cast<T>(std::pow(10.0, uniform<double>(g, -12, -3)));
        const quat<T> c = a * from_axis_angle(random_direction<T>(g), d);
        const long double want_tiny = 4 * std::atan2(length(ref(a) - ref(c)), length(ref(a) + ref(c)));
        tiny.add(error_ulps(angle_between(a, c), want_tiny), a);
    }
    HAMILTON_CHECK_WORSTS(ulps::transcendental, w, tiny);
    CHECK(angle_between(quat<T>{}, quat<T>{}) == T(0));
    CHECK(hamilton::test::is_nan(angle_between(quat<T>{}, quat<T>{T(NAN), 0, 0, 1})));
}

TEST_CASE("angle_between keeps a 1e-7 rad difference in float, where 2 acos(|a.b|) gives 0",
          "[rotation][angle_between]") {
    const quatf a = normalize(quatf{0.1f, -0.7f, 0.3f, 0.6f});
    const quatf b = a * from_axis_angle(vec3f{0, 0, 1}, 1e-7f);
    const long double want = 4 * std::atan2(length(ref(a) - ref(b)), length(ref(a) + ref(b)));
    CHECK(std::fabs(want - 1e-7L) < 1e-8L);
    CHECK(error_ulps(angle_between(a, b), want) <= ulps::transcendental);
    // GLM's formula: 0 in IEEE. Under fast math (a normalized through rsqrt, dot reassociated) it
    // gives 0 or some 1e-4, depending on how dot(a, b) rounds: wrong either way, by more than the
    // whole answer's half.
    const float naive = 2 * std::acos(std::min(1.0f, std::fabs(dot(a, b))));
    if (HAMILTON_TEST_FAST_MATH) CHECK(std::fabs(naive - float(want)) > 0.5f * float(want));
    else CHECK(naive == 0.0f);
}

TEMPLATE_TEST_CASE("same_rotation treats q and -q as equal and honours the tolerance",
                   "[rotation][same_rotation]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    const quat<T> q = from_axis_angle(vec3<T>{1, 2, 3}, T(0.7));
    CHECK(same_rotation(q, -q, T(0)));
    CHECK(q != -q);
    const quat<T> r = q * from_axis_angle(vx<T>(), T(1e-3));
    CHECK(same_rotation(q, r, T(1.001e-3)));
    CHECK_FALSE(same_rotation(q, r, T(0.999e-3)));
    CHECK_FALSE(same_rotation(q, quat<T>{T(NAN), 0, 0, 1}, T(10)));
}

// ---------------------------------------------------------------------------------------------
// swing_twist

TEMPLATE_TEST_CASE("swing_twist: q == swing * twist, twist about the axis, swing perpendicular",
                   "[rotation][swing_twist][property]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(51);
    worst_error recompose, twist_axis, swing_perp, swing_arc;
    for (int n = 0; n < 4000; ++n) {
        const quat<T> q = random_unit<T>(g);
        const vec3<T> axis = random_direction<T>(g, T(3));
        const swing_twist_parts<T> st = swing_twist(q, axis);
        recompose.add(error_ulps(st.swing * st.twist, ref(q)), q);
        const vec3<long double> ah = normalize(ref(axis));
        twist_axis.add(static_cast<double>(length(cross(vector_part(ref(st.twist)), ah)) / eps<T>), q);
        swing_perp.add(static_cast<double>(std::fabs(dot(vector_part(ref(st.swing)), ah)) / eps<T>), q);
        CHECK(st.swing.w >= T(0));
        CHECK(error_ulps(length(st.twist), 1.0L) <= ulps::arithmetic);
        // The swing is the shortest arc from the axis to where q takes it. Both factors are
        // conditioned by 1 / cos(swing angle / 2) = 1 / |(w, projection)| (undefined at a half-turn
        // swing), so judge the error in that unit.
        const long double cond = length(quat<long double>{dot(vector_part(ref(q)), ah) * ah, (long double)q.w});
        swing_arc.add(static_cast<double>(rotation_distance(st.swing, from_to(ah, rotate(ref(q), ah))) * cond / eps<T>), q);
    }
    HAMILTON_CHECK_WORSTS(ulps::division, recompose, twist_axis, swing_perp, swing_arc);
}

TEMPLATE_TEST_CASE("swing_twist: hand-built factors come back, degenerate cases are defined",
                   "[rotation][swing_twist]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    const quat<T> swing = from_axis_angle(vx<T>(), T(0.5)), twist = from_axis_angle(vz<T>(), T(0.7));
    const swing_twist_parts<T> st = swing_twist(swing * twist, T(4) * vz<T>());
    CHECK(error_ulps(st.twist, ref(twist)) <= ulps::division);
    CHECK(error_ulps(st.swing, ref(swing)) <= ulps::division);
    // A half turn about an axis perpendicular to the twist axis has no twist.
    const swing_twist_parts<T> half = swing_twist(quat<T>{1, 0, 0, 0}, vz<T>());
    CHECK(half.twist == quat<T>{});
    CHECK(half.swing == quat<T>{1, 0, 0, 0});
    // Zero axis: no twist, whatever the sign of w.
    for (const quat<T>& q : {twist, -twist}) {
        const swing_twist_parts<T> zero = swing_twist(q, vec3<T>{});
        CHECK(zero.twist == quat<T>{});
        CHECK(zero.swing == q);
    }
    // Pure twist: swing is the identity.
    const swing_twist_parts<T> pure = swing_twist(twist, vz<T>());
    if (HAMILTON_TEST_FMA)  // FMA: the projection's sums are contracted, so an ulp, not bitwise
        CHECK(error_ulps(pure.twist, ref(twist)) <= 1);
    else
        CHECK_THAT(pure.twist, is_exactly(twist));
    CHECK(error_ulps(pure.swing, quat<long double>{}) <= ulps::arithmetic);
    CHECK(all_nan(swing_twist(quat<T>{T(NAN), 0, 0, 1}, vz<T>()).swing));
}
