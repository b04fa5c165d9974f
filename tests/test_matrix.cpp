// SPDX-License-Identifier: MIT
// mat3.hpp, mat4.hpp and the matrix conversions of rotation.hpp: layout and algebra, to_mat3/to_mat4
// against GLM's mat3_cast/mat4_cast, from_mat3 (Shepperd) against the long double reference, near
// half turns where the trace formula fails, on drifted and scaled input, and reflections reported.
#include "support/rotation_support.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

using namespace hamilton;
using namespace hamilton::test;

namespace {

// The trace-only conversion found in many code bases (and the first branch of every Shepperd
// implementation): w = sqrt(1 + trace) / 2, vector part from the antisymmetric part over 4w.
template <class T>
quat<T> trace_only_from_mat3(const mat3<T>& m) {
    const T w = std::sqrt(T(1) + m(0, 0) + m(1, 1) + m(2, 2)) / T(2);
    const T f = T(1) / (T(4) * w);
    return {(m(2, 1) - m(1, 2)) * f, (m(0, 2) - m(2, 0)) * f, (m(1, 0) - m(0, 1)) * f, w};
}

template <class T>
constexpr mat3<T> diagonal(T a, T b, T c) {
    return {vec3<T>{a, 0, 0}, vec3<T>{0, b, 0}, vec3<T>{0, 0, c}};
}
}  // namespace

// ---------------------------------------------------------------------------------------------
// Layout and algebra

TEMPLATE_TEST_CASE("mat3 is column-major with m(row, col) access, like GLM", "[matrix][mat3]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    constexpr mat3<T> m = from_rows(vec3<T>{1, 2, 3}, vec3<T>{4, 5, 6}, vec3<T>{7, 8, 10});
    STATIC_REQUIRE(m(0, 1) == T(2));
    STATIC_REQUIRE(m(1, 0) == T(4));
    STATIC_REQUIRE(m.data[1] == T(4));  // data[col * 3 + row]
    STATIC_REQUIRE(m.data[3] == T(2));
    STATIC_REQUIRE(m.column(2) == vec3<T>{3, 6, 10});
    STATIC_REQUIRE(m.row(2) == vec3<T>{7, 8, 10});
    STATIC_REQUIRE(m * vec3<T>{1, 0, 0} == m.column(0));
    STATIC_REQUIRE(m * vec3<T>{1, 1, 1} == vec3<T>{6, 15, 25});
    STATIC_REQUIRE(transpose(m).row(0) == m.column(0));
    STATIC_REQUIRE(determinant(m) == T(-3));
    STATIC_REQUIRE(mat3<T>{} == diagonal<T>(1, 1, 1));
    STATIC_REQUIRE(m + m == T(2) * m);
    STATIC_REQUIRE(m - m == T(0) * m);
    STATIC_REQUIRE(m * T(3) == T(3) * m);
    // The same memory as glm::mat3, element for element.
    const glm::mat<3, 3, T> g = to_glm(m);
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) CHECK(g[c][r] == m(static_cast<std::size_t>(r), static_cast<std::size_t>(c)));
    CHECK(from_glm(g) == m);
    CHECK(from_glm(g * glm::vec<3, T>(1, -2, 5)) == m * vec3<T>{1, -2, 5});
}

