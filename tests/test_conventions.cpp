// SPDX-License-Identifier: MIT
// One check per stated convention: each numbered line of the block at the top of quat.hpp, then the
// rotation conventions of issue 3. Other headers append their own sections below, in the same form:
// a banner naming the source of the conventions, then one TEST_CASE per line of it.
#include "support/rotation_support.hpp"

#include <glm/gtc/quaternion.hpp>

#include <cstring>

using namespace hamilton;
using namespace hamilton::test;
using namespace hamilton::literals;

// =============================================================================================
// quat.hpp, conventions block

TEMPLATE_TEST_CASE("convention 1: storage and construction order is x, y, z, w, default is the identity",
                   "[conventions][quat]", HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    constexpr quat<T> q{1, 2, 3, 4};
    // quat{x, y, z, w} is w + xi + yj + zk: the document's a = w, b = x, c = y, d = z.
    STATIC_REQUIRE(q == quat<T>(4 + 1_i + 2_j + 3_k));
    STATIC_REQUIRE(real_part(q) == T(4));
    STATIC_REQUIRE(vector_part(q) == vec3<T>{1, 2, 3});
    // Memory order is the storage order, with no padding.
    STATIC_REQUIRE(sizeof(quat<T>) == 4 * sizeof(T));
    T raw[4];
    std::memcpy(raw, &q, sizeof raw);
    CHECK(raw[0] == T(1));
    CHECK(raw[1] == T(2));
    CHECK(raw[2] == T(3));
    CHECK(raw[3] == T(4));
    STATIC_REQUIRE(quat<T>{} == quat<T>{0, 0, 0, 1});
    // The only w-first spelling is the named one: from_wxyz(w, x, y, z).
    STATIC_REQUIRE(from_wxyz<T>(4, 1, 2, 3) == q);
    STATIC_REQUIRE(from_wxyz<T>(1, 0, 0, 0) == quat<T>{});
}

TEMPLATE_TEST_CASE("convention 2: a * b applies b first, then a (p -> q p q^-1)", "[conventions][quat][rotation]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    const T quarter = hamilton::pi<T> / T(2);
    const quat<T> a = from_axis_angle(vec3<T>{1, 0, 0}, quarter);  // 90° about x
    const quat<T> b = from_axis_angle(vec3<T>{0, 1, 0}, quarter);  // 90° about y
    const vec3<T> z{0, 0, 1};
    // b first: z -> x, then a leaves x alone. (a first would give z -> -y -> -y.)
    CHECK(error_ulps(rotate(a * b, z), vec3<long double>{1, 0, 0}) <= ulps::division);
    CHECK(error_ulps(rotate(a * b, z), rotate(a, rotate(b, z))) <= ulps::division);
    CHECK(length(rotate(a * b, z) - rotate(b, rotate(a, z))) > T(1));  // section 10's order is wrong
    // The same order as matrices: to_mat3(a * b) == to_mat3(a) * to_mat3(b).
    CHECK(error_ulps(to_mat3(a * b), to_mat3(a) * to_mat3(b)) <= ulps::division);
    // A point moves by q p q^-1.
    const vec3<T> p{T(0.3), T(-0.4), T(0.5)};
    CHECK(error_ulps(rotate(a, p), vector_part(ref(a) * quat<long double>::pure(ref(p)) * inverse(ref(a)))) <=
          ulps::division);
}

TEMPLATE_TEST_CASE("convention 3: radians, and a positive angle is counterclockwise seen from the axis tip",
                   "[conventions][quat][rotation]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    const T quarter = hamilton::pi<T> / T(2);  // radians: a quarter turn is π/2, not 90
    const vec3<T> x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
    // Right-hand rule: about z, x -> y; about x, y -> z; about y, z -> x.
    CHECK(error_ulps(rotate(from_axis_angle(z, quarter), x), ref(y)) <= ulps::division);
    CHECK(error_ulps(rotate(from_axis_angle(x, quarter), y), ref(z)) <= ulps::division);
    CHECK(error_ulps(rotate(from_axis_angle(y, quarter), z), ref(x)) <= ulps::division);
    CHECK(error_ulps(rotate(from_axis_angle(z, -quarter), x), -ref(y)) <= ulps::division);
    CHECK(error_ulps(to_axis_angle(from_axis_angle(z, quarter)).angle, (long double)quarter) <= ulps::transcendental);
}

TEMPLATE_TEST_CASE("convention 4: q and -q are the same rotation, == does not identify them, same_rotation does",
                   "[conventions][quat][rotation]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(4);
    for (int n = 0; n < 100; ++n) {
        const quat<T> q = random_unit<T>(g);
        const vec3<T> v = random_vec3<T>(g);
        // Bitwise also on FMA targets: rotate() fuses in one fixed order, each fma's product one
        // component of q times one of v or t, which negating q leaves exactly as it was.
        if (HAMILTON_TEST_ROTATE_EXACT) {
            CHECK(rotate(-q, v) == rotate(q, v));
        } else {
            const vec3<T> r = rotate(q, v);  // FMA left to the compiler: two copies may fuse differently
            CHECK(error_ulps(rotate(-q, v), vec3<long double>{r.x, r.y, r.z}) <= ulps::arithmetic);
        }
        CHECK(to_mat3(-q) == to_mat3(q));
        CHECK(q != -q);
        CHECK(same_rotation(q, -q, T(0)));
        CHECK(angle_between(q, -q) == T(0));
    }
}

