// SPDX-License-Identifier: MIT
// try_decompose_trs and to_mat4(trs) (decompose.hpp): round trips against parts composed in long
// double, the stated rejections, and GLM's gtx/matrix_decompose where it is right and where not.
#define GLM_ENABLE_EXPERIMENTAL
#include "support/rotation_support.hpp"

#include <hamilton/decompose.hpp>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtx/matrix_decompose.hpp>

using namespace hamilton;
using namespace hamilton::test;

namespace {

using L = long double;

/// T · R · S composed in long double and rounded to T.
template <class T>
mat4<T> compose(const vec3<T>& t, const quat<T>& r, const vec3<T>& s) {
    const mat3<L> m = to_mat3(quat<L>(r));
    const mat3<L> rs{m.column(0) * L(s.x), m.column(1) * L(s.y), m.column(2) * L(s.z)};
    return mat4<T>(mat4<L>(rs, vec3<L>(t)));
}

template <class T>
L max_rel_diff(const vec3<T>& got, const vec3<T>& want) {
    return std::max({std::fabs(L(got.x) - L(want.x)) / std::fabs(L(want.x)),
                     std::fabs(L(got.y) - L(want.y)) / std::fabs(L(want.y)),
                     std::fabs(L(got.z) - L(want.z)) / std::fabs(L(want.z))});
}

struct glm_parts {
    bool ok;
    glm::dvec3 scale, translation, skew;
    glm::dquat rotation;
    glm::dvec4 perspective;
};
glm_parts glm_decompose(const mat4<double>& m) {
    glm_parts p{};
    p.ok = glm::decompose(to_glm(m), p.scale, p.rotation, p.translation, p.skew, p.perspective);
    return p;
}

}  // namespace

TEMPLATE_TEST_CASE("try_decompose_trs recovers T, R and S, reflections in scale.x", "[decompose]", HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    rng g(301);
    for (int i = 0; i < 2000; ++i) {
        const quat<T> r = canonical(random_unit<T>(g));
        const vec3<T> t = random_vec3<T>(g, T(100));
        // Scales 10^[-6, 6] per axis, any signs.
        vec3<T> s;
        for (T* c : {&s.x, &s.y, &s.z}) *c = static_cast<T>(std::pow(10.0L, uniform<L>(g, -6, 6))) * (g() & 1 ? T(1) : T(-1));
        const mat4<T> m = compose(t, r, s);
        const std::optional<trs<T>> d = try_decompose_trs(m);
        REQUIRE(d);
        CHECK(d->translation == t);
        const int negatives = (s.x < 0) + (s.y < 0) + (s.z < 0);
        // Only scale.x carries a sign; its sign is the determinant's.
        CHECK(d->scale.y > T(0));
        CHECK(d->scale.z > T(0));
        CHECK((d->scale.x < T(0)) == (negatives % 2 == 1));
        const vec3<T> mag{std::fabs(s.x), std::fabs(s.y), std::fabs(s.z)};
        const vec3<T> got{std::fabs(d->scale.x), d->scale.y, d->scale.z};
        CHECK(max_rel_diff(got, mag) <= 4 * eps<T>);
        CHECK(d->rotation.w >= T(0));
        // Rebuilding gives m back (relative to each column's length).
        const mat4<T> back = to_mat4(*d);
        for (std::size_t c = 0; c < 3; ++c) {
            const vec3<L> want = vec3<L>(m.linear().column(c)), have = vec3<L>(back.linear().column(c));
            CHECK(length(have - want) <= 16 * eps<T> * length(want));
        }
        // Where no sign changed, the rotation itself comes back.
        if (negatives == 0) CHECK(rotation_distance(d->rotation, r) <= 16 * eps<T>);
    }
    // A pure mirror of z: scale (-1, 1, 1) with R the half turn about y (R diag(-1, 1, 1) = diag(1, 1, -1)).
    mat4<T> mz;
    mz(2, 2) = T(-1);
    const std::optional<trs<T>> d = try_decompose_trs(mz);
    REQUIRE(d);
    CHECK(d->scale == vec3<T>{-1, 1, 1});
    CHECK(rotation_distance(d->rotation, quat<T>{0, 1, 0, 0}) <= 4 * eps<T>);
    // to_mat4(trs) is constexpr: the default trs is the identity matrix.
    STATIC_REQUIRE(to_mat4(trs<T>{}) == mat4<T>{});
    // The identity and a pure translation.
    CHECK(exact_or_recip(try_decompose_trs(mat4<T>{})->rotation, quat<T>{}));  // fast math: recip, the column lengths
    CHECK(try_decompose_trs(mat4<T>(mat3<T>{}, vec3<T>{1, 2, 3}))->translation == vec3<T>{1, 2, 3});
}

