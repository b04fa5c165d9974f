// SPDX-License-Identifier: MIT
// The API seams of issue 9, each a compile-time check that failed before 0.2.0: scalar parameters
// take no part in deducing T, vector_part/real_part do not collide with std::vector under two
// using-directives, rotate_about takes (q, center, point), and every alias family is complete.
#include <hamilton/hamilton.hpp>

#include "support/support.hpp"  // is_exactly

#include <catch2/catch.hpp>

#include <type_traits>
#include <vector>

using namespace std;       // deliberately both: vector<int> below must still name std::vector
using namespace hamilton;

namespace {
// True when from_axis_angle(vec3f, S) and slerp(quatf, quatf, S) compile (0.1.0: only S = float).
template <class S, class = void>
struct takes_scalar : false_type {};
template <class S>
struct takes_scalar<S, void_t<decltype(from_axis_angle(vec3f{}, declval<S>())),
                              decltype(slerp(quatf{}, quatf{}, declval<S>()))>> : true_type {};
// True when every scalar parameter of the 0.2.0 rigid-motion functions takes S with float
// quaternions, vectors and matrices (before this change only S = float compiled).
template <class S, class = void>
struct new_functions_take_scalar : false_type {};
template <class S>
struct new_functions_take_scalar<
    S, void_t<decltype(world_angular_velocity(quatf{}, quatf{}, declval<S>())),
              decltype(local_angular_velocity(quatf{}, quatf{}, declval<S>())),
              decltype(rotate_towards(quatf{}, quatf{}, declval<S>())),
              decltype(rotation_spline_segment(quatf{}, declval<S>(), quatf{}, declval<S>(), quatf{}, declval<S>(),
                                               quatf{}, declval<S>(), declval<S>())),
              decltype(rotation_spline(declval<const quatf*>(), declval<const float*>(), size_t{}, declval<S>())),
              decltype(sclerp(dualquatf{}, dualquatf{}, declval<S>())),
              decltype(is_unit(dualquatf{}, declval<S>())),
              decltype(try_from_mat4(mat4f{}, declval<S>())),
              decltype(try_decompose_trs(mat4f{}, declval<S>()))>> : true_type {};
}  // namespace


TEST_CASE("scalar parameters of any arithmetic type are converted to T, not deduced", "[api]") {
    const quatf a{}, b = from_axis_angle(vec3f{0, 0, 1}, 1.0);  // double angle with a float axis
    const vec3f axis{0, 1, 0};
    // Equal in IEEE builds. Under g++ -ffast-math the two calls are inlined differently in this
    // file, and one gave y = 0.47942552 = sin(0.5f) (1 - 2^-24): consistent with normalize's 1/sqrt
    // as rsqrt and a Newton step leaving the unit axis an ulp short, which is_exactly's fast-math
    // expectation names.
    CHECK_THAT(from_axis_angle(axis, 1), test::is_exactly(from_axis_angle(axis, 1.0f)));
    CHECK(slerp(a, b, 0.5) == slerp(a, b, 0.5f));
    CHECK(slerp_no_flip(a, b, 1) == slerp_no_flip(a, b, 1.0f));
    CHECK(nlerp(a, b, 0.25) == nlerp(a, b, 0.25f));
    CHECK(nlerp_no_flip(a, b, 0.25L) == nlerp_no_flip(a, b, 0.25f));
    CHECK(squad(a, b, a, b, 0.5) == squad(a, b, a, b, 0.5f));
    CHECK(pow(b, 0.5) == pow(b, 0.5f));
    CHECK(same_rotation(a, a, 0));
    CHECK(integrate_world_angular_velocity(a, axis, 0.5) == integrate_world_angular_velocity(a, axis, 0.5f));
    CHECK(integrate_local_angular_velocity(a, axis, 1) == integrate_local_angular_velocity(a, axis, 1.0f));
    CHECK(axis * 2.0 == axis * 2.0f);
    CHECK(0.5 * axis == 0.5f * axis);
    CHECK(axis / 2 == axis / 2.0f);
    CHECK(mat3f{} * 2.0 == mat3f{} * 2.0f);
    quatf q = b;
    q *= 2.0;
    q /= 2;
    CHECK(q == b);
    vec3f v = axis;
    v *= 3.0;
    v /= 3;
    CHECK(v == axis);
    CHECK(quatf::real(2.0) == quatf{0, 0, 0, 2});
    // A quaternion or vector is not a scalar: these stay rejected.
    STATIC_REQUIRE(takes_scalar<double>::value && takes_scalar<int>::value && takes_scalar<long double>::value);
    STATIC_REQUIRE(!takes_scalar<quatf>::value && !takes_scalar<vec3f>::value);
}

