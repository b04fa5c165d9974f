// SPDX-License-Identifier: MIT
// Every parameter named unit_* is checked by HAMILTON_ASSERT: the check fires for a non-unit input
// and stays silent for unit ones (normalize() results, products of several unit quaternions, a quatf
// widened to long double). HAMILTON_ASSERT records here instead of aborting.
#include "support/record_assert.hpp"
#include "support/support.hpp"

#include <hamilton/batch.hpp>
#include <hamilton/dualquat.hpp>
#include <hamilton/interpolation.hpp>

#include <cmath>
#include <vector>

using namespace hamilton;
using namespace hamilton::test;

namespace {

// Calls f(q) with each of the unit inputs and with each of the non-unit ones; the check must stay
// silent for all unit ones and fire for every non-unit one.
template <class T, class F>
void check_unit_precondition(rng& g, F f) {
    const quat<T> a = random_unit<T>(g), b = random_unit<T>(g), c = random_unit<T>(g);
    const quat<T> units[] = {a, quat<T>{}, -b, normalize(a * T(7)), a * b * c * a * b * c,
                             quat<T>(quatf(c))};
    for (const quat<T>& q : units) CHECK(assert_failures_in([&] { f(q); }) == 0);
    const quat<T> non_units[] = {a * T(1.01), a * T(0.99), quat<T>{0, 0, 0, 0}, quat<T>{1, 1, 0, 0},
                                 quat<T>{0, 0, 0, std::numeric_limits<T>::infinity()}};
    for (const quat<T>& q : non_units) CHECK(assert_failures_in([&] { f(q); }) >= 1);
}

}  // namespace

TEMPLATE_TEST_CASE("every unit_* parameter is HAMILTON_ASSERT-checked", "[preconditions]",
                   HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    using Q = quat<T>;
    using V = vec3<T>;
    rng g(909);
    const Q u = random_unit<T>(g), w = random_unit<T>(g);
    const V v{1, 2, 3}, c{-1, 0, 2};
    std::vector<V> in(9, v), out(9);
    std::vector<T> x(9, T(1)), y(9, T(2)), z(9, T(3)), ox(9), oy(9), oz(9);
    // The NaN quaternion passes: it gives the documented NaN out.
    CHECK(assert_failures_in([&] { (void)rotate(Q{detail::quiet_nan<T>(), 0, 0, 1}, v); }) == 0);
    SECTION("rotation.hpp") {
        check_unit_precondition<T>(g, [&](const Q& q) { (void)rotate(q, v); });
        check_unit_precondition<T>(g, [&](const Q& q) { (void)rotate_about(q, c, v); });
        check_unit_precondition<T>(g, [&](const Q& q) { (void)angle_between(q, u); });
        check_unit_precondition<T>(g, [&](const Q& q) { (void)angle_between(u, q); });
        check_unit_precondition<T>(g, [&](const Q& q) { (void)same_rotation(q, u, 0.1); });
        check_unit_precondition<T>(g, [&](const Q& q) { (void)same_rotation(u, q, 0.1); });
    }
    SECTION("interpolation.hpp") {
        check_unit_precondition<T>(g, [&](const Q& q) { (void)slerp(q, u, 0.25); });
        check_unit_precondition<T>(g, [&](const Q& q) { (void)slerp(u, q, 0.75); });
        check_unit_precondition<T>(g, [&](const Q& q) { (void)slerp_no_flip(q, u, 0.25); });
        check_unit_precondition<T>(g, [&](const Q& q) { (void)slerp_no_flip(u, q, 0.75); });
        check_unit_precondition<T>(g, [&](const Q& q) { (void)nlerp(q, u, 0.25); });
        check_unit_precondition<T>(g, [&](const Q& q) { (void)nlerp(u, q, 0.25); });
        check_unit_precondition<T>(g, [&](const Q& q) { (void)nlerp_no_flip(q, u, 0.25); });
        check_unit_precondition<T>(g, [&](const Q& q) { (void)nlerp_no_flip(u, q, 0.25); });
        check_unit_precondition<T>(g, [&](const Q& q) { (void)squad_tangent(q, u, w); });
        check_unit_precondition<T>(g, [&](const Q& q) { (void)squad_tangent(u, q, w); });
        check_unit_precondition<T>(g, [&](const Q& q) { (void)squad_tangent(u, w, q); });
        check_unit_precondition<T>(g, [&](const Q& q) { (void)squad(q, u, w, u, 0.5); });
        check_unit_precondition<T>(g, [&](const Q& q) { (void)squad(u, q, w, u, 0.5); });
        check_unit_precondition<T>(g, [&](const Q& q) { (void)squad(u, w, q, u, 0.5); });
        check_unit_precondition<T>(g, [&](const Q& q) { (void)squad(u, w, u, q, 0.5); });
        check_unit_precondition<T>(g, [&](const Q& q) { (void)integrate_world_angular_velocity(q, v, 0.1); });
        check_unit_precondition<T>(g, [&](const Q& q) { (void)integrate_local_angular_velocity(q, v, 0.1); });
        check_unit_precondition<T>(g, [&](const Q& q) { (void)world_angular_velocity(q, u, 0.1); });
        check_unit_precondition<T>(g, [&](const Q& q) { (void)world_angular_velocity(u, q, 0.1); });
        check_unit_precondition<T>(g, [&](const Q& q) { (void)local_angular_velocity(q, u, 0.1); });
        check_unit_precondition<T>(g, [&](const Q& q) { (void)local_angular_velocity(u, q, 0.1); });
        check_unit_precondition<T>(g, [&](const Q& q) { (void)rotate_towards(q, u, 0.1); });
        check_unit_precondition<T>(g, [&](const Q& q) { (void)rotate_towards(u, q, 0.1); });
        // Checked whatever t is: also at t <= t0 and t >= t1, where the result is a key as given.
        for (const double t : {-1.0, 0.5, 2.0}) {
            check_unit_precondition<T>(g, [&](const Q& q) {
                (void)rotation_spline_segment(q, -1, u, 0, w, 1, u, 2, t);
            });
            check_unit_precondition<T>(g, [&](const Q& q) {
                (void)rotation_spline_segment(u, -1, q, 0, w, 1, u, 2, t);
            });
            check_unit_precondition<T>(g, [&](const Q& q) {
                (void)rotation_spline_segment(u, -1, w, 0, q, 1, u, 2, t);
            });
            check_unit_precondition<T>(g, [&](const Q& q) {
                (void)rotation_spline_segment(u, -1, w, 0, u, 1, q, 2, t);
            });
            check_unit_precondition<T>(g, [&](const Q& q) {
                const Q keys[] = {u, w, u, q, w};  // one bad key among good ones, away from t's segment
                const T times[] = {0, 1, 2, 3, 4};
                (void)rotation_spline(keys, times, 5, t);
            });
        }
    }
    SECTION("dualquat.hpp") {
        const dualquat<T> rigid = from_rotation_translation(w, c);
        // A dual quaternion is checked by its real part; the dual part is free.
        check_unit_precondition<T>(g, [&](const Q& q) { (void)transform_point(dualquat<T>{q, rigid.dual}, v); });
        check_unit_precondition<T>(g, [&](const Q& q) { (void)transform_vector(dualquat<T>{q, rigid.dual}, v); });
        check_unit_precondition<T>(g, [&](const Q& q) { (void)to_screw(dualquat<T>{q, rigid.dual}); });
    }
    SECTION("batch.hpp") {
        check_unit_precondition<T>(g, [&](const Q& q) { rotate(q, in.data(), out.data(), in.size()); });
        check_unit_precondition<T>(g, [&](const Q& q) {
            rotate(q, x.data(), y.data(), z.data(), ox.data(), oy.data(), oz.data(), x.size());
        });
        check_unit_precondition<T>(g, [&](const Q& q) { transform(q, c, in.data(), out.data(), in.size()); });
        check_unit_precondition<T>(g, [&](const Q& q) {
            transform(q, c, x.data(), y.data(), z.data(), ox.data(), oy.data(), oz.data(), x.size());
        });
        check_unit_precondition<T>(g, [&](const Q& q) { rotate_about(q, c, in.data(), out.data(), in.size()); });
        check_unit_precondition<T>(g, [&](const Q& q) {
            rotate_about(q, c, x.data(), y.data(), z.data(), ox.data(), oy.data(), oz.data(), x.size());
        });
        check_unit_precondition<T>(g, [&](const Q& q) {
            std::vector<Q> qs(in.size(), u);
            qs[4] = q;  // one bad quaternion among good ones
            rotate(qs.data(), in.data(), out.data(), in.size());
        });
    }
}