TEMPLATE_TEST_CASE("try_decompose_trs rejects shear, projection, singular and non-finite matrices", "[decompose]",
                   HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    const mat4<T> id;
    mat4<T> m = id;
    m(0, 1) = T(0.5);  // shear
    CHECK(!try_decompose_trs(m));
    // A non-uniform parent scale on a rotated child shears: rejected.
    const mat4<T> parent = compose(vec3<T>{}, quat<T>{}, vec3<T>{1, 3, 1});
    const mat4<T> child = compose(vec3<T>{}, from_axis_angle(vec3<T>{0, 0, 1}, T(0.5)), vec3<T>{1, 1, 1});
    CHECK(!try_decompose_trs(parent * child));
    // A uniform parent scale does not: accepted, scale multiplied.
    const mat4<T> uniform_parent = compose(vec3<T>{}, from_axis_angle(vec3<T>{1, 0, 0}, T(1)), vec3<T>{2, 2, 2});
    const std::optional<trs<T>> d = try_decompose_trs(uniform_parent * child);
    REQUIRE(d);
    CHECK(std::fabs(d->scale.y - T(2)) <= 8 * eps<T>);
    // The tolerance is the largest |cos| between axes: a shear of cos 1e-3 passes with 1e-2 only.
    m = id;
    m(0, 1) = T(1e-3);
    CHECK(!try_decompose_trs(m));
    CHECK(try_decompose_trs(m, T(1e-2)));
    // Projective: any bottom row but exactly 0 0 0 1, including a homogeneous scale m33 = 2.
    for (std::size_t c = 0; c < 4; ++c) {
        m = id;
        m(3, c) = c == 3 ? T(2) : T(0.25);
        CHECK(!try_decompose_trs(m));
    }
    // Singular: a zero column; a column whose length overflows.
    m = id;
    m(0, 1) = m(1, 1) = m(2, 1) = T(0);
    CHECK(!try_decompose_trs(m));
    m = id;
    m(0, 0) = m(1, 0) = std::numeric_limits<T>::max();
    m(0, 1) = -std::numeric_limits<T>::max();
    m(1, 1) = std::numeric_limits<T>::max();
    CHECK(!try_decompose_trs(m));
    // Non-finite anywhere, translation included.
    for (T bad : {nan_v<T>, inf_v<T>}) {
        m = id;
        m(1, 3) = bad;
        CHECK(!try_decompose_trs(m));
        m = id;
        m(2, 0) = bad;
        CHECK(!try_decompose_trs(m));
    }
    // Tiny and subnormal scales are fine (exact rescaling).
    const T tiny = std::numeric_limits<T>::denorm_min() * T(64);
    const std::optional<trs<T>> dt = try_decompose_trs(compose(vec3<T>{}, quat<T>{}, vec3<T>{tiny, T(1), tiny}));
    if (daz_v<T>) {
        // Fast math (daz): the subnormal columns read as zero columns: singular.
        CHECK(!dt);
    } else {
        REQUIRE(dt);
        CHECK(dt->scale.x == tiny);
        CHECK(dt->rotation == quat<T>{});
    }
}