TEMPLATE_TEST_CASE("convention 5: a / b is a b^-1, left_divide(a, b) is a^-1 b", "[conventions][quat]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(5);
    for (int n = 0; n < 100; ++n) {
        const quat<T> a = random_general<T>(g, 2), b = random_general<T>(g, 2);
        CHECK(error_ulps(a / b, ref(a) * inverse(ref(b))) <= 2 * ulps::division);
        CHECK(error_ulps(left_divide(a, b), inverse(ref(a)) * ref(b)) <= 2 * ulps::division);
    }
    STATIC_REQUIRE(1_j / (1 + 1_i) == 0.5 * (1_j + 1_k));
    STATIC_REQUIRE(left_divide(1 + 1_i, 1_j) == 0.5 * (1_j - 1_k));
}

// =============================================================================================
// Issue 3, rotation conventions (rotation.hpp, mat3.hpp, mat4.hpp)

TEMPLATE_TEST_CASE("rotation convention: mat3/mat4 are column-major with m(row, col), like GLM and OpenGL",
                   "[conventions][matrix]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    const quat<T> q = normalize(quat<T>{T(0.1), T(0.7), T(-0.2), T(0.6)});
    const mat3<T> m = to_mat3(q);
    for (std::size_t c = 0; c < 3; ++c)
        for (std::size_t r = 0; r < 3; ++r) CHECK(m(r, c) == m.data[c * 3 + r]);
    // Column c is the image of the c-th basis vector.
    CHECK(error_ulps(m.column(0), rotate(ref(q), vec3<long double>{1, 0, 0})) <= ulps::division);
    CHECK(error_ulps(m.column(2), rotate(ref(q), vec3<long double>{0, 0, 1})) <= ulps::division);
    // The same array as GLM's mat3_cast: glm::value_ptr order is ours.
    const glm::mat<3, 3, T> gm = glm::mat3_cast(to_glm(q));
    T raw[9];
    std::memcpy(raw, &gm, sizeof raw);
    for (std::size_t i = 0; i < 9; ++i) CHECK(std::fabs(raw[i] - m.data[i]) <= ulps::division * eps<T>);
    // mat4: translation in column 3, data[12..14].
    const mat4<T> m4 = to_mat4(q, vec3<T>{5, 6, 7});
    CHECK(m4(0, 3) == T(5));
    CHECK(m4.data[12] == T(5));
    CHECK(m4.data[14] == T(7));
    CHECK(m4(0, 1) == m(0, 1));
}

TEMPLATE_TEST_CASE("rotation convention: to_mat3(q) * v == rotate(q, v)", "[conventions][matrix][rotation]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(6);
    for (int n = 0; n < 200; ++n) {
        const quat<T> q = random_unit<T>(g);
        const vec3<T> v = random_vec3<T>(g);
        CHECK(error_ulps(to_mat3(q) * v, rotate(ref(q), ref(v))) <= ulps::division);
        CHECK(error_ulps(transform_point(to_mat4(q), v), rotate(ref(q), ref(v))) <= ulps::division);
    }
}

TEST_CASE("rotation convention: the document's section 10 product order is the README's stated error",
          "[conventions][rotation][document]") {
    // Section 10: "qq' represents first applying the q rotation, then applying the q' rotation".
    // With p -> q p q^-1, (q q') p (q q')^-1 = q (q' p q'^-1) q^-1: q' acts first.
    const quatd q = from_axis_angle(vec3d{0, 0, 1}, 0.5), qp = from_axis_angle(vec3d{1, 0, 0}, 0.5);
    const vec3d v{0.2, 0.3, 0.9};
    CHECK(error_ulps(rotate(q * qp, v), rotate(ref(q), rotate(ref(qp), ref(v)))) <= ulps::division);
    CHECK(length(rotate(q * qp, v) - rotate(qp, rotate(q, v))) > 0.05);
}

TEMPLATE_TEST_CASE("rotation convention: to_axis_angle gives an angle in [0, pi], the identity's axis is +x",
                   "[conventions][rotation]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    CHECK(to_axis_angle(quat<T>{}).axis == vec3<T>{1, 0, 0});
    CHECK(to_axis_angle(quat<T>{}).angle == T(0));
    const axis_angle<T> aa = to_axis_angle(from_axis_angle(vec3<T>{0, 1, 0}, T(4)));  // 4 rad > π
    CHECK(error_ulps(aa.angle, 2 * hamilton::pi<long double> - 4) <= ulps::transcendental);
    CHECK(error_ulps(aa.axis, vec3<long double>{0, -1, 0}) <= ulps::arithmetic);
}

TEMPLATE_TEST_CASE("rotation convention: swing_twist is q == swing * twist, twist applied first",
                   "[conventions][rotation]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    const quat<T> q = normalize(quat<T>{T(0.3), T(0.2), T(0.5), T(0.7)});
    const swing_twist_parts<T> st = swing_twist(q, vec3<T>{0, 0, 1});
    CHECK(error_ulps(st.swing * st.twist, ref(q)) <= ulps::division);
    CHECK(st.twist.x == T(0));
    CHECK(st.twist.y == T(0));
}

TEMPLATE_TEST_CASE("rotation convention: look_axis names which local axis looks along forward",
                   "[conventions][rotation]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    const vec3<T> f = normalize(vec3<T>{1, 2, -3}), up{0, 1, 0};
    CHECK(error_ulps(rotate(look_rotation(f, up, look_axis::minus_z), vec3<T>{0, 0, -1}), ref(f)) <= 2 * ulps::division);
    CHECK(error_ulps(rotate(look_rotation(f, up, look_axis::plus_z), vec3<T>{0, 0, 1}), ref(f)) <= 2 * ulps::division);
    // Both keep +Y on the up side.
    CHECK(dot(rotate(look_rotation(f, up, look_axis::minus_z), up), up) > T(0));
    CHECK(dot(rotate(look_rotation(f, up, look_axis::plus_z), up), up) > T(0));
}
