// SPDX-License-Identifier: MIT
// A game-style orbit camera: yaw and pitch input turn the camera about its own up and right axes
// (so it can pass straight over the target and keep going), the camera sits at a fixed distance
// behind the target, and the shown orientation follows the input smoothly with slerp. Over a million
// frames it never gimbal-locks (a turn's size never depends on where the camera points) and never
// drifts from unit length. Exits non-zero if a printed value is out of bounds.
// (Yaw about the world's up axis instead, the keep-the-horizon-level camera, is a yaw-pitch Euler
// pair in disguise: straight over the target its yaw only spins the picture. Turning about the
// camera's own axes is what a quaternion makes free of that.)
#include <hamilton/hamilton.hpp>

#include <cmath>
#include <cstdio>
#include <limits>

using namespace hamilton;

namespace {

constexpr float deg = radians(1.0f);
constexpr float eps = std::numeric_limits<float>::epsilon();

// World: y up, right-handed (glTF/OpenGL). The camera looks along its local -z, local +y is its up.
const vec3f camera_up{0, 1, 0}, camera_right{1, 0, 0}, camera_back{0, 0, 1};

struct orbit_camera {
    quatf target_orientation{};  // where the input has turned the camera
    quatf shown{};               // what is drawn: follows target_orientation smoothly
    vec3f target_point{0, 1, 0};
    float distance = 5;
    float follow = 1 - std::exp(-(1.0f / 60) / 0.1f);  // per 60 Hz frame: closes 63% of the gap in 0.1 s

    /// One frame: turn by yaw and pitch (radians, about the camera's own up and right axes), then
    /// follow. Returns the turn made.
    quatf update(float yaw, float pitch) {
        const quatf turn = from_axis_angle(camera_up, yaw) * from_axis_angle(camera_right, pitch);
        target_orientation = normalize(target_orientation * turn);  // local axes: multiply on the right
        // slerp's output is as unit as its input; fed back frame after frame, renormalize it too.
        shown = normalize(slerp(shown, target_orientation, follow));
        return turn;
    }
    /// The camera's position: distance behind the target along its own back axis.
    vec3f position() const { return target_point + rotate(shown, camera_back * distance); }
};

/// The yaw and pitch input of frame n, in radians: a stick swept slowly in circles, with pitch
/// mostly up, so the camera keeps looping over the target.
void input(long n, float& yaw, float& pitch) {
    yaw = 0.8f * deg * std::sin(2 * pi<float> * float(n % 3000) / 3000);
    pitch = (0.35f + 0.3f * std::sin(2 * pi<float> * float(n % 7000) / 7000)) * deg;
}

float unit_error(const quatf& q) { return std::fabs(length(q) - 1); }

}  // namespace