TEST_CASE("try_decompose_trs against GLM's decompose: agreement, and GLM's wrong answers", "[decompose][glm]") {
    rng g(302);
    // Agreement on ordinary TRS matrices with positive scale: same parts to rounding.
    for (int i = 0; i < 200; ++i) {
        const quatd r = canonical(random_unit<double>(g));
        const vec3d t = random_vec3<double>(g, 10.0), s{uniform(g, 0.5, 3.0), uniform(g, 0.5, 3.0), uniform(g, 0.5, 3.0)};
        const mat4d m = compose(t, r, s);
        const glm_parts p = glm_decompose(m);
        const std::optional<trs<double>> d = try_decompose_trs(m);
        REQUIRE(p.ok);
        REQUIRE(d);
        CHECK(rotation_distance(from_glm(p.rotation), d->rotation) <= 64 * eps<double>);
        CHECK(length(from_glm(p.scale) - d->scale) <= 64 * eps<double> * 3);
        CHECK(from_glm(p.translation) == d->translation);
    }
    // GLM 0.9.9.8's rotation is not conjugated (glm#913 reported that for an older layout; pull
    // #1012 conjugated it and #1061 reverted that): a 0.7 rad turn about (1, 2, 3) comes back as is.
    {
        const quatd r = from_axis_angle(vec3d{1, 2, 3}, 0.7);
        const glm_parts p = glm_decompose(to_mat4(r));
        CHECK(rotation_distance(from_glm(p.rotation), r) <= 64 * eps<double>);
    }
    // Wrong 1: a tiny uniform scale. GLM tests det against an absolute epsilon, so scale 1e-6
    // (det 1e-18 < DBL_EPSILON) is "singular" and GLM returns false; it is a valid TRS.
    {
        const mat4d m = compose(vec3d{1, 2, 3}, from_axis_angle(vec3d{0, 1, 0}, 0.3), vec3d{1e-6, 1e-6, 1e-6});
        CHECK(!glm_decompose(m).ok);  // GLM's wrong answer
        const std::optional<trs<double>> d = try_decompose_trs(m);
        REQUIRE(d);
        CHECK(std::fabs(d->scale.x - 1e-6) <= 4 * eps<double> * 1e-6);
        CHECK(rotation_distance(d->rotation, from_axis_angle(vec3<L>{0, 1, 0}, 0.3L)) <= 16 * eps<double>);
    }
    // Wrong 2: a scale whose column length overflows GLM's plain length(): GLM returns true with an
    // infinite scale and a non-unit "rotation"; we decompose it (our length rescales exactly).
    {
        const double big = 1e200;
        const mat4d m = compose(vec3d{}, from_axis_angle(vec3d{0, 0, 1}, 0.5), vec3d{big, big, big});
        const glm_parts p = glm_decompose(m);
        CHECK(p.ok);
        CHECK(hamilton::test::is_inf(p.scale.x));  // GLM's wrong answer
        CHECK(std::fabs(static_cast<L>(glm::length(p.rotation)) - 1) > 0.1L);
        const std::optional<trs<double>> d = try_decompose_trs(m);
        REQUIRE(d);
        CHECK(std::fabs(d->scale.x / big - 1) <= 4 * eps<double>);
        CHECK(rotation_distance(d->rotation, from_axis_angle(vec3<L>{0, 0, 1}, 0.5L)) <= 16 * eps<double>);
    }
    // Wrong 3: a sheared matrix. GLM returns true, and its T · R · S (without the skew it also
    // returns) is not the matrix; we return nullopt.
    {
        mat4d m;
        m(0, 1) = 0.5;
        const glm_parts p = glm_decompose(m);
        CHECK(p.ok);
        const mat4d back = to_mat4(trs<double>{from_glm(p.translation), from_glm(p.rotation), from_glm(p.scale)});
        CHECK(std::fabs(back(0, 1) - m(0, 1)) == 0.5);  // GLM's parts miss the shear entirely
        CHECK(!try_decompose_trs(m));
    }
    // Different, not wrong: a reflection. GLM negates all three scales (and rotates by a half turn
    // more); we negate scale.x only. Both rebuild the matrix.
    {
        const quatd r = from_axis_angle(vec3d{1, 2, 3}, 0.7);
        const mat4d m = compose(vec3d{}, r, vec3d{2, 3, -4});
        const glm_parts p = glm_decompose(m);
        REQUIRE(p.ok);
        CHECK(p.scale.x < 0);
        CHECK(p.scale.y < 0);
        CHECK(p.scale.z < 0);
        const std::optional<trs<double>> d = try_decompose_trs(m);
        REQUIRE(d);
        CHECK(d->scale.x < 0);
        CHECK(d->scale.y > 0);
        CHECK(d->scale.z > 0);
        const mat4d back = to_mat4(*d);
        for (std::size_t i = 0; i < 16; ++i) CHECK(std::fabs(back.data[i] - m.data[i]) <= 32 * eps<double>);
    }
}