TEMPLATE_TEST_CASE("with assertions off, batch rotate of a non-unit q rotates by q / |q|, zero q gives NaN",
                   "[preconditions][batch]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(505);
    const quat<T> u = random_unit<T>(g);
    const quat<T> big = u * T(3);  // to_mat3 divides by |q|²: the rotation of u, with no scaling
    std::vector<vec3<T>> in(20), out(20);
    for (auto& p : in) p = random_vec3<T>(g);
    CHECK(assert_failures_in([&] { rotate(big, in.data(), out.data(), in.size()); }) == 1);
    for (std::size_t i = 0; i < in.size(); ++i)
        CHECK(error_ulps(out[i], rotate_sandwich(ref(u), ref(in[i]))) <= ulps::arithmetic);
    CHECK(assert_failures_in([&] { rotate(quat<T>{0, 0, 0, 0}, in.data(), out.data(), in.size()); }) == 1);
    bool all_nan = true;
    for (const auto& p : out) all_nan = all_nan && hamilton::test::is_nan(p.x) && hamilton::test::is_nan(p.y) && hamilton::test::is_nan(p.z);
    CHECK(all_nan);
}

TEMPLATE_TEST_CASE("with assertions off, rotate with a non-unit q is v + |q|^2 (R v - v), not a rotation",
                   "[preconditions][rotation]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(131);
    for (int n = 0; n < 500; ++n) {
        const general_rotation_case<T> c = random_general_rotation<T>(g);
        const long double n2 = length_squared(ref(c.q));
        vec3<long double> fast;
        assert_failures_in([&] { fast = rotate(ref(c.q), ref(c.v)); });
        CHECK(error_ulps(fast, ref(c.v) + (c.want - ref(c.v)) * n2) <= ulps::division);
    }
}