TEMPLATE_TEST_CASE("matrix products apply the right factor first, like quaternion products",
                   "[matrix][mat3][mat4]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(3);
    for (int n = 0; n < 200; ++n) {
        const quat<T> qa = random_unit<T>(g), qb = random_unit<T>(g);
        const mat3<T> a = to_mat3(qa), b = to_mat3(qb);
        const vec3<T> v = random_vec3<T>(g);
        const vec3<long double> want = mat3l(to_mat3(ref(qa))) * (to_mat3(ref(qb)) * ref(v));
        CHECK(error_ulps((a * b) * v, want) <= 2 * ulps::division);
        CHECK(error_ulps(to_mat3(qa * qb), mat3l(to_mat3(ref(qa)) * to_mat3(ref(qb)))) <=
              2 * ulps::division);
        // mat4: the rigid transforms compose the same way; transform_point = R p + t.
        const vec3<T> ta = random_vec3<T>(g), tb = random_vec3<T>(g);
        const mat4<T> ma = to_mat4(qa, ta), mb = to_mat4(qb, tb);
        const vec3<long double> pw = to_mat3(ref(qa)) * (to_mat3(ref(qb)) * ref(v) + ref(tb)) + ref(ta);
        CHECK(error_ulps(transform_point(ma * mb, v), pw) <= 4 * ulps::division);
        CHECK(error_ulps(transform_point(ma, v), to_mat3(ref(qa)) * ref(v) + ref(ta)) <= 2 * ulps::division);
    }
    STATIC_REQUIRE(mat4<T>(mat3<T>{}, vec3<T>{1, 2, 3}).translation() == vec3<T>{1, 2, 3});
    STATIC_REQUIRE(mat4<T>(mat3<T>{}, vec3<T>{1, 2, 3}).data[13] == T(2));  // column 3 holds t
    STATIC_REQUIRE(mat4<T>(mat3<T>{}, vec3<T>{1, 2, 3})(1, 3) == T(2));
    STATIC_REQUIRE(mat4<T>{}.linear() == mat3<T>{});
}

// ---------------------------------------------------------------------------------------------
// to_mat3 / to_mat4

TEMPLATE_TEST_CASE("to_mat3 agrees with GLM mat3_cast and the long double reference, orthonormal, det 1",
                   "[matrix][to_mat3][glm]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(33);
    worst_error vs_ref, vs_glm, ortho, det;
    for (int n = 0; n < 4000; ++n) {
        const quat<T> q = random_unit<T>(g);
        const mat3<T> m = to_mat3(q);
        vs_ref.add(error_ulps(m, to_mat3(ref(q))), q);
        vs_glm.add(error_ulps(m, from_glm(glm::mat3_cast(to_glm(q)))), q);
        // mᵀm = I and det m = 1, evaluated exactly enough in long double, in ulps of T.
        ortho.add(static_cast<double>(max_abs_diff(mat3l(transpose(m)) * mat3l(m), mat3l{}) / eps<T>), q);
        det.add(static_cast<double>(std::fabs(determinant(mat3l(m)) - 1) / eps<T>), q);
        if (HAMILTON_TEST_FMA) {
            // FMA: the two inlined copies may fuse a different product of each sum (a b + c d as
            // fma(a, b, c d) or fma(c, d, a b)), so q and -q agree to a few roundings, not bitwise.
            CHECK(error_ulps(to_mat3(-q), mat3l(m)) <= ulps::arithmetic);
        } else {
            CHECK(to_mat3(-q) == m);
        }
    }
    HAMILTON_CHECK_WORSTS(ulps::division, vs_ref, vs_glm, ortho, det);
    CHECK(hamilton::test::is_nan(to_mat3(quat<T>{0, 0, 0, 0}).data[0]));
}

