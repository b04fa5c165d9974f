// SPDX-License-Identifier: MIT
// Preconditions that HAMILTON_ASSERT checks: this TU redefines the macro (before the first hamilton
// include, as a project would) to count failures instead of aborting, then breaks each precondition
// once and checks that the assertion fired and that the documented fallback value came back.
#include <cstddef>

namespace {
int assertion_failures = 0;
}
#define HAMILTON_ASSERT(condition) ((condition) ? void(0) : void(++assertion_failures))

#include "support/support.hpp"

#include <hamilton/batch.hpp>
#include <hamilton/frames.hpp>

#include <vector>

using namespace hamilton;

namespace {
// How many assertions the call fired.
template <class F>
int failures_of(F&& f) {
    const int before = assertion_failures;
    f();
    return assertion_failures - before;
}
}  // namespace

TEMPLATE_TEST_CASE("batch: overlapping arrays other than exactly in place assert", "[assert][batch]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    const quat<T> q = normalize(quat<T>{1, 2, 3, 4});
    const std::size_t n = 100;
    std::vector<T> x(n + 1, T(1)), y(n + 1, T(2)), z(n + 1, T(3)), oy(n), oz(n);
    // SoA: out_x starts one element into in_x.
    CHECK(failures_of([&] { rotate(q, x.data(), y.data(), z.data(), x.data() + 1, oy.data(), oz.data(), n); }) == 1);
    CHECK(failures_of([&] { transform(q, vec3<T>{}, x.data(), y.data(), z.data(), oy.data(), oy.data() + 1, oz.data(), n - 1); }) == 1);
    // Exactly in place, and the inputs permuted, are allowed.
    CHECK(failures_of([&] { rotate(q, x.data(), y.data(), z.data(), x.data(), y.data(), z.data(), n); }) == 0);
    CHECK(failures_of([&] { rotate(q, x.data(), y.data(), z.data(), y.data(), z.data(), x.data(), n); }) == 0);
    // AoS: out one point into in.
    std::vector<vec3<T>> p(n + 1);
    CHECK(failures_of([&] { rotate(q, p.data(), p.data() + 1, n); }) == 1);
    CHECK(failures_of([&] { rotate(q, p.data(), p.data(), n); }) == 0);
}

TEMPLATE_TEST_CASE("frames: convert with an invalid coordinate system asserts and returns NaN", "[assert][frames]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    const coordinate_system bad{signed_axis::pos_x, signed_axis::pos_x, signed_axis::pos_z};
    const vec3<T> v{1, 2, 3};
    vec3<T> r{};
    CHECK(failures_of([&] { r = convert(v, bad, coordinate_systems::unity); }) >= 1);
    CHECK((hamilton::test::is_nan(r.x) && hamilton::test::is_nan(r.y) && hamilton::test::is_nan(r.z)));
    quat<T> qr{};
    CHECK(failures_of([&] { qr = convert(quat<T>{}, coordinate_systems::unity, bad); }) >= 1);
    CHECK(hamilton::test::all_nan(qr));
    mat3<T> m{};
    CHECK(failures_of([&] { m = basis_change<T>(bad, coordinate_systems::unity); }) >= 1);
    CHECK(hamilton::test::is_nan(m(0, 0)));
    CHECK(failures_of([&] { r = convert(v, coordinate_systems::unity, coordinate_systems::blender); }) == 0);
}
