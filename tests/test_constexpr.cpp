// SPDX-License-Identifier: MIT
// Everything marked constexpr is evaluated at compile time here (STATIC_REQUIRE fails the build).
#include "support/support.hpp"

using namespace hamilton;
using namespace hamilton::literals;

TEST_CASE("the quaternion axiom i^2 = j^2 = k^2 = ijk = -1 holds at compile time", "[constexpr][quat]") {
    STATIC_REQUIRE(1_i * 1_i == quatd::real(-1));
    STATIC_REQUIRE(1_j * 1_j == quatd::real(-1));
    STATIC_REQUIRE(1_k * 1_k == quatd::real(-1));
    STATIC_REQUIRE(1_i * 1_j * 1_k == quatd::real(-1));
}

TEST_CASE("the six products of section 8 hold at compile time", "[constexpr][quat]") {
    STATIC_REQUIRE(1_i * 1_j == 1_k);
    STATIC_REQUIRE(1_j * 1_i == -1_k);
    STATIC_REQUIRE(1_j * 1_k == 1_i);
    STATIC_REQUIRE(1_k * 1_j == -1_i);
    STATIC_REQUIRE(1_k * 1_i == 1_j);
    STATIC_REQUIRE(1_i * 1_k == -1_j);
}

TEST_CASE("section 8's worked product and the inverse formula are constexpr", "[constexpr][quat]") {
    STATIC_REQUIRE((1 - 1_i + 2_j) * (1_j - 1_k) == -2 - 2_i - 2_k);
    STATIC_REQUIRE(conjugate(1 + 2_i - 3_j + 4_k) == 1 - 2_i + 3_j - 4_k);
    STATIC_REQUIRE(length_squared(1 + 2_i - 3_j + 4_k) == 30);
    STATIC_REQUIRE(inverse(2 + 0_i) == quatd::real(0.5));
    STATIC_REQUIRE(inverse(2_j) == -0.5 * 1_j);
    // Division by a = 1 + i from either side: a^-1 j = (j - k)/2, but j a^-1 = (j + k)/2.
    STATIC_REQUIRE(left_divide(1 + 1_i, 1_j) == 0.5 * (1_j - 1_k));
    STATIC_REQUIRE(right_divide(1_j, 1 + 1_i) == 0.5 * (1_j + 1_k));
    STATIC_REQUIRE(1_j / (1 + 1_i) == right_divide(1_j, 1 + 1_i));
}

TEST_CASE("rotate, rotate_sandwich, rotate_about, to_mat3, to_mat4, try_inverse are constexpr",
          "[constexpr][rotation]") {
    // A quarter turn about z, exactly representable: (0, 0, s, s) with s² = 1/2 is not exact, so use
    // the half turn k (exact) and the non-unit 1 + k (a quarter turn, |q|² = 2) for the any-q forms.
    constexpr quatd half_z{0, 0, 1, 0};
    constexpr quatd quarter_z{0, 0, 1, 1};
    STATIC_REQUIRE(rotate(half_z, vec3d{1, 2, 3}) == vec3d{-1, -2, 3});
    STATIC_REQUIRE(rotate_sandwich(quarter_z, vec3d{1, 0, 0}) == vec3d{0, 1, 0});
    STATIC_REQUIRE(rotate_about(half_z, vec3d{1, 1, 0}, vec3d{2, 1, 5}) == vec3d{0, 1, 5});
    STATIC_REQUIRE(to_mat3(quarter_z) * vec3d{1, 0, 0} == vec3d{0, 1, 0});
    STATIC_REQUIRE(transform_point(to_mat4(half_z, vec3d{0, 0, 1}), vec3d{1, 0, 0}) == vec3d{-1, 0, 1});
    STATIC_REQUIRE(*try_inverse(2 + 0_i) == quatd::real(0.5));
    STATIC_REQUIRE(!try_inverse(quatd{0, 0, 0, 0}).has_value());
    STATIC_REQUIRE(real_part(quarter_z) == 1);
    STATIC_REQUIRE(vector_part(quarter_z) == vec3d{0, 0, 1});
}

TEST_CASE("pi, radians and degrees are constexpr", "[constexpr][constants]") {
    STATIC_REQUIRE(pi<float> == 3.14159265f);
    STATIC_REQUIRE(radians(180.0) == pi<double>);
    STATIC_REQUIRE(radians(90.0f) == pi<float> / 2);
    STATIC_REQUIRE(degrees(pi<double>) == 180.0);
    STATIC_REQUIRE(radians(180) == pi<double>);  // an integer argument gives double
    STATIC_REQUIRE(detail::pi<long double> == pi<long double>);
}

TEST_CASE("from_wxyz is constexpr and puts w first", "[constexpr][quat]") {
    STATIC_REQUIRE(from_wxyz(1.0, 0, 0, 0) == quatd{});
    STATIC_REQUIRE(from_wxyz(4.0, 1, 2, 3) == 4 + 1_i + 2_j + 3_k);
    STATIC_REQUIRE(from_wxyz(1.0f, 2, 3, 4) == quatf{2, 3, 4, 1});
}