TEMPLATE_TEST_CASE("to_mat3's vector-lane form gives the scalar form's bits, near-unit boundary and far q included",
                   "[matrix][to_mat3]", HAMILTON_REAL_TYPES) {
    // float (and double with AVX) takes to_mat3_lanes where GNU vectors and SSE are there; the
    // scalar form is the same expressions one entry at a time, and is what constant evaluation runs.
    // Without contraction or fast math the two must agree bit for bit, so one wrong lane, sign or
    // operand order fails here.
    using T = TestType;
    const auto scalar_form = [](const quat<T>& q) { return detail::to_mat3_scalar(q); };
    const auto agree = [](const mat3<T>& a, const mat3<T>& b) {
        if (!HAMILTON_TEST_FMA && !HAMILTON_TEST_FAST_MATH)
            return std::memcmp(a.data, b.data, sizeof a.data) == 0;
        return error_ulps(a, mat3l(b)) <= ulps::arithmetic;
    };
    rng g(34);
    int bad = 0, bad4 = 0;
    for (int k = 0; k < 4000; ++k) {
        quat<T> q = random_unit<T>(g);
        // Every fourth q off unit: inside near_unit (the fast path) or just outside (the far path).
        if (k % 4 == 1) q = q * (T(1) + detail::near_unit<T> / T(4));
        if (k % 4 == 2) q = q * (T(1) + T(2) * detail::near_unit<T>);
        if (k % 4 == 3) q = q * T(-3);
        bad += agree(to_mat3(q), scalar_form(q)) ? 0 : 1;
        // to_mat4 builds its columns from the same lanes: the rotation block, the zeros of row 3
        // (+0, as mat4's constructor writes them) and the translation column.
        const vec3<T> t{T(k), T(-0.5), T(1e3)};
        const mat4<T> m4 = to_mat4(q, t), want4(scalar_form(q), t);
        bool same4 = agree(m4.linear(), want4.linear());
        for (std::size_t i = 3; i < 16; i += 4) same4 = same4 && std::memcmp(&m4.data[i], &want4.data[i], sizeof(T)) == 0;
        same4 = same4 && std::memcmp(m4.data + 12, want4.data + 12, 4 * sizeof(T)) == 0;
        bad4 += same4 ? 0 : 1;
    }
    CHECK(bad == 0);
    CHECK(bad4 == 0);
    // Constant evaluation runs the scalar form: a near-unit q and a far one.
    constexpr quat<T> c1{T(0.48), T(0.6), T(0), T(-0.64)}, c2{T(0.25), T(-0.5), T(0.5), T(0.625)};
    constexpr mat3<T> m1 = to_mat3(c1), m2 = to_mat3(c2);
    const auto at_run_time = [](const quat<T>& c) {
        return to_mat3(quat<T>{opaque(c.x), opaque(c.y), opaque(c.z), opaque(c.w)});
    };
    CHECK(agree(at_run_time(c1), m1));
    CHECK(agree(at_run_time(c2), m2));
}

TEMPLATE_TEST_CASE("to_mat3 of a drifted q is still a rotation, GLM mat3_cast of it is not",
                   "[matrix][to_mat3][glm]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    const quat<T> unit = normalize(quat<T>{T(0.3), T(-0.5), T(0.1), T(0.8)});
    const quat<T> drifted = unit * T(1.001);  // |q| = 1.001 after many unnormalized products
    const mat3<T> m = to_mat3(drifted);
    CHECK(error_ulps(m, to_mat3(ref(unit))) <= ulps::division);
    CHECK(std::fabs(determinant(mat3l(m)) - 1) <= ulps::division * eps<T>);
    // GLM assumes |q| = 1: its matrix is no longer orthogonal (det ≈ 1 + 6·0.001 for this q).
    const mat3<T> gm = from_glm(glm::mat3_cast(to_glm(drifted)));
    CHECK(std::fabs(determinant(gm) - T(1)) > T(1e-3));
}

TEMPLATE_TEST_CASE("to_mat4 is mat4_cast followed by the translation", "[matrix][to_mat4][glm]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(44);
    for (int n = 0; n < 200; ++n) {
        const quat<T> q = random_unit<T>(g);
        const vec3<T> t = random_vec3<T>(g, T(10));
        const mat4<T> m = to_mat4(q, t);
        const mat4<T> gm = from_glm(glm::translate(glm::mat<4, 4, T>(T(1)), to_glm(t)) * glm::mat4_cast(to_glm(q)));
        for (std::size_t i = 0; i < 16; ++i) CHECK(std::fabs(m.data[i] - gm.data[i]) <= ulps::division * eps<T> * T(10));
        CHECK(m.linear() == to_mat3(q));
        CHECK(m.translation() == t);
        CHECK(m(3, 0) == T(0));
        CHECK(m(3, 3) == T(1));
        CHECK(from_glm(glm::mat4_cast(to_glm(q))).linear() == from_glm(glm::mat3_cast(to_glm(q))));
    }
}

// ---------------------------------------------------------------------------------------------
// from_mat3

