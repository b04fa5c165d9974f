// SPDX-License-Identifier: MIT
// Coordinate systems and conversions (frames.hpp, source document section 2).
#include "support/support.hpp"

#include <hamilton/frames.hpp>
#include <hamilton/interpolation.hpp>

#include <array>

using namespace hamilton;
using namespace hamilton::test;

namespace {

struct named_system {
    const char* name;
    coordinate_system system;
};
constexpr std::array<named_system, 6> presets{{{"unity", coordinate_systems::unity},
                                                {"unreal", coordinate_systems::unreal},
                                                {"blender", coordinate_systems::blender},
                                                {"gltf", coordinate_systems::gltf},
                                                {"opengl", coordinate_systems::opengl},
                                                {"directx", coordinate_systems::directx}}};

template <class T>
bool exactly(const vec3<T>& a, const vec3<T>& b) { return a == b; }

// Whether the signed permutation matrix m keeps the axes in cyclic order (its permutation is even:
// the determinant of |m| is +1), whatever its signs.
template <class T>
bool cyclic_order(const mat3<T>& m) {
    mat3<T> a;
    for (std::size_t r = 0; r < 3; ++r)
        for (std::size_t c = 0; c < 3; ++c) a(r, c) = std::fabs(m(r, c));
    return determinant(a) > T(0);
}

}  // namespace

TEST_CASE("the presets have the documented axes and handedness", "[frames]") {
    using cs = coordinate_system;
    using a = signed_axis;
    STATIC_REQUIRE(coordinate_systems::unity == cs{a::pos_x, a::pos_y, a::pos_z});
    STATIC_REQUIRE(coordinate_systems::unreal == cs{a::pos_y, a::pos_z, a::pos_x});
    STATIC_REQUIRE(coordinate_systems::blender == cs{a::neg_x, a::pos_z, a::neg_y});
    STATIC_REQUIRE(coordinate_systems::gltf == cs{a::neg_x, a::pos_y, a::pos_z});
    STATIC_REQUIRE(coordinate_systems::opengl == cs{a::pos_x, a::pos_y, a::neg_z});
    STATIC_REQUIRE(coordinate_systems::directx == cs{a::pos_x, a::pos_y, a::pos_z});
    // Section 2: Unity is left-handed, Blender right-handed; Unreal and DirectX left, glTF and OpenGL right.
    STATIC_REQUIRE(handedness_of(coordinate_systems::unity) == handedness::left);
    STATIC_REQUIRE(handedness_of(coordinate_systems::unreal) == handedness::left);
    STATIC_REQUIRE(handedness_of(coordinate_systems::directx) == handedness::left);
    STATIC_REQUIRE(handedness_of(coordinate_systems::blender) == handedness::right);
    STATIC_REQUIRE(handedness_of(coordinate_systems::gltf) == handedness::right);
    STATIC_REQUIRE(handedness_of(coordinate_systems::opengl) == handedness::right);
    for (const auto& p : presets) {
        INFO(p.name);
        CHECK(is_valid(p.system));
    }
    STATIC_REQUIRE(!is_valid(cs{a::pos_x, a::neg_x, a::pos_z}));
    STATIC_REQUIRE(orientation_sign(cs{a::pos_x, a::pos_x, a::pos_y}) == 0);
}

TEST_CASE("every conversion is constexpr", "[frames][constexpr]") {
    namespace cs = coordinate_systems;
    STATIC_REQUIRE(convert(vec3d{1, 2, 3}, cs::gltf, cs::blender) == vec3d{1, -3, 2});
    STATIC_REQUIRE(convert(quatd{1, 2, 3, 4}, cs::gltf, cs::unity) == quatd{1, -2, -3, 4});
    STATIC_REQUIRE(convert_axial(vec3d{1, 2, 3}, cs::gltf, cs::unity) == vec3d{1, -2, -3});
    STATIC_REQUIRE(convert(mat3d{}, cs::unreal, cs::blender) == mat3d{});
    STATIC_REQUIRE(convert(mat4d(mat3d{}, vec3d{1, 2, 3}), cs::unity, cs::unreal).translation() == vec3d{3, 1, 2});
    STATIC_REQUIRE(to_vector<float>(signed_axis::neg_y) == vec3f{0, -1, 0});
}

TEST_CASE("section 2's pictures: Blender's Right view and Unity's screen", "[frames]") {
    // Unity: y up, x right, z into the screen; left-handed (the left-hand fist of section 2).
    STATIC_REQUIRE(to_vector<double>(coordinate_systems::unity.forward) == vec3d{0, 0, 1});
    // Blender as the document draws it (x toward the viewer, y right, z up) is the Right view: a
    // viewer looking along -X. That viewer's right is +Y: right = forward × up in a right-handed system.
    constexpr vec3d view_forward{-1, 0, 0}, view_up{0, 0, 1};
    STATIC_REQUIRE(cross(view_forward, view_up) == vec3d{0, 1, 0});
    // Blender's Front view looks along +Y (right +X, up +Z): it sees the -Y side, the model's front.
    STATIC_REQUIRE(cross(vec3d{0, 1, 0}, vec3d{0, 0, 1}) == vec3d{1, 0, 0});
    STATIC_REQUIRE(to_vector<double>(coordinate_systems::blender.forward) == vec3d{0, -1, 0});
}

