// SPDX-License-Identifier: MIT
// A rotation authored in Unity (Inspector Euler degrees, left-handed, Y up) carried to Unreal, Blender
// and glTF: what each tool's own panel shows, and a check that a point moves to the same place in
// every system. Exits non-zero if a converted rotation moves a converted point anywhere else, or a
// panel's numbers do not rebuild the tool's quaternion.
#include <hamilton/hamilton.hpp>
#include <hamilton/io.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

using namespace hamilton;
namespace cs = hamilton::coordinate_systems;

namespace {

constexpr double deg = radians(1.0);
constexpr double eps = std::numeric_limits<double>::epsilon();

double distance(const vec3d& a, const vec3d& b) { return length(a - b); }

/// q in the document's notation, to float's 9 digits; adding +0 turns a -0 coordinate into 0.
std::string text(const quatd& q) { return to_string(quatf(q) + quatf{0, 0, 0, 0}); }

/// The largest difference between two quaternions as rotations (q and -q are one rotation).
double rotation_difference(const quatd& a, const quatd& b) {
    return std::fmin(length(a - b), length(a + b));
}

}  // namespace

int main() {
    int failures = 0;
    const vec3d unity_euler{30, 45, 10};  // Inspector Rotation X, Y, Z in degrees
    const quatd unity = from_unity_euler_deg(unity_euler);
    const quatd unreal = convert(unity, cs::unity, cs::unreal);
    const quatd blender = convert(unity, cs::unity, cs::blender);
    const quatd gltf = convert(unity, cs::unity, cs::gltf);

    std::printf("Authored in Unity: Inspector Rotation X %g, Y %g, Z %g (Quaternion.Euler)\n", unity_euler.x,
                unity_euler.y, unity_euler.z);
    std::printf("  Unity   (left-handed, Y up, Z forward)    q = %s\n", text(unity).c_str());
    std::printf("  Unreal  (left-handed, Z up, X forward)    q = %s\n", text(unreal).c_str());
    std::printf("  Blender (right-handed, Z up, -Y forward)  q = %s\n", text(blender).c_str());
    std::printf("  glTF    (right-handed, Y up, Z forward)   q = %s\n", text(gltf).c_str());

    const vec3d back_in_unity = to_unity_euler_deg(unity);
    const unreal_rotator<double> rotator = to_unreal_rotator(unreal);
    const vec3d blender_xyz = to_blender_euler(blender);
    std::printf("What each tool shows:\n");
    std::printf("  Unity   Inspector  Rotation  X %.4f  Y %.4f  Z %.4f\n", back_in_unity.x, back_in_unity.y,
                back_in_unity.z);
    std::printf("  Unreal  Details    Rotation  X (roll) %.4f  Y (pitch) %.4f  Z (yaw) %.4f\n", rotator.roll,
                rotator.pitch, rotator.yaw);
    std::printf("  Blender N panel    XYZ Euler X %.4f  Y %.4f  Z %.4f\n"
                "                     or Quaternion W %.4f  X %.4f  Y %.4f  Z %.4f\n",
                blender_xyz.x / deg, blender_xyz.y / deg, blender_xyz.z / deg, blender.w, blender.x, blender.y,
                blender.z);
    std::printf("  glTF    node \"rotation\": [%.4f, %.4f, %.4f, %.4f]   (x, y, z, w)\n", gltf.x, gltf.y, gltf.z,
                gltf.w);
    // Each panel's numbers rebuild the tool's quaternion.
    const double rebuild = std::fmax(
        std::fmax(rotation_difference(from_unity_euler_deg(back_in_unity), unity),
                  rotation_difference(from_unreal_rotator(rotator), unreal)),
        rotation_difference(from_blender_euler(blender_xyz), blender));
    if (rebuild > 16 * eps) ++failures;

    // A point of the model, in Unity metres, and where the rotation takes it, in every system.
    const vec3d p{1, 2, 3}, moved = rotate(unity, p);
    std::printf("The point (1, 2, 3) m of the model, rotated, in each system's own coordinates:\n");
    std::printf("  Unity   (%.4f, %.4f, %.4f) m\n", moved.x, moved.y, moved.z);
    double worst = 0;
    const coordinate_system systems[3] = {cs::unreal, cs::blender, cs::gltf};
    const char* const names[3] = {"Unreal ", "Blender", "glTF   "};
    for (int s = 0; s < 3; ++s) {
        const quatd q = convert(unity, cs::unity, systems[s]);
        const vec3d there = rotate(q, convert(p, cs::unity, systems[s]));
        worst = std::fmax(worst, distance(convert(there, systems[s], cs::unity), moved));
        const double unit = s == 0 ? 100 : 1;  // Unreal's unit is the centimetre
        std::printf("  %s (%.4f, %.4f, %.4f) %s\n", names[s], there.x * unit, there.y * unit, there.z * unit,
                    s == 0 ? "cm" : "m");
    }
    std::printf("Converted back to Unity, every system put the point within %g eps of Unity's answer\n"
                "(convert only moves and negates components, so the arithmetic is the same).\n",
                worst / eps);
    if (worst > 8 * eps * length(p)) ++failures;

    // A pure turn to the right (Unity Y = 90) in each tool's terms: the handedness shows in the sign.
    const quatd right_turn = from_unity_euler_deg(vec3d{0, 90, 0});
    const unreal_rotator<double> r90 = to_unreal_rotator(convert(right_turn, cs::unity, cs::unreal));
    const vec3d b90 = to_blender_euler(convert(right_turn, cs::unity, cs::blender));
    const quatd g90 = convert(right_turn, cs::unity, cs::gltf);
    std::printf("Turning right by 90 (Unity Y 90): Unreal yaw %.4g, Blender Z %.4g, glTF %s\n"
                "(the left-handed tools call it +90; in the right-handed ones it is -90 about up).\n",
                r90.yaw, b90.z / deg + 0.0, text(g90).c_str());
    const double h = std::sqrt(0.5);
    if (!(std::fabs(r90.yaw - 90) <= 64 * eps && std::fabs(b90.z / deg + 90) <= 64 * eps &&
          rotation_difference(g90, quatd{0, -h, 0, h}) <= 4 * eps))
        ++failures;
    std::printf("%s\n", failures == 0 ? "All values check." : "SOME VALUES ARE WRONG.");
    return failures;
}