TEST_CASE("scalar parameters of the rigid-motion functions are converted to T, not deduced", "[api]") {
    const quatf a{}, b = from_axis_angle(vec3f{0, 0, 1}, 1.0), c = from_axis_angle(vec3f{1, 0, 0}, 0.5);
    CHECK(world_angular_velocity(a, b, 1.0 / 64) == world_angular_velocity(a, b, 1.0f / 64));
    CHECK(local_angular_velocity(a, b, 2) == local_angular_velocity(a, b, 2.0f));
    CHECK(rotate_towards(a, b, 0.25) == rotate_towards(a, b, 0.25f));
    CHECK(rotation_spline_segment(a, -1, a, 0.0, b, 1.0L, c, 2u, 0.5) ==
          rotation_spline_segment(a, -1.0f, a, 0.0f, b, 1.0f, c, 2.0f, 0.5f));
    const quatf keys_f[] = {a, b, c};
    const float times_f[] = {0, 1, 3};
    CHECK(rotation_spline(keys_f, times_f, 3, 1.5) == rotation_spline(keys_f, times_f, 3, 1.5f));
    const dualquatf p = from_rotation_translation(b, vec3f{1, 2, 3}), q = from_translation(vec3f{0, 1, 0});
    CHECK_THAT(sclerp(p, q, 0.5), hamilton::test::is_exactly(sclerp(p, q, 0.5f)));  // bit for bit in IEEE builds
    CHECK(is_unit(p, 1e-5) == is_unit(p, 1e-5f));
    const mat4f m = to_mat4(p);
    CHECK(try_from_mat4(m, 1e-3)->real == try_from_mat4(m, 1e-3f)->real);
    CHECK(try_decompose_trs(m, 1e-3)->rotation == try_decompose_trs(m, 1e-3f)->rotation);
    STATIC_REQUIRE(new_functions_take_scalar<double>::value && new_functions_take_scalar<int>::value &&
                   new_functions_take_scalar<long double>::value && new_functions_take_scalar<float>::value);
    STATIC_REQUIRE(!new_functions_take_scalar<quatf>::value && !new_functions_take_scalar<vec3f>::value);
}

TEST_CASE("vector_part and real_part under using namespace std and hamilton", "[api]") {
    vector<int> numbers{1, 2, 3};  // 0.1.0's hamilton::vector(q) made this ambiguous
    const quatd q{1, 2, 3, 4};
    CHECK(numbers.size() == 3);
    CHECK(vector_part(q) == vec3d{1, 2, 3});
    CHECK(real_part(q) == 4);
}

TEST_CASE("rotate_about takes (q, center, point), as the batch form does", "[api][rotation]") {
    const quatd half_z{0, 0, 1, 0};
    const vec3d center{1, 1, 0}, point{2, 1, 5};
    CHECK(rotate_about(half_z, center, point) == vec3d{0, 1, 5});
    vec3d out{};
    rotate_about(half_z, center, &point, &out, 1);
    CHECK(out == rotate_about(half_z, center, point));
}

TEST_CASE("every alias family is complete: f, d, l", "[api]") {
    STATIC_REQUIRE(is_same_v<quatl, quat<long double>>);
    STATIC_REQUIRE(is_same_v<vec3l, vec3<long double>>);
    STATIC_REQUIRE(is_same_v<mat3l, mat3<long double>>);
    STATIC_REQUIRE(is_same_v<mat4l, mat4<long double>>);
    STATIC_REQUIRE(is_same_v<quatf, quat<float>> && is_same_v<quatd, quat<double>>);
    STATIC_REQUIRE(is_same_v<vec3f, vec3<float>> && is_same_v<vec3d, vec3<double>>);
    STATIC_REQUIRE(is_same_v<mat3f, mat3<float>> && is_same_v<mat3d, mat3<double>>);
    STATIC_REQUIRE(is_same_v<mat4f, mat4<float>> && is_same_v<mat4d, mat4<double>>);
}
