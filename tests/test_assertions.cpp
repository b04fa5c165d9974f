// SPDX-License-Identifier: MIT
// Aliasing and frame preconditions that HAMILTON_ASSERT checks (support/record_assert.hpp counts
// failures instead of aborting): each is broken once, and the check must fire and the documented
// fallback come back; the allowed cases must stay silent.
#include "support/record_assert.hpp"
#include "support/support.hpp"

#include <hamilton/batch.hpp>
#include <hamilton/frames.hpp>
#include <hamilton/interpolation.hpp>

#include <cstddef>
#include <vector>

using namespace hamilton;

using hamilton::test::assert_failures_in;

TEMPLATE_TEST_CASE("batch: overlapping arrays other than exactly in place assert", "[assert][batch]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    const quat<T> q = normalize(quat<T>{1, 2, 3, 4});
    const std::size_t n = 100;
    std::vector<T> x(n + 1, T(1)), y(n + 1, T(2)), z(n + 1, T(3)), oy(n), oz(n);
    // SoA: out_x starts one element into in_x.
    CHECK(assert_failures_in([&] { rotate(q, x.data(), y.data(), z.data(), x.data() + 1, oy.data(), oz.data(), n); }) == 1);
    CHECK(assert_failures_in([&] { transform(q, vec3<T>{}, x.data(), y.data(), z.data(), oy.data(), oy.data() + 1, oz.data(), n - 1); }) == 1);
    // Exactly in place, and the inputs permuted, are allowed.
    CHECK(assert_failures_in([&] { rotate(q, x.data(), y.data(), z.data(), x.data(), y.data(), z.data(), n); }) == 0);
    CHECK(assert_failures_in([&] { rotate(q, x.data(), y.data(), z.data(), y.data(), z.data(), x.data(), n); }) == 0);
    // AoS: out one point into in.
    std::vector<vec3<T>> p(n + 1);
    CHECK(assert_failures_in([&] { rotate(q, p.data(), p.data() + 1, n); }) == 1);
    CHECK(assert_failures_in([&] { rotate(q, p.data(), p.data(), n); }) == 0);
}

TEMPLATE_TEST_CASE("frames: convert with an invalid coordinate system asserts and returns NaN", "[assert][frames]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    const coordinate_system bad{signed_axis::pos_x, signed_axis::pos_x, signed_axis::pos_z};
    const vec3<T> v{1, 2, 3};
    vec3<T> r{};
    CHECK(assert_failures_in([&] { r = convert(v, bad, coordinate_systems::unity); }) >= 1);
    CHECK((hamilton::test::is_nan(r.x) && hamilton::test::is_nan(r.y) && hamilton::test::is_nan(r.z)));
    quat<T> qr{};
    CHECK(assert_failures_in([&] { qr = convert(quat<T>{}, coordinate_systems::unity, bad); }) >= 1);
    CHECK(hamilton::test::all_nan(qr));
    mat3<T> m{};
    CHECK(assert_failures_in([&] { m = basis_change<T>(bad, coordinate_systems::unity); }) >= 1);
    CHECK(hamilton::test::is_nan(m(0, 0)));
    CHECK(assert_failures_in([&] { r = convert(v, coordinate_systems::unity, coordinate_systems::blender); }) == 0);
}

TEMPLATE_TEST_CASE("squad_tangent with a zero cur asserts and counts it as the identity", "[assert][interpolation]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    const quat<T> one{}, zero{0, 0, 0, 0}, i{1, 0, 0, 0};
    quat<T> r{};
    CHECK(assert_failures_in([&] { r = squad_tangent(one, zero, i); }) >= 1);
    CHECK(r == squad_tangent(one, one, i));
}
