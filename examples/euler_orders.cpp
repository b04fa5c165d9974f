// SPDX-License-Identifier: MIT
// The order problem of sections 3 and 4 in numbers: the same three angles in all 12 axis sequences
// and both frames are 24 different rotations; each comes back from to_euler; and at gimbal lock two
// different angle triples are one rotation, which to_euler reports. Exits non-zero if a value is wrong.
#include <hamilton/hamilton.hpp>

#include <cmath>
#include <cstdio>
#include <limits>

using namespace hamilton;

namespace {

constexpr double deg = radians(1.0);
constexpr double eps = std::numeric_limits<double>::epsilon();
const char* const order_name[12] = {"xyz", "xzy", "yxz", "yzx", "zxy", "zyx",
                                    "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"};

/// The rotation by angle_rad about coordinate axis 'x', 'y' or 'z'.
quatd about(char axis, double angle_rad) {
    return from_axis_angle(vec3d{double(axis == 'x'), double(axis == 'y'), double(axis == 'z')}, angle_rad);
}

/// The definition, by hand: extrinsic abc is q_c(a2) q_b(a1) q_a(a0), intrinsic q_a(a0) q_b(a1) q_c(a2).
quatd by_hand(const char* abc, const euler_angles<double>& e, euler_frame frame) {
    const quatd qa = about(abc[0], e.a0), qb = about(abc[1], e.a1), qc = about(abc[2], e.a2);
    return frame == euler_frame::extrinsic ? qc * qb * qa : qa * qb * qc;
}

/// w + xi + yj + zk with four decimals, for a table.
void print_fixed(const quatd& q) {
    std::printf("%7.4f %c %.4fi %c %.4fj %c %.4fk", q.w, q.x < 0 ? '-' : '+', std::fabs(q.x),
                q.y < 0 ? '-' : '+', std::fabs(q.y), q.z < 0 ? '-' : '+', std::fabs(q.z));
}

double max_abs_diff(const euler_angles<double>& p, const euler_angles<double>& q) {
    return std::fmax(std::fabs(p.a0 - q.a0), std::fmax(std::fabs(p.a1 - q.a1), std::fabs(p.a2 - q.a2)));
}

}  // namespace

int main() {
    int failures = 0;
    const euler_angles<double> angles{30 * deg, 45 * deg, 60 * deg};
    std::printf("The angles (30, 45, 60) degrees, in sequence order, in every sequence and frame:\n"
                "  order  extrinsic (fixed axes)                  intrinsic (moving axes)\n");
    quatd all[24];
    double worst_build = 0, worst_back = 0;
    for (int o = 0; o < 12; ++o) {
        std::printf("  %s    ", order_name[o]);
        for (int f = 0; f < 2; ++f) {
            const euler_order order = static_cast<euler_order>(o);
            const euler_frame frame = f == 0 ? euler_frame::extrinsic : euler_frame::intrinsic;
            const quatd q = from_euler(angles, order, frame);
            all[2 * o + f] = q;
            print_fixed(q);
            std::printf(f == 0 ? "    " : "\n");
            worst_build = std::fmax(worst_build, angle_between(q, by_hand(order_name[o], angles, frame)));
            const euler_result<double> back = to_euler(q, order, frame);
            worst_back = std::fmax(worst_back, max_abs_diff(back.angles, angles));
            if (back.gimbal_lock) ++failures;
        }
    }
    double closest = 10;  // the smallest angle between two of the 24 rotations
    for (int p = 0; p < 24; ++p)
        for (int q = p + 1; q < 24; ++q) closest = std::fmin(closest, angle_between(all[p], all[q]));
    std::printf("24 different rotations: the closest two are %.2f degrees apart. Each equals its\n"
                "definition as a product of axis rotations (largest difference %.1f eps), and to_euler\n"
                "gives the angles back (largest error %.1f eps).\n",
                closest / deg, worst_build / eps, worst_back / eps);
    if (!(closest > 1 * deg && worst_build <= 8 * eps && worst_back <= 16 * eps)) ++failures;

    // Gimbal lock, in yaw-pitch-roll (intrinsic z-y'-x'', section 4). At pitch 90° the roll axis has
    // been turned onto the yaw axis, so only yaw - roll matters.
    const euler_convention ypr = conventions::aerospace_yaw_pitch_roll;
    const quatd locked = from_euler(euler_angles<double>{40 * deg, 90 * deg, 10 * deg}, ypr);
    const quatd same = from_euler(euler_angles<double>{30 * deg, 90 * deg, 0}, ypr);
    const euler_result<double> r = to_euler(locked, ypr);
    std::printf("\nGimbal lock in yaw-pitch-roll (intrinsic z-y'-x''): at pitch 90 degrees roll turns about\n"
                "the yaw axis, so (yaw, pitch, roll) = (40, 90, 10) and (30, 90, 0) are one rotation\n"
                "(%.2g degrees apart); only yaw - roll counts and one degree of freedom is lost.\n"
                "to_euler of it: (%.6g, %.6g, %.6g), gimbal_lock = %s.\n",
                angle_between(locked, same) / deg, r.angles.a0 / deg, r.angles.a1 / deg, r.angles.a2 / deg,
                r.gimbal_lock ? "true" : "false");
    if (!(angle_between(locked, same) <= 8 * eps && r.gimbal_lock &&
          max_abs_diff(r.angles, euler_angles<double>{30 * deg, 90 * deg, 0}) <= 16 * eps))
        ++failures;
    const euler_angles<double> near_lock{40 * deg, 89.9 * deg, 10 * deg};
    const euler_result<double> n = to_euler(from_euler(near_lock, ypr), ypr);
    const double near_error = max_abs_diff(n.angles, near_lock) / eps;
    std::printf("At pitch 89.9 degrees the angles still come back: (%.6g, %.6g, %.6g), gimbal_lock = %s,\n"
                "but to %.0f eps instead of 1: near lock the angles are ill-conditioned (by up to 1/cos(pitch)).\n",
                n.angles.a0 / deg, n.angles.a1 / deg, n.angles.a2 / deg, n.gimbal_lock ? "true" : "false",
                near_error);
    if (n.gimbal_lock || near_error > 4 / std::cos(near_lock.a1)) ++failures;
    std::printf("%s\n", failures == 0 ? "All values check." : "SOME VALUES ARE WRONG.");
    return failures;
}