int main() {
    int failures = 0;
    const long frames = 1000000;
    orbit_camera cam;
    quatf raw{}, raw_shown{};  // the same turns and follow without normalize(), to show the drift
    float worst_target = 0, worst_shown = 0, worst_turn = 0, worst_lag = 0, worst_distance = 0;
    long passes = 0, raw_shown_left = -1;
    bool near_pole = false;
    for (long n = 0; n < frames; ++n) {
        float yaw, pitch;
        input(n, yaw, pitch);
        const quatf before = cam.target_orientation;
        const quatf turn = cam.update(yaw, pitch);
        raw = raw * turn;
        // slerp needs unit inputs (checked by HAMILTON_ASSERT to |q|² within 64 float eps of 1): the
        // chain without normalize() stops at the frame where its drift leaves that precondition.
        if (std::fabs(length_squared(raw_shown) - 1) <= 64 * eps)
            raw_shown = slerp(raw_shown, cam.target_orientation, cam.follow);
        else if (raw_shown_left < 0)
            raw_shown_left = n;
        // No lock: the turn made is the turn asked for, wherever the camera points.
        const float asked = angle_between(quatf{}, turn);
        worst_turn = std::fmax(worst_turn, std::fabs(angle_between(before, cam.target_orientation) - asked));
        worst_target = std::fmax(worst_target, unit_error(cam.target_orientation));
        worst_shown = std::fmax(worst_shown, unit_error(cam.shown));
        worst_lag = std::fmax(worst_lag, angle_between(cam.shown, cam.target_orientation));
        worst_distance = std::fmax(worst_distance, std::fabs(length(cam.position() - cam.target_point) - cam.distance));
        // Passing over (or under) the target: looking within 1 degree of straight down or up, where
        // yaw-pitch-roll angles lock.
        const float view_y = -rotate(cam.target_orientation, camera_back).y;
        const bool now = std::fabs(view_y) > std::cos(1 * deg);
        passes += now && !near_pole ? 1 : 0;
        near_pole = now;
    }
    std::printf("Orbit camera, float, y up: yaw and pitch turn the camera about its own up and right axes;\n"
                "target = normalize(target * yaw * pitch), shown = normalize(slerp(shown, target, 1 - e^(-dt/0.1 s))).\n"
                "%ld frames at 60 frames/s (%.1f hours), passing within 1 degree of straight over or\n"
                "under the target %ld times (where yaw-pitch-roll angles lock):\n",
                frames, double(frames) / 60 / 3600, passes);
    std::printf("  turn made vs turn asked, every frame:  largest difference %.2g degrees (%.1f eps)\n",
                double(worst_turn / deg), double(worst_turn / eps));
    std::printf("  | |target| - 1 |, normalize each frame:  largest %.2g (%.1f eps)\n", double(worst_target),
                double(worst_target / eps));
    std::printf("  | |shown| - 1 |, normalize each frame:   largest %.2g (%.1f eps)\n", double(worst_shown),
                double(worst_shown / eps));
    std::printf("  without normalize, | |q| - 1 | reached  %.2g (%.0f eps) for target, %.2g (%.0f eps) for shown\n",
                double(unit_error(raw)), double(unit_error(raw) / eps), double(unit_error(raw_shown)),
                double(unit_error(raw_shown) / eps));
    std::printf("  without normalize, shown left slerp's unit precondition at frame %ld (-1: never)\n",
                raw_shown_left);
    std::printf("  camera distance to the target:          5 +- %.2g\n", double(worst_distance));
    std::printf("  smooth follow lags the input by at most %.2f degrees\n", double(worst_lag / deg));
    if (!(passes > 10 && worst_turn <= 64 * eps && worst_target <= 2 * eps && worst_shown <= 2 * eps &&
          worst_distance <= 16 * eps * cam.distance && worst_lag < 10 * deg))
        ++failures;

    // The stick is let go: the shown orientation settles on the target.
    int settle = 0;
    while (angle_between(cam.shown, cam.target_orientation) > 16 * eps && settle < 1000) {
        cam.update(0, 0);
        ++settle;
    }
    std::printf("Stick released: the camera settles on its target in %d frames (to 16 eps; closer, slerp's step\n"
                "is below rounding and it stops).\n", settle);
    if (settle >= 1000) ++failures;

    // At the pole: straight over the target, looking down. yaw-pitch-roll (intrinsic y-x-z here)
    // is locked, but both inputs still turn the camera by what they ask, in different directions.
    orbit_camera top;
    top.target_orientation = top.shown = from_axis_angle(camera_right, -90 * deg);
    const euler_result<float> e = to_euler(top.target_orientation, euler_order::yxz, euler_frame::intrinsic);
    const quatf after_yaw = top.target_orientation * from_axis_angle(camera_up, 1 * deg);
    const quatf after_pitch = top.target_orientation * from_axis_angle(camera_right, 1 * deg);
    const float apart = angle_between(after_yaw, after_pitch);
    const float apart_level = angle_between(from_axis_angle(camera_up, 1 * deg), from_axis_angle(camera_right, 1 * deg));
    std::printf("Straight over the target (yaw-pitch-roll locked: gimbal_lock = %s), yaw 1 degree turns the\n"
                "camera %.4f degrees and pitch 1 degree turns it %.4f degrees; the two results are %.4f\n"
                "degrees apart, as from a level camera (%.4f): both controls work, nothing is locked.\n",
                e.gimbal_lock ? "true" : "false", double(angle_between(top.target_orientation, after_yaw) / deg),
                double(angle_between(top.target_orientation, after_pitch) / deg), double(apart / deg),
                double(apart_level / deg));
    if (!(e.gimbal_lock && std::fabs(angle_between(top.target_orientation, after_yaw) - 1 * deg) <= 8 * eps &&
          std::fabs(angle_between(top.target_orientation, after_pitch) - 1 * deg) <= 8 * eps &&
          std::fabs(apart - apart_level) <= 8 * eps))
        ++failures;
    std::printf("%s\n", failures == 0 ? "All values check." : "SOME VALUES ARE WRONG.");
    return failures;
}