TEST_CASE("basis_change maps right, up and forward onto right, up and forward", "[frames]") {
    for (const auto& a : presets)
        for (const auto& b : presets) {
            INFO(a.name << " -> " << b.name);
            const mat3d m = basis_change<double>(a.system, b.system);
            CHECK(m * to_vector<double>(a.system.right) == to_vector<double>(b.system.right));
            CHECK(m * to_vector<double>(a.system.up) == to_vector<double>(b.system.up));
            CHECK(m * to_vector<double>(a.system.forward) == to_vector<double>(b.system.forward));
            CHECK(determinant(m) == orientation_sign(a.system) * orientation_sign(b.system));
            CHECK(transpose(m) * m == mat3d{});
            CHECK(convert(to_vector<double>(a.system.up), a.system, b.system) == to_vector<double>(b.system.up));
        }
    STATIC_REQUIRE(basis_change<double>(coordinate_systems::unity, coordinate_systems::directx) == mat3d{});
}

TEMPLATE_TEST_CASE("converted rotations move converted points exactly as the originals, for every pair",
                   "[frames]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(20261212);
    for (int n = 0; n < 200; ++n) {
        const quat<T> q = random_unit<T>(g);
        const vec3<T> p = random_vec3<T>(g, T(10));
        for (const auto& a : presets)
            for (const auto& b : presets) {
                INFO(a.name << " -> " << b.name);
                const quat<T> qb = convert(q, a.system, b.system);
                const vec3<T> pb = convert(p, a.system, b.system);
                // Exact: the conversion only moves and negates components, and rotate's formula is
                // built from two-term cross products, which commute exactly with that. With FMA
                // (rotate() fuses one product of each cross product in a fixed order) only while the
                // axes keep their cyclic order: a swap of two axes (Unity <-> Blender) turns
                // fma(a, b, -(c d)) into fma(c, d, -(a b)), a different rounding of the same value.
                const bool cyclic = cyclic_order(basis_change<T>(a.system, b.system));
                if (HAMILTON_TEST_FAST_MATH || !HAMILTON_TEST_ROTATE_EXACT || (HAMILTON_TEST_FMA && !cyclic)) {
                    // Equal to a few roundings of |p|.
                    CHECK(error_ulps_of(quat<T>(rotate(qb, pb), T(0)),
                                        quat<long double>(ref(convert(rotate(q, p), a.system, b.system)), 0),
                                        length(ref(p))) <= ulps::arithmetic);
                } else {
                    CHECK(exactly(rotate(qb, pb), convert(rotate(q, p), a.system, b.system)));
                }
                CHECK(qb.w == q.w);
                // The quaternion's matrix is M R Mᵀ (to rounding: to_mat3 scales by 2 / |q|², a sum
                // whose order the permutation changes).
                const mat3<T> rb = to_mat3(qb), rc = convert(to_mat3(q), a.system, b.system);
                for (std::size_t c = 0; c < 3; ++c)
                    CHECK(error_ulps(rb.column(c), ref(rc.column(c))) <= ulps::arithmetic);
                // The matrix product with the basis-change matrix agrees (three-term sums: rounding).
                const mat3<T> m = basis_change<T>(a.system, b.system);
                CHECK(error_ulps(m * p, ref(pb)) == 0);
                CHECK(error_ulps(m * (to_mat3(q) * p), ref(to_mat3(qb) * pb)) <= ulps::arithmetic * 10);
            }
    }
}

TEMPLATE_TEST_CASE("round trips are exact and conversions compose", "[frames]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(7);
    for (int n = 0; n < 50; ++n) {
        const quat<T> q = random_unit<T>(g);
        const vec3<T> p = random_vec3<T>(g, T(100));
        const vec3<T> omega = random_vec3<T>(g, T(3));
        for (const auto& a : presets)
            for (const auto& b : presets) {
                INFO(a.name << " -> " << b.name);
                CHECK(convert(convert(q, a.system, b.system), b.system, a.system) == q);
                CHECK(convert(convert(p, a.system, b.system), b.system, a.system) == p);
                CHECK(convert_axial(convert_axial(omega, a.system, b.system), b.system, a.system) == omega);
                for (const auto& c : presets) {
                    INFO(" -> " << c.name);
                    CHECK(convert(convert(q, a.system, b.system), b.system, c.system) == convert(q, a.system, c.system));
                    CHECK(convert(convert(p, a.system, b.system), b.system, c.system) == convert(p, a.system, c.system));
                    CHECK(basis_change<T>(b.system, c.system) * basis_change<T>(a.system, b.system) ==
                          basis_change<T>(a.system, c.system));
                }
            }
    }
}