TEMPLATE_TEST_CASE("from_mat3 round trips and matches the long double reference and GLM quat_cast (up to sign)",
                   "[matrix][from_mat3][property][glm]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(55);
    worst_error trip, vs_ref, vs_glm, unit;
    for (int n = 0; n < 4000; ++n) {
        const quat<T> q = random_unit<T>(g);
        const mat3<T> m = to_mat3(q);
        const quat<T> back = from_mat3(m);
        trip.add(static_cast<double>(rotation_distance(back, q) / eps<T>), q);
        vs_ref.add(error_ulps(back, from_mat3(mat3l(m))), q);
        vs_glm.add(sign_free_error_ulps(back, from_glm(glm::quat_cast(to_glm(m)))), q);
        unit.add(error_ulps(length(back), 1.0L), q);
        CHECK(back.w >= T(0));
        // The matrix round trip the other way.
        trip.add(error_ulps(to_mat3(back), mat3l(m)), q);
    }
    HAMILTON_CHECK_WORSTS(ulps::division, trip, vs_ref, vs_glm);
    HAMILTON_CHECK_WORST(unit, ulps::arithmetic);
    CHECK_THAT(from_mat3(mat3<T>{}), is_exactly(quat<T>{}));
}

TEMPLATE_TEST_CASE("from_mat3 is accurate near a half turn, where the trace formula fails",
                   "[matrix][from_mat3]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    const vec3<T> axis = normalize(vec3<T>{2, -3, 6});
    for (const T d : {T(0), T(1e-9), T(1e-6), T(1e-4), T(1e-2)}) {
        INFO("pi - " << d);
        const quat<T> q = from_axis_angle(axis, pi<T> - d);
        const mat3<T> m = to_mat3(q);
        const quat<long double> want = from_mat3(mat3l(m));
        CHECK(error_ulps(from_mat3(m), want) <= ulps::division);
        CHECK(rotation_distance(from_mat3(m), q) <= ulps::division * eps<T>);
        // GLM's quat_cast takes the largest component too, so it is accurate here.
        CHECK(sign_free_error_ulps(from_glm(glm::quat_cast(to_glm(m))), want) <= ulps::division);
        // The trace formula divides by w ≈ d / 2, computed from 1 + trace ≈ d²: NaN or far off.
        const quat<T> tr = trace_only_from_mat3(m);
        if (d < T(1e-4) || (sizeof(T) == sizeof(float) && d <= T(1e-4)))
            CHECK((all_nan(tr) || hamilton::test::is_inf(tr.x) || sign_free_error_ulps(tr, want) > 1000));
    }
}

TEMPLATE_TEST_CASE("from_mat3 takes each of Shepperd's four candidates, with w >= 0 whatever the sign of q.w",
                   "[matrix][from_mat3]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    // q with its largest component in each slot in turn, and q.w of either sign: from_mat3 chooses
    // the candidate without a branch, so every choice and both signs are checked against q itself.
    // The other components are small, so any other candidate (t = 4c² of a small c, from 1 ± the
    // diagonal entries, cancels) would be hundreds of ulps off.
    const T big = T(0.9);
    for (int slot = 0; slot < 4; ++slot) {
        for (const T w_sign : {T(1), T(-1)}) {
            T v[4] = {T(0.02), T(-0.015), T(0.01), T(0.005)};
            v[slot] = big;
            v[3] = w_sign * v[3];
            const quat<T> q = normalize(quat<T>{v[0], v[1], v[2], v[3]});
            const quat<T> want = q.w < T(0) ? -q : q;
            INFO("largest component " << slot << ", q.w " << q.w);
            const quat<T> got = from_mat3(to_mat3(q));
            CHECK(got.w >= T(0));
            CHECK(error_ulps(got, quat<long double>{want.x, want.y, want.z, want.w}) <= ulps::division);
        }
    }
    // Half turns about the axes: w = 0 and ties between two of the four candidates.
    for (const quat<T>& q : {quat<T>{1, 0, 0, 0}, quat<T>{0, 1, 0, 0}, quat<T>{0, 0, 1, 0}}) {
        const quat<T> got = from_mat3(to_mat3(q));
        CHECK(got.w >= T(0));
        CHECK(rotation_distance(got, q) <= ulps::division * eps<T>);
    }
}