TEMPLATE_TEST_CASE("an angular velocity converts as an axial vector", "[frames]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(11);
    for (int n = 0; n < 50; ++n) {
        const quat<T> q = random_unit<T>(g);
        const vec3<T> omega = random_vec3<T>(g, T(5));
        const T dt = T(0.125);
        for (const auto& a : presets)
            for (const auto& b : presets) {
                INFO(a.name << " -> " << b.name);
                const quat<T> moved = integrate_world_angular_velocity(q, omega, dt);
                const quat<T> moved_b = integrate_world_angular_velocity(
                    convert(q, a.system, b.system), convert_axial(omega, a.system, b.system), dt);
                CHECK(error_ulps(moved_b, ref(convert(moved, a.system, b.system))) <= ulps::transcendental);
                // A polar conversion of ω is wrong exactly when the handedness changes.
                if (handedness_of(a.system) != handedness_of(b.system))
                    CHECK(convert_axial(omega, a.system, b.system) == -convert(omega, a.system, b.system));
                else
                    CHECK(convert_axial(omega, a.system, b.system) == convert(omega, a.system, b.system));
            }
    }
}

TEMPLATE_TEST_CASE("affine transforms convert so that they move converted points", "[frames]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(13);
    for (int n = 0; n < 50; ++n) {
        const mat4<T> m = to_mat4(random_unit<T>(g), random_vec3<T>(g, T(10)));
        const vec3<T> p = random_vec3<T>(g, T(10));
        for (const auto& a : presets)
            for (const auto& b : presets) {
                INFO(a.name << " -> " << b.name);
                const mat4<T> mb = convert(m, a.system, b.system);
                CHECK(error_ulps(transform_point(mb, convert(p, a.system, b.system)),
                                 ref(convert(transform_point(m, p), a.system, b.system))) <= ulps::arithmetic * 10);
                CHECK(convert(mb, b.system, a.system) == m);
            }
    }
}

TEST_CASE("conversions match the tools' own importers", "[frames]") {
    const vec3d p{1.5, -2.25, 3.75};
    const quatd q = normalize(quatd{0.1, -0.7, 0.3, 0.6});
    namespace cs = coordinate_systems;
    // Blender's glTF importer (glTF-Blender-IO): "glTF Y-Up space --> Blender Z-up space,
    // X,Y,Z --> X,-Z,Y" for locations, and the quaternion (w, x, -z, y).
    CHECK(convert(p, cs::gltf, cs::blender) == vec3d{p.x, -p.z, p.y});
    CHECK(convert(q, cs::gltf, cs::blender) == quatd{q.x, -q.z, q.y, q.w});
    // UnityGLTF and glTFast: positions scaled by (-1, 1, 1), rotations (x, -y, -z, w).
    CHECK(convert(p, cs::gltf, cs::unity) == vec3d{-p.x, p.y, p.z});
    CHECK(convert(q, cs::gltf, cs::unity) == quatd{q.x, -q.y, -q.z, q.w});
    // Bevy's convert_coordinates (glTF +Z forward, -X right -> Bevy's -Z forward, +X right, i.e.
    // the opengl preset): a half turn about Y, Vec3(-x, y, -z) and quaternion [-x, y, -z, w].
    CHECK(convert(p, cs::gltf, cs::opengl) == vec3d{-p.x, p.y, -p.z});
    CHECK(convert(q, cs::gltf, cs::opengl) == quatd{-q.x, q.y, -q.z, q.w});
    // Unity -> Unreal: Unity's x (right) is Unreal's y, y (up) is z, z (forward) is x.
    CHECK(convert(p, cs::unity, cs::unreal) == vec3d{p.z, p.x, p.y});
}

TEST_CASE("a turn keeps its look across a handedness change", "[frames]") {
    // Which side a positive yaw about up turns forward to (±right) depends on the handedness; a
    // converted rotation must keep the physical motion, so forward turns to the same side in both.
    for (const auto& a : presets)
        for (const auto& b : presets) {
            INFO(a.name << " -> " << b.name);
            const quatd yaw = from_axis_angle(to_vector<double>(a.system.up), hamilton::pi<double> / 2);
            const vec3d f = rotate(yaw, to_vector<double>(a.system.forward));
            // Where forward went, in a's semantic terms (±right), is where it goes in b's.
            const double side_a = dot(f, to_vector<double>(a.system.right));
            const vec3d fb = rotate(convert(yaw, a.system, b.system), to_vector<double>(b.system.forward));
            const double side_b = dot(fb, to_vector<double>(b.system.right));
            CHECK(side_a == side_b);
            CHECK(std::abs(side_a) > 0.99);
        }
    // Unity (left-handed): a positive angle about +Y turns forward (+Z) toward right (+X), clockwise
    // seen from above; in OpenGL (right-handed) the same-looking rotation has the opposite sign.
    const vec3d turned = rotate(from_axis_angle(vec3d{0, 1, 0}, hamilton::pi<double> / 2), vec3d{0, 0, 1});
    CHECK(turned.x > 0.99);
}