TEMPLATE_TEST_CASE("from_mat3 of a drifted or scaled matrix: a unit quaternion near the rotation, GLM's is not unit",
                   "[matrix][from_mat3][glm]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(66);
    worst_error drift;
    const T delta = sizeof(T) == sizeof(float) ? T(1e-3) : T(1e-6);
    int glm_not_unit = 0, cases = 0;
    for (int n = 0; n < 1000; ++n) {
        const quat<T> q = random_unit<T>(g);
        mat3<T> e;
        for (T& x : e.data) x = uniform<T>(g, T(-1), T(1));
        const mat3<T> m = to_mat3(q) + delta * e;  // every entry off by up to delta
        const quat<T> got = from_mat3(m);
        CHECK(error_ulps(length(got), 1.0L) <= ulps::arithmetic);
        drift.add(static_cast<double>(rotation_distance(got, q) / delta), q);
        ++cases;
        if (std::fabs(length(from_glm(glm::quat_cast(to_glm(m)))) - T(1)) > 64 * eps<T>) ++glm_not_unit;
    }
    // The rotation error is a small multiple of the drift (in radians per unit of entry error).
    HAMILTON_CHECK_WORST(drift, 4.0);
    CHECK(glm_not_unit > cases * 95 / 100);

    // Scale: the linear part of a model matrix R * diag(sx, sy, sz) gives R exactly (to rounding).
    const quat<T> q = normalize(quat<T>{T(0.2), T(0.4), T(-0.6), T(0.5)});
    for (const mat3<T>& s : {diagonal<T>(2, 2, 2), diagonal<T>(2, T(0.5), 3), diagonal<T>(T(1e-3), 1, T(1e3))}) {
        const mat3<T> m = to_mat3(q) * s;
        CHECK(rotation_distance(from_mat3(m), q) <= ulps::division * eps<T>);
        // GLM's quat_cast treats the scale as rotation: not unit, and not q's rotation.
        const quatf gq(from_glm(glm::quat_cast(to_glm(m))));
        CHECK(std::fabs(length(gq) - 1.0f) > 0.1f);
    }
}

TEMPLATE_TEST_CASE("from_mat3 reports reflections and singular matrices instead of returning a rotation",
                   "[matrix][from_mat3][glm]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    const mat3<T> minus_identity = diagonal<T>(-1, -1, -1);
    const mat3<T> mirror_z = diagonal<T>(1, 1, -1);
    CHECK_FALSE(try_from_mat3(minus_identity).has_value());
    CHECK_FALSE(try_from_mat3(mirror_z).has_value());
    CHECK(all_nan(from_mat3(minus_identity)));
    CHECK(all_nan(from_mat3(mirror_z)));
    // GLM's quat_cast returns something for a reflection, silently: (x = 0.707) for -I, |q| = 0.707.
    const quat<T> g_minus = from_glm(glm::quat_cast(to_glm(minus_identity)));
    CHECK(g_minus.x == std::sqrt(T(2)) / T(2));
    CHECK(g_minus.w == T(0));
    rng g(77);
    for (int n = 0; n < 200; ++n) {
        const mat3<T> r = to_mat3(random_unit<T>(g));
        CHECK_FALSE(try_from_mat3(T(-1) * r).has_value());
        CHECK_FALSE(try_from_mat3(r * mirror_z).has_value());
        CHECK(try_from_mat3(r).has_value());
    }
    // Singular: a zero column, coplanar columns.
    CHECK_FALSE(try_from_mat3(mat3<T>{vec3<T>{1, 0, 0}, vec3<T>{0, 1, 0}, vec3<T>{}}).has_value());
    CHECK_FALSE(try_from_mat3(mat3<T>{vec3<T>{1, 0, 0}, vec3<T>{0, 1, 0}, vec3<T>{1, 1, 0}}).has_value());
    CHECK_FALSE(try_from_mat3(mat3<T>{T(0) * mat3<T>{}}).has_value());
    // Not finite.
    mat3<T> bad;
    bad(1, 2) = T(NAN);
    CHECK_FALSE(try_from_mat3(bad).has_value());
    bad(1, 2) = std::numeric_limits<T>::infinity();
    CHECK_FALSE(try_from_mat3(bad).has_value());
    CHECK(all_nan(from_mat3(bad)));
}
